// Verilator's headers before SystemC's: with SYSTEMC_VERSION defined they
// expect sc_time_stamp() in the global namespace (the --sc build).
// clang-format off
#include "Vbrdf_block.h"
#include "Vbrdf_block___024root.h"
#include "Vbrdf_block_k1.h"
#include "Vbrdf_block_k1___024root.h"
#include "Vbrdf_block_k2.h"
#include "Vbrdf_block_k2___024root.h"
#include "Vbrdf_block_k3.h"
#include "Vbrdf_block_k3___024root.h"
#include "verilated.h"
#include "verilated_fst_c.h"

#include "prom_backdoor.h"
#include "rtl_block.h"
// clang-format on

#include <stdexcept>
#include <string>

namespace brdf::lockstep {
namespace {

template <typename V>
class Verilated final : public VerilatedBlock {
 public:
  explicit Verilated(VerilatedContext* context) : top_(context, "TOP") {}
  void set_inputs(bool clk, bool rst_n, bool valid, uint32_t n, uint32_t cos) override {
    top_.clk_i = clk;
    top_.rst_ni = rst_n;
    top_.in_valid_i = valid;
    top_.n_i = n;
    top_.cos_i = cos;
  }
  void set_clk(bool clk) override { top_.clk_i = clk; }
  void eval() override { top_.eval(); }
  bool out_valid() const override { return top_.out_valid_o; }
  uint32_t spec() const override { return top_.spec_o; }
  bool range_err() const override { return top_.range_err_o; }
  bool write_prom(const std::vector<uint32_t>& words) override {
    return harness::write_prom(top_, words, fmt::kPromDepth);
  }
  void trace(VerilatedFstC* fst) override { top_.trace(fst, 99); }
  void final() override { top_.final(); }

 private:
  V top_;
};

std::unique_ptr<VerilatedBlock> make_block(VerilatedContext* context, int squarings) {
  switch (squarings) {
    case 0:
      return std::make_unique<Verilated<Vbrdf_block>>(context);
    case 1:
      return std::make_unique<Verilated<Vbrdf_block_k1>>(context);
    case 2:
      return std::make_unique<Verilated<Vbrdf_block_k2>>(context);
    case 3:
      return std::make_unique<Verilated<Vbrdf_block_k3>>(context);
    default:
      throw std::invalid_argument("RTL: squarings " + std::to_string(squarings) + "; expected 0.." +
                                  std::to_string(fmt::kMaxSquarings));
  }
}

}  // namespace

RtlBlock::RtlBlock(const sc_core::sc_module_name& name, const std::vector<uint32_t>& prom_words,
                   const std::string& fst_path, int squarings)
    : sc_core::sc_module(name),
      clk("clk"),
      rst_n("rst_n"),
      in_valid("in_valid"),
      n("n"),
      cos("cos"),
      out_valid("out_valid"),
      spec("spec"),
      range_err("range_err"),
      context_(std::make_unique<VerilatedContext>()) {
  context_->traceEverOn(!fst_path.empty());
  // "TOP", as Verilator names the top scope of a waveform by default.
  top_ = make_block(context_.get(), squarings);
  if (prom_words.size() != static_cast<size_t>(fmt::kPromDepth))
    throw std::invalid_argument("RTL PROM: expected " + std::to_string(fmt::kPromDepth) +
                                " words, got " + std::to_string(prom_words.size()));
  top_->write_prom(prom_words);
  // Settle the model in reset, as the bench's rst_n starts low.
  top_->set_inputs(false, false, false, 0, 0);
  top_->eval();

  if (fst_path.empty()) {
    SC_METHOD(step);
    sensitive << clk.pos() << rst_n.neg();
  } else {
    fst_ = std::make_unique<VerilatedFstC>();
    top_->trace(fst_.get());
    fst_->open(fst_path.c_str());
    if (!fst_->isOpen()) throw std::runtime_error(fst_path + ": cannot create");
    SC_METHOD(step_traced);
    sensitive << clk << rst_n << in_valid << n << cos;
  }
  dont_initialize();
}

RtlBlock::~RtlBlock() {
  top_->final();
  close_trace();
}

void RtlBlock::close_trace() {
  if (!fst_) return;
  if (pending_) fst_->dump(pending_ps_);
  fst_->close();
  fst_.reset();
}

void RtlBlock::step_traced() {
  // The waveform's unit is Verilator's default precision, 1 ps.
  const auto now =
      static_cast<uint64_t>(sc_core::sc_time_stamp() / sc_core::sc_time(1, sc_core::SC_PS) + 0.5);
  if (pending_ && now != pending_ps_) fst_->dump(pending_ps_);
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
