#include "brdf_sc/brdf_stream.h"

namespace brdf::sc {

BrdfStream::BrdfStream(const sc_core::sc_module_name& name, const LoadedProm& image, bool out_reg)
    : sc_core::sc_module(name),
      block_("block", image),
      out_reg_(out_reg),
      ring_size_(block_.latency() + 1),
      depth_(ring_size_ + (out_reg ? 1 : 0)) {
  block_.clk(clk);
  block_.rst_n(rst_n);
  block_.in_valid(accept_);
  block_.n(s_n);
  block_.cos(s_cos);
  block_.out_valid(out_valid_);
  block_.spec(out_spec_);
  block_.range_err(out_range_err_);

  SC_METHOD(clocked);
  sensitive << clk.pos() << rst_n.neg();
  dont_initialize();
  // Both run once at the start, so that the ports begin with the reset values.
  SC_METHOD(accept_gate);
  sensitive << s_valid << ready_sig_;
  SC_METHOD(show);
  sensitive << holding_sig_ << oldest_spec_ << oldest_range_err_ << out_valid_ << out_spec_
            << out_range_err_ << stage_valid_sig_ << stage_spec_ << stage_range_err_;
}

void BrdfStream::clear() {
  ready_ = false;  // a source that offers a sample in reset loses nothing
  outstanding_ = 0;
  held_ = 0;
  oldest_ = 0;
  ring_.fill(Word{});
  stage_valid_ = false;
  stage_ = Word{};
}

void BrdfStream::clocked() {
  if (!rst_n.read()) {
    clear();
    publish();
    return;
  }
  // Everything read here is what the ports and the block showed before this
  // edge: signals change only after this evaluation.
  const bool taken_in = s_valid.read() && ready_;
  const bool from_block = out_valid_.read();
  const Word block_word{static_cast<uint32_t>(out_spec_.read()), out_range_err_.read()};
  const bool ring_empty = held_ == 0;
  // What the ring offers: its oldest result or, empty, the block's as it comes.
  const bool offered = !ring_empty || from_block;
  const Word offer = ring_empty ? block_word : ring_[oldest_];
  // The stage is free for the offer when it holds none or hands it over now.
  const bool stage_free = !stage_valid_ || m_ready.read();
  const bool shown = out_reg_ ? stage_valid_ : offered;  // m_valid before the edge
  const bool taken_out = shown && m_ready.read();
  const bool moves = offered && (out_reg_ ? stage_free : m_ready.read());  // the offer goes on

  // The block's result joins the ring unless it is the offer that goes on.
  if (moves && !ring_empty) {
    oldest_ = (oldest_ + 1) % ring_size_;
    --held_;
  }
  if (from_block && !(ring_empty && moves)) {
    ring_[(oldest_ + held_) % ring_size_] = block_word;
    ++held_;
  }
  // As the RTL's output register, the stage loads whenever it is free, a
  // bubble's word included: the two then agree while m_valid is low too.
  if (out_reg_ && stage_free) {
    stage_valid_ = offered;
    stage_ = offer;
  }
  // A credit is spent by every sample taken and given back by every result
  // delivered; outstanding_ <= depth_, since a sample is taken only with
  // ready_, and ready_ says that one was left after the last edge.
  outstanding_ += (taken_in ? 1 : 0) - (taken_out ? 1 : 0);
  ready_ = outstanding_ < depth_;
  publish();
}

void BrdfStream::publish() {
  s_ready.write(ready_);
  ready_sig_.write(ready_);
  holding_sig_.write(held_ > 0);
  oldest_spec_.write(ring_[oldest_].spec);
  oldest_range_err_.write(ring_[oldest_].range_err);
  stage_valid_sig_.write(stage_valid_);
  stage_spec_.write(stage_.spec);
  stage_range_err_.write(stage_.range_err);
}

void BrdfStream::accept_gate() { accept_.write(s_valid.read() && ready_sig_.read()); }

void BrdfStream::show() {
  if (out_reg_) {
    m_valid.write(stage_valid_sig_.read());
    m_spec.write(stage_spec_.read());
    m_range_err.write(stage_range_err_.read());
    return;
  }
  const bool holding = holding_sig_.read();
  m_valid.write(holding || out_valid_.read());
  m_spec.write(holding ? oldest_spec_.read() : out_spec_.read());
  m_range_err.write(holding ? oldest_range_err_.read() : out_range_err_.read());
}

}  // namespace brdf::sc
