// The Verilated RTL driven from a plain C++ loop: no SystemC kernel, two
// eval() per clock (Verilator sees a rising edge only after a falling one).
// The block of each k is its own class (brdf_rtl_k<K>), as is the pow unit
// of each configuration (brdf_render_pow_<id>, render_pow_models.h).
#include <chrono>
#include <stdexcept>

#include "Vbrdf_block.h"
#include "Vbrdf_block_k1.h"
#include "Vbrdf_block_k2.h"
#include "Vbrdf_block_k3.h"
#include "Vbrdf_seg.h"
#include "brdf/of_squarings.h"
#include "brdf/verilated_block.h"
#include "brdf/verilated_pow.h"
#include "engines.h"
#include "render_pow_models.h"

namespace brdf::render {
namespace {

// One sample a clock, back to back, from a model out of reset (cycles
// counts the reset edge); the sample driven before rising edge k is on the
// outputs after edge k + latency - 1.
template <typename Model>
void stream(Model& m, const std::vector<Sample>& samples, size_t latency, EngineRun& r) {
  r.spec.resize(samples.size());
  r.cycles = 1;
  const size_t count = samples.size();
  const size_t edges = count + latency - 1;
  for (size_t k = 0; k < edges; ++k) {
    const bool valid = k < count;
    m.in_valid_i = valid;
    m.n_i = valid ? samples[k].n : 0;
    m.cos_i = valid ? samples[k].cos_bits : 0;
    m.clk_i = 1;
    m.eval();
    ++r.cycles;
    if (k + 1 >= latency) {
      const size_t j = k + 1 - latency;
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
}

// The block of the image's k; its image named at run time.
void run_block(const std::vector<Sample>& samples, const BlockConfig& config, EngineRun& r) {
  verilated::with_class_of_squarings<Vbrdf_block, Vbrdf_block_k1, Vbrdf_block_k2, Vbrdf_block_k3>(
      config.squarings, [&](auto tag) {
        using Model = typename decltype(tag)::type;
        // The image load_config checked (brdf::load_checked_prom) for every engine.
        verilated::VerilatedBlock<Model> block(verilated::PromImage::of_file(config.prom_path),
                                               "rtl");
        block.reset();
        stream(block.top(), samples, static_cast<size_t>(config.latency()), r);
      });
}

// A pow unit: its two ROMs each ask for their table at the first evaluation.
template <typename Model>
void run_pow_model(const std::vector<Sample>& samples, const BlockConfig& config, EngineRun& r) {
  VerilatedContext context;
  Model m(&context, "rtl");
  verilated::start_pow_unit(m, verilated::PromImage::of_file(config.pow_tables.log2_path),
                            verilated::PromImage::of_file(config.pow_tables.exp2_path));
  stream(m, samples, static_cast<size_t>(config.latency()), r);
  m.final();
}

void run_pow(const std::vector<Sample>& samples, const BlockConfig& config, EngineRun& r) {
  const std::string id = config.pow_config.id;
#define BRDF_RENDER_RUN_POW(ID) \
  if (id == #ID) return run_pow_model<Vbrdf_pow_##ID>(samples, config, r);
  BRDF_RENDER_POW_MODELS(BRDF_RENDER_RUN_POW)
#undef BRDF_RENDER_RUN_POW
  throw std::invalid_argument("rtl: no Verilated pow unit '" + id + "'");
}

// The segmented quadratic: its one PROM asks for the checked image.
void run_seg(const std::vector<Sample>& samples, const BlockConfig& config, EngineRun& r) {
  VerilatedContext context;
  Vbrdf_seg m(&context, "rtl");
  const verilated::PromImage prom = verilated::PromImage::of_file(config.seg_table.path);
  if (verilated::start_model(m, [&](const char*) { return prom.path(); }) != 1)
    throw std::runtime_error("rtl: the segmented quadratic's PROM did not ask for its image");
  stream(m, samples, static_cast<size_t>(config.latency()), r);
  m.final();
}

}  // namespace

EngineRun run_rtl(const std::vector<Sample>& samples, const BlockConfig& config) {
  EngineRun r;
  if (samples.empty()) return r;
  const auto t0 = std::chrono::steady_clock::now();
  if (config.pow)
    run_pow(samples, config, r);
  else if (config.seg)
    run_seg(samples, config, r);
  else
    run_block(samples, config, r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace brdf::render
