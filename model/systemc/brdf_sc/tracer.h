// Adds the block's traced copies to a waveform: each value under every name
// it has in the RTL (the wire in the block, the ports of the parts it
// connects), below one scope, with the RTL's width.
#pragma once

#include <cstdint>
#include <string>
#include <systemc>
#include <utility>
#include <vector>

namespace brdf::sc {

class Tracer {
 public:
  using Names = std::vector<std::string>;
  Tracer(sc_core::sc_trace_file* tf, std::string scope) : tf_(tf), scope_(std::move(scope)) {}
  void u32(const uint32_t& v, int bits, const Names& names) const {
    for (const std::string& name : names) sc_core::sc_trace(tf_, v, scope_ + name, bits);
  }
  void u64(const uint64_t& v, int bits, const Names& names) const {
    for (const std::string& name : names) sc_core::sc_trace(tf_, v, scope_ + name, bits);
  }
  void i64(const int64_t& v, int bits, const Names& names) const {
    for (const std::string& name : names) sc_core::sc_trace(tf_, v, scope_ + name, bits);
  }
  void flag(const bool& v, const Names& names) const {
    for (const std::string& name : names) sc_core::sc_trace(tf_, v, scope_ + name);
  }
  // Wider than 64 bits: an sc_biguint, whose width is its type's.
  void wide(const sc_dt::sc_unsigned& v, const Names& names) const {
    for (const std::string& name : names) sc_core::sc_trace(tf_, v, scope_ + name);
  }

 private:
  sc_core::sc_trace_file* tf_;
  std::string scope_;
};

}  // namespace brdf::sc
