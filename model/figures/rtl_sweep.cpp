#include "rtl_sweep.h"

#include <stdexcept>
#include <string>

#include "Vbrdf_block.h"
#include "Vbrdf_block___024root.h"
#include "brdf/format.h"
#include "verilated.h"

namespace brdf::sweep {

RtlSweep::RtlSweep(const std::vector<uint32_t>& prom_words)
    : context_(std::make_unique<VerilatedContext>()) {
  if (prom_words.size() != static_cast<size_t>(fmt::kPromDepth))
    throw std::invalid_argument("RTL PROM: expected " + std::to_string(fmt::kPromDepth) +
                                " words, got " + std::to_string(prom_words.size()));
  top_ = std::make_unique<Vbrdf_block>(context_.get(), "brdf_block");
  auto& mem = top_->rootp->brdf_block__DOT__prom_a__DOT__mem;
  for (int a = 0; a < fmt::kPromDepth; ++a) mem[a] = prom_words[a];
  // A true negative edge of rst_ni, one clock in reset, then released.
  top_->clk_i = 0;
  top_->rst_ni = 1;
  top_->in_valid_i = 0;
  top_->n_i = 0;
  top_->cos_i = 0;
  top_->eval();
  top_->rst_ni = 0;
  top_->eval();
  tick();
  top_->rst_ni = 1;
  top_->eval();
}

RtlSweep::~RtlSweep() { top_->final(); }

void RtlSweep::flip_prom_bit(int address, int bit) {
  top_->rootp->brdf_block__DOT__prom_a__DOT__mem[address] ^= 1u << bit;
}

void RtlSweep::tick() {
  top_->clk_i = 1;
  top_->eval();
  top_->clk_i = 0;
  top_->eval();
}

std::vector<uint32_t> RtlSweep::run(uint32_t n, const std::vector<uint32_t>& cos_codes) {
  std::vector<uint32_t> out;
  out.reserve(cos_codes.size());
  const size_t total = cos_codes.size() + fmt::kLatency;
  for (size_t i = 0; i < total; ++i) {
    const bool valid = i < cos_codes.size();
    top_->in_valid_i = valid;
    top_->n_i = n;
    top_->cos_i = valid ? cos_codes[i] : 0;
    tick();
    // After this edge the outputs hold the sample driven kLatency - 1
    // edges earlier.
    const bool due =
        i + 1 >= static_cast<size_t>(fmt::kLatency) && i + 1 - fmt::kLatency < cos_codes.size();
    if (static_cast<bool>(top_->out_valid_o) != due)
      throw std::runtime_error("RTL: out_valid_o is " + std::to_string(top_->out_valid_o) +
                               " at cycle " + std::to_string(i) + " of n=" + std::to_string(n) +
                               "; expected " + std::to_string(due));
    if (due) out.push_back(top_->spec_o);
  }
  return out;
}

}  // namespace brdf::sweep
