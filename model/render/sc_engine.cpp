// The SystemC model under an sc_clock. One SC_METHOD on the falling edge
// takes the result that the last rising edge put on the outputs and drives
// the next sample, so that the block sees one sample per cycle back to back.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <systemc>

#include "brdf/temp_files.h"
#include "brdf_sc/brdf_block.h"
#include "engines.h"

namespace brdf::render {
namespace {

class Streamer : public sc_core::sc_module {
 public:
  sc_core::sc_clock clk{"clk", 10, sc_core::SC_NS};
  sc_core::sc_signal<bool> rst_n{"rst_n", false};  // the first rising edge resets
  sc_core::sc_signal<bool> in_valid{"in_valid", false};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kNBits>> n{"n"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kCosBits>> cos{"cos"};
  sc_core::sc_signal<bool> out_valid{"out_valid"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kOutBits>> spec{"spec"};
  sc_core::sc_signal<bool> range_err{"range_err"};

  SC_HAS_PROCESS(Streamer);
  Streamer(const sc_core::sc_module_name& name, const std::vector<Sample>& samples,
           const LoadedProm& image, EngineRun& out)
      : sc_core::sc_module(name),
        samples_(samples),
        out_(out),
        block_("block", image),
        latency_(static_cast<size_t>(fmt::latency(image.squarings))) {
    block_.clk(clk);
    block_.rst_n(rst_n);
    block_.in_valid(in_valid);
    block_.n(n);
    block_.cos(cos);
    block_.out_valid(out_valid);
    block_.spec(spec);
    block_.range_err(range_err);
    out_.spec.resize(samples_.size());
    SC_METHOD(on_falling_edge);
    sensitive << clk.negedge_event();
    dont_initialize();
  }

 private:
  // Falling edge k follows rising edge k (edge 0 is the reset). The sample
  // driven here is sampled at rising edge k + 1 and shown after rising edge
  // k + latency, i.e. read at falling edge k + latency.
  void on_falling_edge() {
    ++out_.cycles;  // rising edges so far
    const size_t k = edge_++;
    if (k >= latency_) {
      const size_t j = k - latency_;
      if (!out_valid.read() || range_err.read()) {
        out_.error = "systemc: sample " + std::to_string(j) + ": out_valid " +
                     std::to_string(out_valid.read()) + ", range_err " +
                     std::to_string(range_err.read()) + " at cycle " + std::to_string(out_.cycles) +
                     "; expected 1 and 0";
        sc_core::sc_stop();
        return;
      }
      out_.spec[j] = static_cast<uint32_t>(spec.read());
      if (j + 1 == samples_.size()) {
        sc_core::sc_stop();
        return;
      }
    }
    rst_n.write(true);
    const bool valid = k < samples_.size();
    in_valid.write(valid);
    n.write(valid ? samples_[k].n : 0);
    cos.write(valid ? samples_[k].cos_bits : 0);
  }

  const std::vector<Sample>& samples_;
  EngineRun& out_;
  sc::BrdfBlock block_;
  const size_t latency_;
  size_t edge_ = 0;
};

}  // namespace

EngineRun run_systemc(const std::vector<Sample>& samples, const LoadedProm& image,
                      const std::string& wave_vcd) {
  EngineRun r;
  if (samples.empty()) return r;
  const auto t0 = std::chrono::steady_clock::now();
  Streamer streamer("render", samples, image, r);
  sc_core::sc_trace_file* trace = nullptr;
  std::string tmp_stem;
  if (!wave_vcd.empty()) {
    // SystemC appends ".vcd" to the name it is given; the trace is written
    // under a hidden temporary name (EngineRun::wave_tmp).
    const std::string stem = wave_vcd.substr(0, wave_vcd.size() - 4);
    const size_t slash = stem.rfind('/');
    tmp_stem = (slash == std::string::npos ? "" : stem.substr(0, slash + 1)) + "." +
               stem.substr(slash + 1) + ".tmp" + std::to_string(::getpid());
    // Registered until render() renames or removes it, so that an
    // interrupt leaves no temporary (brdf/temp_files.h).
    brdf::temp_files::add(tmp_stem + ".vcd");
    trace = sc_core::sc_create_vcd_trace_file(tmp_stem.c_str());
    sc_core::sc_trace(trace, streamer.clk, "clk");
    sc_core::sc_trace(trace, streamer.rst_n, "rst_n");
    sc_core::sc_trace(trace, streamer.in_valid, "in_valid");
    sc_core::sc_trace(trace, streamer.n, "n");
    sc_core::sc_trace(trace, streamer.cos, "cos");
    sc_core::sc_trace(trace, streamer.out_valid, "out_valid");
    sc_core::sc_trace(trace, streamer.spec, "spec");
    sc_core::sc_trace(trace, streamer.range_err, "range_err");
  }
  sc_core::sc_start();
  if (trace) {
    sc_core::sc_close_vcd_trace_file(trace);
    r.wave_tmp = tmp_stem + ".vcd";
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace brdf::render
