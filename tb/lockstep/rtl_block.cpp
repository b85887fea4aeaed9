// Verilator's headers before SystemC's: with SYSTEMC_VERSION defined they
// expect sc_time_stamp() in the global namespace (the --sc build).
// clang-format off
#include "Vbrdf_block.h"
#include "Vbrdf_block_k1.h"
#include "Vbrdf_block_k2.h"
#include "Vbrdf_block_k3.h"
#include "Vbrdf_block_p1.h"
#include "Vbrdf_block_p1_k1.h"
#include "Vbrdf_block_p1_k2.h"
#include "Vbrdf_block_p1_k3.h"
#include "Vbrdf_seg.h"
#include "brdf/of_squarings.h"
#include "brdf/verilated_block.h"

#include "rtl_block.h"
// clang-format on

#include <cinttypes>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace brdf::lockstep {
namespace {

// The driver of one Verilated class behind the interface RtlBlock calls.
template <typename V>
class Verilated final : public VerilatedBlock {
 public:
  explicit Verilated(const verilated::PromImage& image) : block_(image) {}
  void set_inputs(bool clk, bool rst_n, bool valid, uint32_t n, uint32_t cos) override {
    block_.drive({rst_n, valid, n, cos}, clk);
  }
  void set_clk(bool clk) override { block_.set_clk(clk); }
  void eval() override { block_.eval(); }
  bool out_valid() const override { return block_.outputs().out_valid; }
  uint32_t spec() const override { return block_.outputs().spec; }
  bool range_err() const override { return block_.outputs().range_err; }
  bool open_trace(const std::string& fst_path) override { return block_.open_trace(fst_path); }
  void dump(uint64_t at_ps) override { block_.dump(at_ps); }
  void close_trace() override { block_.close_trace(); }

 private:
  verilated::VerilatedBlock<V> block_;
};

std::unique_ptr<VerilatedBlock> make_block(const verilated::PromImage& image, int squarings,
                                           int pipeline) {
  if (pipeline == 1)
    return verilated::make_of_squarings<VerilatedBlock, Verilated, Vbrdf_block_p1,
                                        Vbrdf_block_p1_k1, Vbrdf_block_p1_k2, Vbrdf_block_p1_k3>(
        squarings, image);
  if (pipeline != 0)
    throw std::invalid_argument("RTL: pipeline " + std::to_string(pipeline) + "; expected 0..1");
  return verilated::make_of_squarings<VerilatedBlock, Verilated, Vbrdf_block, Vbrdf_block_k1,
                                      Vbrdf_block_k2, Vbrdf_block_k3>(squarings, image);
}

// The segmented quadratic's words as a $readmemh image, 14 hex digits a word.
std::string seg_hex(const std::vector<uint64_t>& words) {
  std::string text;
  char line[24];
  for (uint64_t w : words) {
    std::snprintf(line, sizeof line, "%014" PRIx64 "\n", w);
    text += line;
  }
  return text;
}

void check_depth(size_t words) {
  if (words != static_cast<size_t>(fmt::kPromDepth))
    throw std::invalid_argument("RTL PROM: expected " + std::to_string(fmt::kPromDepth) +
                                " words, got " + std::to_string(words));
}

}  // namespace

RtlBlock::RtlBlock(const sc_core::sc_module_name& name, const std::vector<uint32_t>& prom_words,
                   const std::string& fst_path, int squarings, int pipeline)
    : sc_core::sc_module(name) {
  check_depth(prom_words.size());
  top_ = make_block(verilated::PromImage::of_words(prom_words), squarings, pipeline);
  start(fst_path);
}

RtlBlock::RtlBlock(const sc_core::sc_module_name& name, const std::vector<uint64_t>& seg_words,
                   const std::string& fst_path)
    : sc_core::sc_module(name) {
  check_depth(seg_words.size());
  top_ = std::make_unique<Verilated<Vbrdf_seg>>(verilated::PromImage::of_text(seg_hex(seg_words)));
  start(fst_path);
}

void RtlBlock::start(const std::string& fst_path) {
  // Settle the model in reset, as the bench's rst_n starts low.
  top_->set_inputs(false, false, false, 0, 0);
  top_->eval();

  if (fst_path.empty()) {
    SC_METHOD(step);
    sensitive << clk.pos() << rst_n.neg();
  } else {
    if (!top_->open_trace(fst_path)) throw std::runtime_error(fst_path + ": cannot create");
    tracing_ = true;
    SC_METHOD(step_traced);
    sensitive << clk << rst_n << in_valid << n << cos;
  }
  dont_initialize();
}

RtlBlock::~RtlBlock() { close_trace(); }

void RtlBlock::close_trace() {
  if (!tracing_) return;
  if (pending_) top_->dump(pending_ps_);
  top_->close_trace();
  tracing_ = false;
}

void RtlBlock::step_traced() {
  // The waveform's unit is Verilator's default precision, 1 ps.
  const auto now =
      static_cast<uint64_t>(sc_core::sc_time_stamp() / sc_core::sc_time(1, sc_core::SC_PS) + 0.5);
  if (pending_ && now != pending_ps_) top_->dump(pending_ps_);
  pending_ps_ = now;
  pending_ = true;
  top_->set_inputs(clk.read(), rst_n.read(), in_valid.read(), static_cast<uint32_t>(n.read()),
                   static_cast<uint32_t>(cos.read()));
  top_->eval();
  out_valid.write(top_->out_valid());
  spec.write(top_->spec());
  range_err.write(top_->range_err());
}

void RtlBlock::step() {
  top_->set_inputs(clk.read(), rst_n.read(), in_valid.read(), static_cast<uint32_t>(n.read()),
                   static_cast<uint32_t>(cos.read()));
  top_->eval();
  if (clk.read()) {
    // Lower the clock at once so the next call is a rising edge again; the
    // block has no falling-edge logic, so this changes no output.
    top_->set_clk(false);
    top_->eval();
  }
  out_valid.write(top_->out_valid());
  spec.write(top_->spec());
  range_err.write(top_->range_err());
}

}  // namespace brdf::lockstep
