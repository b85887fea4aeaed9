// The Verilated brdf_block (Verilator --cc) driven straight from C++: one
// input per clock, the outputs collected by out_valid_o. The figures read
// the RTL's own output through it, not the golden function's.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

class Vbrdf_block;

namespace brdf::verilated {
template <typename Model>
class VerilatedBlock;
}  // namespace brdf::verilated

namespace brdf::sweep {

class RtlSweep {
 public:
  // prom_words: fmt::kPromDepth words, the image the RTL's PROM reads.
  explicit RtlSweep(const std::vector<uint32_t>& prom_words);
  ~RtlSweep();
  RtlSweep(const RtlSweep&) = delete;
  RtlSweep& operator=(const RtlSweep&) = delete;

  // Flips one bit of the RTL's copy of the PROM: a planted fault. The PROM
  // reads its image when the model is built, so the block is built and reset
  // anew with the flipped copy: call it between runs.
  void flip_prom_bit(int address, int bit);

  // spec_o for n and each of cos_codes (raw 18-bit cos_i values), in order,
  // back to back. Throws std::runtime_error when out_valid_o does not
  // follow in_valid_i at the block's latency.
  std::vector<uint32_t> run(uint32_t n, const std::vector<uint32_t>& cos_codes);

 private:
  void build();

  std::vector<uint32_t> prom_words_;
  std::unique_ptr<verilated::VerilatedBlock<Vbrdf_block>> block_;
};

}  // namespace brdf::sweep
