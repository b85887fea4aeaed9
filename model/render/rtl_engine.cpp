// The Verilated RTL driven from a plain C++ loop: no SystemC kernel, two
// eval() per clock (Verilator sees a rising edge only after a falling one).
#include <chrono>

#include "Vbrdf_block.h"
#include "brdf/verilated_block.h"
#include "engines.h"

namespace brdf::render {

std::string rtl_prom_file() { return BRDF_RENDER_PROM_FILE; }

EngineRun run_rtl(const std::vector<Sample>& samples) {
  EngineRun r;
  if (samples.empty()) return r;
  const auto t0 = std::chrono::steady_clock::now();
  // The image render.cpp checked (brdf::load_checked_prom) for every engine.
  verilated::VerilatedBlock<Vbrdf_block> block(verilated::PromImage::of_file(rtl_prom_file()),
                                               "rtl");
  Vbrdf_block& m = block.top();
  r.spec.resize(samples.size());
  block.reset();
  r.cycles = 1;

  // The sample driven before rising edge k is on the outputs after edge
  // k + kLatency - 1.
  const size_t count = samples.size();
  const size_t edges = count + fmt::kLatency - 1;
  for (size_t k = 0; k < edges; ++k) {
    const bool valid = k < count;
    m.in_valid_i = valid;
    m.n_i = valid ? samples[k].n : 0;
    m.cos_i = valid ? samples[k].cos_bits : 0;
    m.clk_i = 1;
    m.eval();
    ++r.cycles;
    if (k + 1 >= static_cast<size_t>(fmt::kLatency)) {
      const size_t j = k + 1 - fmt::kLatency;
      if (!m.out_valid_o || m.range_err_o) {
        r.error = "rtl: sample " + std::to_string(j) + ": out_valid " +
                  std::to_string(m.out_valid_o) + ", range_err " + std::to_string(m.range_err_o) +
                  " at cycle " + std::to_string(r.cycles) + "; expected 1 and 0";
        break;
      }
      r.spec[j] = m.spec_o;
    }
    m.clk_i = 0;
    m.eval();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace brdf::render
