#include "rtl_sweep.h"

#include <stdexcept>
#include <string>

#include "Vbrdf_block.h"
#include "brdf/format.h"
#include "brdf/verilated_block.h"

namespace brdf::sweep {

RtlSweep::RtlSweep(const std::vector<uint32_t>& prom_words) : prom_words_(prom_words) {
  if (prom_words.size() != static_cast<size_t>(fmt::kPromDepth))
    throw std::invalid_argument("RTL PROM: expected " + std::to_string(fmt::kPromDepth) +
                                " words, got " + std::to_string(prom_words.size()));
  build();
}

RtlSweep::~RtlSweep() = default;

void RtlSweep::build() {
  block_.reset();  // one model at a time
  block_ = std::make_unique<verilated::VerilatedBlock<Vbrdf_block>>(
      verilated::PromImage::of_words(prom_words_), "brdf_block");
  block_->reset();
}

void RtlSweep::flip_prom_bit(int address, int bit) {
  prom_words_.at(static_cast<size_t>(address)) ^= 1u << bit;
  build();
}

std::vector<uint32_t> RtlSweep::run(uint32_t n, const std::vector<uint32_t>& cos_codes) {
  std::vector<uint32_t> out;
  out.reserve(cos_codes.size());
  const size_t total = cos_codes.size() + fmt::kLatency;
  for (size_t i = 0; i < total; ++i) {
    const bool valid = i < cos_codes.size();
    block_->tick({true, valid, n, valid ? cos_codes[i] : 0});
    // After this edge the outputs hold the sample driven kLatency - 1
    // edges earlier.
    const bool due =
        i + 1 >= static_cast<size_t>(fmt::kLatency) && i + 1 - fmt::kLatency < cos_codes.size();
    const verilated::BlockOutputs got = block_->outputs();
    if (got.out_valid != due)
      throw std::runtime_error("RTL: out_valid_o is " + std::to_string(got.out_valid) +
                               " at cycle " + std::to_string(i) + " of n=" + std::to_string(n) +
                               "; expected " + std::to_string(due));
    if (due) out.push_back(got.spec);
  }
  return out;
}

}  // namespace brdf::sweep
