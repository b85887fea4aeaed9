// Verilator's headers before SystemC's: with SYSTEMC_VERSION defined they
// expect sc_time_stamp() in the global namespace (the --sc build).
// clang-format off
#include "Vbrdf_block.h"
#include "Vbrdf_block___024root.h"
#include "verilated.h"
#include "verilated_fst_c.h"

#include "rtl_block.h"
// clang-format on

#include <stdexcept>
#include <string>

namespace brdf::lockstep {

RtlBlock::RtlBlock(const sc_core::sc_module_name& name, const std::vector<uint32_t>& prom_words,
                   const std::string& fst_path)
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
  top_ = std::make_unique<Vbrdf_block>(context_.get(), "TOP");
  auto& mem = top_->rootp->brdf_block__DOT__prom_a__DOT__mem;
  if (prom_words.size() != static_cast<size_t>(fmt::kPromDepth))
    throw std::invalid_argument("RTL PROM: expected " + std::to_string(fmt::kPromDepth) +
                                " words, got " + std::to_string(prom_words.size()));
  for (int a = 0; a < fmt::kPromDepth; ++a) mem[a] = prom_words[a];
  // Settle the model in reset, as the bench's rst_n starts low.
  top_->clk_i = 0;
  top_->rst_ni = 0;
  top_->eval();

  if (fst_path.empty()) {
    SC_METHOD(step);
    sensitive << clk.pos() << rst_n.neg();
  } else {
    fst_ = std::make_unique<VerilatedFstC>();
    top_->trace(fst_.get(), 99);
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
  top_->rst_ni = rst_n.read();
  top_->in_valid_i = in_valid.read();
  top_->n_i = static_cast<uint32_t>(n.read());
  top_->cos_i = static_cast<uint32_t>(cos.read());
  top_->clk_i = clk.read();
  top_->eval();
  out_valid.write(top_->out_valid_o);
  spec.write(top_->spec_o);
  range_err.write(top_->range_err_o);
}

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
