// The block as one SystemC module with the ports of rtl/brdf_block.v. Its
// parts (parts.h) are evaluated in pipeline order by one SC_METHOD on the
// rising clock edge and the falling edge of rst_n (asynchronous reset).
#pragma once

#include <cstdint>
#include <string>
#include <systemc>

#include "brdf/format.h"
#include "brdf/prom_image.h"
#include "brdf_sc/parts.h"

namespace brdf::sc {

// The register outputs of every stage at one moment, and the two adders'
// combinational values they drive: what a waveform of the model would show.
struct StageValues {
  bool valid[fmt::kLatency];  // valid copy after stage 1 .. kLatency
  uint32_t rg1;
  bool range[fmt::kLatency];  // range flag after stage 1 .. kLatency
  uint32_t rg2[3];            // RG2 and its copies after stages 2 and 3
  uint32_t prom_a;
  uint64_t mul1;
  int64_t add1;
  int64_t mul2;
  int64_t add2;
  uint32_t spec;
};

class BrdfBlock : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk;
  sc_core::sc_in<bool> rst_n;
  sc_core::sc_in<bool> in_valid;
  sc_core::sc_in<sc_dt::sc_uint<fmt::kNBits>> n;
  sc_core::sc_in<sc_dt::sc_uint<fmt::kCosBits>> cos;
  sc_core::sc_out<bool> out_valid;
  sc_core::sc_out<sc_dt::sc_uint<fmt::kOutBits>> spec;
  sc_core::sc_out<bool> range_err;

  SC_HAS_PROCESS(BrdfBlock);
  // image: as load_checked_prom returns it. Throws std::invalid_argument
  // with its one-line reason when the image is bad.
  BrdfBlock(const sc_core::sc_module_name& name, const LoadedProm& image);
  // Reads the image through load_checked_prom(hex_path, manifest_path).
  BrdfBlock(const sc_core::sc_module_name& name, const std::string& hex_path,
            const std::string& manifest_path = "");

  StageValues stages() const;

 private:
  void step();
  void reset();
  void write_outputs();

  Rg1 rg1_;
  Rg2 rg2_;
  Prom prom_;
  Mul1 mul1_;
  Add1 add1_;
  Mul2 mul2_;
  Add2 add2_;
  Clamp clamp_;
  Delay<bool, fmt::kLatency> valid_;
  Delay<bool, fmt::kLatency - 1> range_;  // RG1's flag after stages 2 .. kLatency
  Delay<uint32_t, 2> rg2_copy_;           // RG2 after stages 2 and 3
};

}  // namespace brdf::sc
