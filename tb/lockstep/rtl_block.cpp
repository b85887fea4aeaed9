// Verilator's headers before SystemC's: with SYSTEMC_VERSION defined they
// expect sc_time_stamp() in the global namespace (the --sc build).
// clang-format off
#include "Vbrdf_block.h"
#include "Vbrdf_block___024root.h"
#include "verilated.h"

#include "rtl_block.h"
// clang-format on

#include <stdexcept>
#include <string>

namespace brdf::lockstep {

RtlBlock::RtlBlock(const sc_core::sc_module_name& name, const std::vector<uint32_t>& prom_words)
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
  top_ = std::make_unique<Vbrdf_block>(context_.get(), "rtl");
  auto& mem = top_->rootp->brdf_block__DOT__prom_a__DOT__mem;
  if (prom_words.size() != static_cast<size_t>(fmt::kPromDepth))
    throw std::invalid_argument("RTL PROM: expected " + std::to_string(fmt::kPromDepth) +
                                " words, got " + std::to_string(prom_words.size()));
  for (int a = 0; a < fmt::kPromDepth; ++a) mem[a] = prom_words[a];
  // Settle the model in reset, as the bench's rst_n starts low.
  top_->clk_i = 0;
  top_->rst_ni = 0;
  top_->eval();

  SC_METHOD(step);
  sensitive << clk.pos() << rst_n.neg();
  dont_initialize();
}

RtlBlock::~RtlBlock() { top_->final(); }

void RtlBlock::step() {
  top_->rst_ni = rst_n.read();
  top_->in_valid_i = in_valid.read();
  top_->n_i = static_cast<uint32_t>(n.read());
  top_->cos_i = static_cast<uint32_t>(cos.read());
  if (clk.read()) {
    top_->clk_i = 1;
    top_->eval();
    // Lower the clock at once so the next call is a rising edge again; the
    // block has no falling-edge logic, so this changes no output.
    top_->clk_i = 0;
    top_->eval();
  } else {
    top_->eval();  // the asynchronous reset
  }
  out_valid.write(top_->out_valid_o);
  spec.write(top_->spec_o);
  range_err.write(top_->range_err_o);
}

}  // namespace brdf::lockstep
