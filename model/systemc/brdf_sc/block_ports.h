// The ports of rtl/brdf_block.v as SystemC ports, named as in the RTL: the
// SystemC model and the lockstep bench's wrapper of the Verilated RTL both
// have them, so that one bench drives either. A base of an sc_module, after
// sc_core::sc_module, so that the ports are the module's own.
#pragma once

#include <systemc>

#include "brdf/format.h"
#include "brdf_sc/clock_ports.h"

namespace brdf::sc {

struct BlockPorts : ClockPorts {
  sc_core::sc_in<bool> in_valid{"in_valid"};
  sc_core::sc_in<sc_dt::sc_uint<fmt::kNBits>> n{"n"};
  sc_core::sc_in<sc_dt::sc_uint<fmt::kCosBits>> cos{"cos"};
  sc_core::sc_out<bool> out_valid{"out_valid"};
  sc_core::sc_out<sc_dt::sc_uint<fmt::kOutBits>> spec{"spec"};
  sc_core::sc_out<bool> range_err{"range_err"};
};

}  // namespace brdf::sc
