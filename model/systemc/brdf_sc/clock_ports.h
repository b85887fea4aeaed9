// The clock and the asynchronous reset (clk_i, rst_ni) that every design
// of rtl/ takes, as SystemC ports named without the suffixes: the base of
// BlockPorts and StreamPorts, constructed before their other ports.
#pragma once

#include <systemc>

namespace brdf::sc {

struct ClockPorts {
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_in<bool> rst_n{"rst_n"};
};

}  // namespace brdf::sc
