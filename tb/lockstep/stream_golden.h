// The golden reference of the stream wrapper (docs/stream.md): a queue model
// of the handshake, written from the interface rules, not from the RTL's
// registers. step() takes what one rising edge samples and returns what the
// ports must show after that edge.
//
//   - A sample moves on an edge where s_valid and s_ready (as shown before
//     the edge) are high; a result moves where m_valid and m_ready are.
//   - Every sample taken joins the back of one queue with its result, from
//     the golden datapath (brdf::fixed::spec_squarings, the computed PROM
//     table), and the edge it reaches the source port: Latency - 1 + OutReg
//     edges after its own (Latency = fmt::latency(k), the block's latency;
//     OutReg = 1, the registered source port, one edge later).
//   - m_valid: the front of the queue has reached the source port; m_spec
//     and m_range_err are then its result. (In order and with the fixed
//     latency, if any sample has arrived, the front has.)
//   - s_ready: the register "fewer than Depth = Latency + 1 + OutReg samples
//     taken and not delivered", after this edge's transfers.
//   - Reset (rst_n low at an edge, or between two edges: asynchronous)
//     empties the queue; s_ready and m_valid are low.
#pragma once

#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/squarings.h"

namespace brdf::lockstep {

// What one rising edge samples at the wrapper's inputs.
struct StreamInputs {
  bool rst_n = false;
  bool s_valid = false;
  uint32_t s_n = 0;
  uint32_t s_cos = 0;
  bool m_ready = false;
};

// What the ports show after an edge.
struct StreamOutputs {
  bool s_ready = false;
  bool m_valid = false;
  uint32_t m_spec = 0;
  bool m_range_err = false;
};

// A sample taken and not yet delivered.
struct Pending {
  uint64_t index = 0;  // 1, 2, ... in the order taken
  int64_t taken = 0;   // the edge that took it
  uint32_t n = 0, cos = 0;
  uint32_t spec = 0;
  bool range_err = false;
};

class StreamGolden {
 public:
  // table, a_frac, squarings, a_word_bits: as GoldenModel's; out_reg: the
  // wrapper's OutReg.
  StreamGolden(std::vector<uint32_t> table, int a_frac, int squarings, int a_word_bits,
               bool out_reg)
      : table_(std::move(table)),
        a_frac_(a_frac),
        a_word_bits_(a_word_bits),
        squarings_(squarings),
        latency_(fmt::latency(squarings)),
        lag_(latency_ - 1 + (out_reg ? 1 : 0)),
        depth_(latency_ + 1 + (out_reg ? 1 : 0)) {}

  StreamOutputs step(const StreamInputs& in, int64_t edge) {
    took_ = gave_ = false;
    if (!in.rst_n) {
      lost_ += queue_.size();
      queue_.clear();
      out_ = StreamOutputs{};
      return out_;
    }
    took_ = in.s_valid && out_.s_ready;
    gave_ = out_.m_valid && in.m_ready;
    if (gave_) {
      queue_.pop_front();
      ++delivered_;
    }
    if (took_) {
      Pending p;
      p.index = ++accepted_;
      p.taken = edge;
      p.n = in.s_n;
      p.cos = in.s_cos;
      p.spec = fixed::spec_squarings(squarings_, table_[in.s_n & (fmt::kPromDepth - 1)], in.s_cos,
                                     a_word_bits_, a_frac_);
      p.range_err = fixed::range_error(in.s_n);
      queue_.push_back(p);
    }
    out_.s_ready = static_cast<int>(queue_.size()) < depth_;
    out_.m_valid = !queue_.empty() && queue_.front().taken + lag_ <= edge;
    out_.m_spec = out_.m_valid ? queue_.front().spec : 0;
    out_.m_range_err = out_.m_valid && queue_.front().range_err;
    return out_;
  }

  // After the last step: what the ports show, and what the edge moved.
  const StreamOutputs& outputs() const { return out_; }
  bool took() const { return took_; }
  bool gave() const { return gave_; }
  // The result on the source port, when m_valid.
  const Pending& front() const { return queue_.front(); }
  size_t outstanding() const { return queue_.size(); }
  uint64_t accepted() const { return accepted_; }
  uint64_t delivered() const { return delivered_; }
  // Taken and then cleared by a reset before their delivery.
  uint64_t lost_in_reset() const { return lost_; }
  int latency() const { return latency_; }
  int depth() const { return depth_; }

 private:
  std::vector<uint32_t> table_;
  int a_frac_, a_word_bits_, squarings_, latency_, lag_, depth_;
  std::deque<Pending> queue_;
  StreamOutputs out_;
  bool took_ = false, gave_ = false;
  uint64_t accepted_ = 0, delivered_ = 0, lost_ = 0;
};

}  // namespace brdf::lockstep
