// The ports of rtl/brdf_stream.v as SystemC ports, named as in the RTL
// without the _i/_o suffixes (as BlockPorts): the SystemC model and the
// lockstep bench's wrapper of the Verilated RTL both have them, so that one
// bench drives either. A base of an sc_module, after sc_core::sc_module.
#pragma once

#include <systemc>

#include "brdf/format.h"
#include "brdf_sc/clock_ports.h"

namespace brdf::sc {

struct StreamPorts : ClockPorts {
  // Sink port: the samples in.
  sc_core::sc_in<bool> s_valid{"s_valid"};
  sc_core::sc_out<bool> s_ready{"s_ready"};
  sc_core::sc_in<sc_dt::sc_uint<fmt::kNBits>> s_n{"s_n"};
  sc_core::sc_in<sc_dt::sc_uint<fmt::kCosBits>> s_cos{"s_cos"};
  // Source port: the results out, in the order of the samples.
  sc_core::sc_out<bool> m_valid{"m_valid"};
  sc_core::sc_in<bool> m_ready{"m_ready"};
  sc_core::sc_out<sc_dt::sc_uint<fmt::kOutBits>> m_spec{"m_spec"};
  sc_core::sc_out<bool> m_range_err{"m_range_err"};
};

}  // namespace brdf::sc
