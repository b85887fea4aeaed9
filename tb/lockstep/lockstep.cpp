// brdf-lockstep: the SystemC model, the Verilated RTL and the golden
// reference on one clock and one stimulus, compared on every cycle.
//
// One sc_clock. On its falling edge a stimulus SC_METHOD drives the inputs of
// the next rising edge and a checker SC_METHOD monitors the inputs the last
// rising edge sampled, steps the golden model with them and compares its
// prediction with the outputs of each model: out_valid, spec and range_err,
// on every cycle, bubbles and resets included (data registers load every
// cycle, so their values are defined throughout). The first mismatch is
// printed with its cycle and stimulus, and the run exits 1.
//
// --trace-rtl / --trace-sc write each model's waveform (docs/waveforms.md);
// a failing run writes them too, complete up to the cycle that failed.
//
// --seg runs the segmented quadratic instead (docs/seg.md): the Verilated
// brdf_seg, the SystemC BrdfSeg and seg::seg_unit behind the same delay
// line, on the same stimuli (the directed set with the segment boundaries
// added), the same checker and the same faults.
//
// --stream runs the stream wrapper instead: the Verilated brdf_stream, the
// SystemC BrdfStream and a golden queue model of the handshake
// (stream_bench.h, docs/stream.md).
#include <sys/wait.h>
#include <sysc/tracing/sc_tracing_ids.h>
#include <unistd.h>

#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/cli.h"
#include "brdf/fields.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/prom.h"
#include "brdf/prom_image.h"
#include "brdf/seg_image.h"
#include "brdf/seg_unit.h"
#include "brdf/squarings.h"
#include "brdf/temp_files.h"
#include "brdf_sc/brdf_block.h"
#include "brdf_sc/brdf_seg.h"
#include "golden_model.h"
#include "rtl_block.h"
#include "stimulus.h"
#include "stream_bench.h"
#include "wave_io.h"

#ifndef BRDF_ROM_DIR
#error "BRDF_ROM_DIR: the directory of the committed PROM images, set by CMake"
#endif

namespace brdf::lockstep {
namespace {

constexpr const char* kProg = "brdf-lockstep";

enum class Model { kSc, kRtl };
const char* model_name(Model m) { return m == Model::kSc ? "sc" : "rtl"; }

// --fault MODEL:KIND:...: a deliberate error, injected by the bench (never by
// the models) to prove that the checker reports it.
struct Fault {
  enum class Kind { kLsb, kValid, kRange, kReset, kProm } kind;
  Model model;
  int64_t cycle = -1;             // lsb, valid, range, reset: the cycle it acts on
  uint32_t address = 0, bit = 0;  // prom: the word and bit flipped in that model's image
};

const char* kFaultHelp =
    "MODEL:KIND:ARGS, MODEL sc or rtl: lsb:CYCLE, valid:CYCLE, range:CYCLE flip spec bit 0, "
    "out_valid or range_err as the checker sees them at that cycle; reset:CYCLE keeps that "
    "model's rst_n high at the rising edge of that cycle when the stimulus resets; "
    "prom:ADDR:BIT flips one bit of one word of that model's copy of the PROM image";

std::optional<uint64_t> parse_uint(const std::string& s) {
  return cli::parse_unsigned(s, INT64_MAX);
}

// An empty string on success, else what was expected.
std::string parse_fault(const std::string& text, const PromFormat& f, Fault& out) {
  const std::vector<std::string> parts = cli::split_fields(text, ':');
  const std::string where = "--fault " + text + ": ";
  if (parts.size() < 3) return where + "expected " + kFaultHelp;
  const auto model = cli::choose<Model>(parts[0], {{"sc", Model::kSc}, {"rtl", Model::kRtl}});
  if (!model) return where + "MODEL: expected sc or rtl, got '" + parts[0] + "'";
  out.model = *model;
  const std::string& kind = parts[1];
  if (kind == "prom") {
    if (parts.size() != 4) return where + "expected MODEL:prom:ADDR:BIT";
    const auto addr = parse_uint(parts[2]);
    const auto bit = parse_uint(parts[3]);
    if (!addr || *addr >= static_cast<uint64_t>(fmt::kPromDepth))
      return where + "ADDR: expected 0.." + std::to_string(fmt::kPromDepth - 1);
    if (!bit || *bit >= static_cast<uint64_t>(f.word_bits))
      return where + "BIT: expected 0.." + std::to_string(f.word_bits - 1) + " (word_bits)";
    out.kind = Fault::Kind::kProm;
    out.address = static_cast<uint32_t>(*addr);
    out.bit = static_cast<uint32_t>(*bit);
    return {};
  }
  if (kind == "lsb")
    out.kind = Fault::Kind::kLsb;
  else if (kind == "valid")
    out.kind = Fault::Kind::kValid;
  else if (kind == "range")
    out.kind = Fault::Kind::kRange;
  else if (kind == "reset")
    out.kind = Fault::Kind::kReset;
  else
    return where + "KIND: expected lsb, valid, range, reset or prom, got '" + kind + "'";
  const auto cycle = parse_uint(parts[2]);
  if (parts.size() != 3 || !cycle) return where + "expected MODEL:" + kind + ":CYCLE";
  out.cycle = static_cast<int64_t>(*cycle);
  return {};
}

std::string describe(const Outputs& o) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "out_valid=%d spec=0x%05x range_err=%d", o.valid, o.spec,
                o.range_err);
  return buf;
}

std::string describe(const Inputs& in) {
  char buf[120];
  std::snprintf(buf, sizeof buf, "rst_n=%d in_valid=%d n=%u cos=0x%05x (%.6f)", in.rst_n, in.valid,
                in.n, in.cos, static_cast<double>(fixed::decode_cos(in.cos)) / fmt::kCosOne);
  return buf;
}

// The signals of one model that are its own: its view of rst_n (so that a
// reset fault can withhold a reset from it alone) and its outputs.
struct ModelSignals {
  sc_core::sc_signal<bool> rst_n;  // false: reset until the first vector
  sc_core::sc_signal<bool> out_valid;
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kOutBits>> spec;
  sc_core::sc_signal<bool> range_err;
};

// What the bench and the checker see of one model, and the faults to inject.
struct Probe {
  Model model;
  ModelSignals* sig;
  std::vector<Fault> faults;  // lsb, valid, range, reset

  bool reset_withheld(int64_t cycle) const {
    for (const Fault& f : faults)
      if (f.kind == Fault::Kind::kReset && f.cycle == cycle) return true;
    return false;
  }
};

// What one simulation found (status 1: a mismatch) and the seconds it took.
struct RunResult {
  int status = 0;
  int64_t cycles = 0;
  uint64_t vectors = 0;
  uint64_t reset_cycles = 0;
  double seconds = 0;
};

// The segmented quadratic's PROM (--seg; else both empty): the image read,
// which the models load, and the table the golden reference computes.
struct SegProm {
  std::vector<uint64_t> image, table;
};

class Bench : public sc_core::sc_module {
 public:
  sc_core::sc_clock clk{"clk", 10, sc_core::SC_NS};
  sc_core::sc_signal<bool> rst_n{"rst_n", false};
  sc_core::sc_signal<bool> in_valid{"in_valid"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kNBits>> n{"n"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kCosBits>> cos{"cos"};

  SC_HAS_PROCESS(Bench);
  Bench(const sc_core::sc_module_name& name, Stimulus stimulus, GoldenModel golden)
      : sc_core::sc_module(name),
        stimulus_(std::move(stimulus)),
        golden_(std::move(golden)),
        // Cycle 0 samples the initial reset; vector i is sampled at cycle
        // i + 1 and seen at the outputs latency - 1 cycles later.
        last_cycle_(static_cast<int64_t>(stimulus_.length()) + golden_.latency() - 1) {
    SC_METHOD(drive);
    sensitive << clk.negedge_event();
    dont_initialize();
    SC_METHOD(check);
    sensitive << clk.negedge_event();
    dont_initialize();
    SC_METHOD(stop);
    sensitive << stop_event_;
    dont_initialize();
  }

  template <typename Block>
  void attach(Block& block, Model model, std::vector<Fault> faults) {
    auto sig = std::make_unique<ModelSignals>();
    block.clk(clk);
    block.rst_n(sig->rst_n);
    block.in_valid(in_valid);
    block.n(n);
    block.cos(cos);
    block.out_valid(sig->out_valid);
    block.spec(sig->spec);
    block.range_err(sig->range_err);
    probes_.push_back(Probe{model, sig.get(), std::move(faults)});
    signals_.push_back(std::move(sig));
  }

  // What the run found so far; its seconds are the caller's to measure.
  const RunResult& result() const { return result_; }

 private:
  void drive() {
    const Inputs v = stimulus_.next();
    ++drive_cycle_;  // the cycle whose rising edge samples v
    rst_n.write(v.rst_n);
    for (const Probe& p : probes_) p.sig->rst_n.write(v.rst_n || p.reset_withheld(drive_cycle_));
    in_valid.write(v.valid);
    n.write(v.n);
    cos.write(v.cos);
  }

  void check() {
    // The signals still hold what the last rising edge sampled: drive()'s
    // writes of this edge take effect only after this evaluation phase.
    const Inputs in{rst_n.read(), in_valid.read(), static_cast<uint32_t>(n.read()),
                    static_cast<uint32_t>(cos.read())};
    const Prediction& p = golden_.step(in, result_.cycles);
    result_.vectors += in.rst_n && in.valid;
    result_.reset_cycles += !in.rst_n;
    bool ok = true;
    Outputs got[2];
    for (size_t i = 0; i < probes_.size(); ++i) {
      got[i] = see(probes_[i]);
      ok &= got[i] == p.out;
    }
    if (!ok) {
      report(p, got);
      result_.status = 1;
      stop_event_.notify(sc_core::sc_time(1, sc_core::SC_PS));
      return;
    }
    if (result_.cycles++ == last_cycle_) stop_event_.notify(sc_core::sc_time(1, sc_core::SC_PS));
  }

  // A moment after the last check, so that its time step (the falling edge,
  // the inputs it drove) is complete in the waveforms: SystemC traces a time
  // step only once it is over.
  void stop() { sc_core::sc_stop(); }

  Outputs see(const Probe& probe) const {
    Outputs o{probe.sig->out_valid.read(), static_cast<uint32_t>(probe.sig->spec.read()),
              probe.sig->range_err.read()};
    for (const Fault& f : probe.faults) {
      if (f.cycle != result_.cycles) continue;
      if (f.kind == Fault::Kind::kLsb) o.spec ^= 1u;
      if (f.kind == Fault::Kind::kValid) o.valid = !o.valid;
      if (f.kind == Fault::Kind::kRange) o.range_err = !o.range_err;
    }
    return o;
  }

  void report(const Prediction& p, const Outputs* got) const {
    std::string bad;
    for (size_t i = 0; i < probes_.size(); ++i)
      if (got[i] != p.out)
        bad += std::string(bad.empty() ? "" : " and ") + model_name(probes_[i].model);
    std::fprintf(stderr, "%s: mismatch at cycle %" PRId64 " in %s\n", kProg, result_.cycles,
                 bad.c_str());
    if (p.from_reset)
      std::fprintf(stderr, "  stimulus: none since the reset sampled at cycle %" PRId64 "\n",
                   p.source_cycle);
    else
      std::fprintf(stderr, "  stimulus: cycle %" PRId64 " %s\n", p.source_cycle,
                   describe(p.source).c_str());
    std::fprintf(stderr, "  expected: %s\n", describe(p.out).c_str());
    for (size_t i = 0; i < probes_.size(); ++i)
      std::fprintf(stderr, "  %-8s  %s  %s\n",
                   (std::string(model_name(probes_[i].model)) + ":").c_str(),
                   describe(got[i]).c_str(), got[i] == p.out ? "ok" : "MISMATCH");
  }

  Stimulus stimulus_;
  GoldenModel golden_;
  int64_t last_cycle_;
  sc_core::sc_event stop_event_;
  std::vector<std::unique_ptr<ModelSignals>> signals_;
  std::vector<Probe> probes_;
  int64_t drive_cycle_ = 0;
  RunResult result_;  // cycles: the cycle check() sees next
};

struct Options {
  std::string stimulus = "all";
  uint64_t seed = 0;
  bool seed_given = false;
  uint64_t cycles = 1000000;
  std::string prom;  // default: the committed image of --squarings
  int squarings = 0;
  int pipeline = 0;
  std::string manifest;
  std::string models = "both";
  bool bench = false;
  bool stream = false;
  bool seg = false;
  int out_reg = 0;  // --stream: the wrapper's OutReg
  std::string vectors_out;
  std::vector<std::string> faults;
  std::string trace_rtl, trace_sc, trace_format;
  bool with_sc() const { return models == "both" || models == "sc"; }
  bool with_rtl() const { return models == "both" || models == "rtl"; }
};

// A waveform to write: where, and in which format.
struct TraceRequest {
  std::string path;
  wave::Format format;
};

// One elaboration and simulation (SystemC allows one per process). A
// waveform that cannot be written leaves its reason in trace_error.
// table: the golden reference's PROM words, computed (not read).
RunResult simulate(const Options& opt, const LoadedProm& image, const std::vector<uint32_t>& table,
                   const SegProm& seg, const std::vector<Fault>& faults, bool with_sc,
                   bool with_rtl, std::vector<Inputs> directed, uint64_t random_cycles,
                   const std::optional<TraceRequest>& rtl_trace,
                   const std::optional<TraceRequest>& sc_trace, std::string& trace_error) {
  const int reset_period =
      opt.stimulus == "resets" ? RandomStimulus::kOftenPeriodLog2 : RandomStimulus::kRarePeriodLog2;
  Bench bench("bench",
              Stimulus(std::move(directed), random_cycles, RandomStimulus(opt.seed, reset_period)),
              opt.seg ? GoldenModel(seg.table)
                      : GoldenModel(table, image.format.frac_bits, image.squarings,
                                    image.format.word_bits, opt.pipeline));

  auto faults_of = [&](Model m, bool prom) {
    std::vector<Fault> v;
    for (const Fault& f : faults)
      if (f.model == m && (f.kind == Fault::Kind::kProm) == prom) v.push_back(f);
    return v;
  };
  auto image_of = [&](Model m) {
    LoadedProm copy = image;
    for (const Fault& f : faults_of(m, true)) copy.words[f.address] ^= uint32_t{1} << f.bit;
    return copy;
  };
  auto seg_image_of = [&](Model m) {
    std::vector<uint64_t> copy = seg.image;
    for (const Fault& f : faults_of(m, true)) copy[f.address] ^= uint64_t{1} << f.bit;
    return copy;
  };

  // Verilator writes FST, SystemC VCD; TraceOutput converts when asked for
  // the other.
  std::unique_ptr<wave::TraceOutput> rtl_out, sc_out;
  if (with_rtl && rtl_trace)
    rtl_out =
        std::make_unique<wave::TraceOutput>(rtl_trace->path, rtl_trace->format, wave::Format::kFst);
  if (with_sc && sc_trace)
    sc_out =
        std::make_unique<wave::TraceOutput>(sc_trace->path, sc_trace->format, wave::Format::kVcd);

  std::unique_ptr<sc_core::sc_module> sc_model;
  std::unique_ptr<RtlBlock> rtl_model;
  sc_core::sc_trace_file* sc_file = nullptr;
  // The SystemC model on the bench, traced under the RTL's top scope.
  auto attach_sc = [&](auto model, const char* scope) {
    bench.attach(*model, Model::kSc, faults_of(Model::kSc, false));
    if (sc_out) {
      sc_file = sc_core::sc_create_vcd_trace_file(sc_out->writer_stem().c_str());
      sc_file->set_time_unit(1, sc_core::SC_PS);
      model->trace(sc_file, scope);
    }
    sc_model = std::move(model);
  };
  if (with_sc && opt.seg)
    attach_sc(std::make_unique<sc::BrdfSeg>(
                  "sc", seg::LoadedSegTable{seg_image_of(Model::kSc), opt.prom, ""}),
              "brdf_seg");
  else if (with_sc)
    attach_sc(std::make_unique<sc::BrdfBlock>("sc", image_of(Model::kSc), opt.pipeline),
              "brdf_block");
  if (with_rtl) {
    const std::string fst = rtl_out ? rtl_out->writer_path() : "";
    rtl_model = opt.seg ? std::make_unique<RtlBlock>("rtl", seg_image_of(Model::kRtl), fst)
                        : std::make_unique<RtlBlock>("rtl", image_of(Model::kRtl).words, fst,
                                                     image.squarings, opt.pipeline);
    bench.attach(*rtl_model, Model::kRtl, faults_of(Model::kRtl, false));
  }

  const auto t0 = std::chrono::steady_clock::now();
  sc_core::sc_start();
  const auto t1 = std::chrono::steady_clock::now();

  // Closed and put in place whatever the outcome: the waveform of a failing
  // run is the one wanted most.
  if (rtl_model) rtl_model->close_trace();
  if (rtl_out) trace_error = rtl_out->finish();
  if (sc_file) sc_core::sc_close_vcd_trace_file(sc_file);
  if (sc_out && trace_error.empty()) trace_error = sc_out->finish();
  RunResult r = bench.result();
  r.seconds = std::chrono::duration<double>(t1 - t0).count();
  return r;
}

void print_run(const char* what, const RunResult& r) {
  std::printf("%s: vectors %" PRIu64 ", cycles %" PRId64 " (%" PRIu64
              " in reset), mismatches %d, %.3f s, %.3g cycles/s\n",
              what, r.vectors, r.cycles, r.reset_cycles, r.status == 1 ? 1 : 0, r.seconds,
              r.seconds > 0 ? static_cast<double>(r.cycles) / r.seconds : 0.0);
}

void add_options(brdf::cli::App& app, Options& opt) {
  app.add_option("--stimulus", opt.stimulus,
                 "directed (hard cases, bubbles, resets), wave (a shorter directed set, the "
                 "waveform regression's), random (--cycles of them), resets (random with a "
                 "reset about every 16 cycles) or all (directed, then random)")
      ->check(brdf::cli::IsMember({"directed", "wave", "random", "resets", "all"}))
      ->capture_default_str();
  app.add_option("--seed", opt.seed, "seed of the random stimulus (default: drawn and printed)")
      ->each([&](const std::string&) { opt.seed_given = true; });
  app.add_option("--cycles", opt.cycles, "cycles of random stimulus (random, resets, all)")
      ->capture_default_str();
  app.add_option("--squarings", opt.squarings,
                 "squaring stages of the block, 0..3: the RTL built with that Squarings, the "
                 "SystemC model and the golden reference with that many stages")
      ->capture_default_str();
  app.add_option("--pipeline", opt.pipeline,
                 "the block's Pipeline, 0 or 1 (docs/pipeline.md): the RTL and the SystemC "
                 "model built with it, the golden reference with its latency; the same results")
      ->capture_default_str();
  app.add_option("--prom", opt.prom,
                 "$readmemh PROM image (default: rom/a_coeffs.hex, rom/a_coeffs_kK.hex with "
                 "--squarings K); its manifest's squarings must be K");
  app.add_option("--manifest", opt.manifest, "its JSON manifest (default: the image with .json)");
  app.add_option("--models", opt.models,
                 "models checked against the golden reference: both (sc and rtl), sc, rtl or "
                 "none (the floor)")
      ->check(brdf::cli::IsMember({"both", "sc", "rtl", "none"}))
      ->capture_default_str();
  app.add_flag("--bench", opt.bench,
               "also run the floor (clock, stimulus and checker, no models) in a child process "
               "first and print the ratio");
  app.add_flag("--seg", opt.seg,
               "the segmented quadratic instead of the block (docs/seg.md): the Verilated "
               "brdf_seg, the SystemC BrdfSeg and seg::seg_unit, latency 4; --prom then names "
               "the image's directory (default: rom/seg)");
  app.add_flag("--stream", opt.stream,
               "the stream wrapper instead of the block: the Verilated brdf_stream, the SystemC "
               "BrdfStream and a golden queue model, under a seeded random source and sink for "
               "--cycles cycles, then drained (docs/stream.md); --stimulus does not apply");
  app.add_option("--out-reg", opt.out_reg,
                 "with --stream: the wrapper's OutReg, 0 (the source port falls through from "
                 "the FIFO) or 1 (it comes from an output register, one clock later), for the "
                 "Verilated brdf_stream, BrdfStream and the golden reference alike")
      ->capture_default_str();
  app.add_option("--vectors-out", opt.vectors_out,
                 "with --stream: write the inputs of every clock edge to PREFIX.stim and the "
                 "Verilated brdf_stream's outputs after it to PREFIX.out, when all agree (for "
                 "the Icarus replay, tb/rtl/brdf_stream_replay_tb.v)");
  app.add_option("--fault", opt.faults, std::string(kFaultHelp) + "; " + kStreamFaultHelp);
  app.add_option("--trace-rtl", opt.trace_rtl,
                 "write the RTL's waveform to this file (off by default)");
  app.add_option("--trace-sc", opt.trace_sc,
                 "write the SystemC model's waveform to this file (off by default)");
  app.add_option("--trace-format", opt.trace_format, wave::kTraceFormatHelp)
      ->check(brdf::cli::IsMember({"vcd", "fst"}));
}

// The image of --prom, checked against --squarings and, with the RTL, its
// widths: 0, or 2 after saying why.
int load_image(Options& opt, LoadedProm& image) {
  if (opt.squarings < 0 || opt.squarings > fmt::kMaxSquarings) {
    std::fprintf(stderr, "%s: --squarings: expected 0..%d, got %d\n", kProg, fmt::kMaxSquarings,
                 opt.squarings);
    return 2;
  }
  if (opt.pipeline < 0 || opt.pipeline > fmt::kMaxPipeline) {
    std::fprintf(stderr, "%s: --pipeline: expected 0..%d, got %d\n", kProg, fmt::kMaxPipeline,
                 opt.pipeline);
    return 2;
  }
  if (opt.prom.empty()) opt.prom = BRDF_ROM_DIR "/" + prom_basename(opt.squarings) + ".hex";
  image = load_checked_prom(opt.prom, opt.manifest);
  if (!image.error.empty()) {
    std::fprintf(stderr, "%s: %s\n", kProg, image.error.c_str());
    return 2;
  }
  if (image.squarings != opt.squarings) {
    std::fprintf(stderr,
                 "%s: %s: an image for %d squarings (its manifest); expected %d (--squarings)\n",
                 kProg, opt.prom.c_str(), image.squarings, opt.squarings);
    return 2;
  }
  if (const std::string why = check_squarings_format(image.squarings, image.format); !why.empty()) {
    std::fprintf(stderr, "%s: %s: %s\n", kProg, opt.prom.c_str(), why.c_str());
    return 2;
  }
  // Both models' widths are fixed when they are built, from format.h: the
  // Verilated RTL's parameters AW and AFrac and the SystemC model's types.
  // Only the RTL takes other widths, through those parameters (as the cost
  // sweep builds each configuration of model/cost/configs.txt).
  if ((opt.with_rtl() || opt.with_sc()) && (image.format.word_bits != fmt::kAWordDefault ||
                                            image.format.frac_bits != fmt::kAFracDefault)) {
    std::fprintf(stderr,
                 "%s: %s: word_bits %d, frac_bits %d; brdf-lockstep's RTL and SystemC model "
                 "are built for %d and %d (other widths: the RTL's parameters AW and AFrac, "
                 "as scripts/cost builds them from model/cost/configs.txt)\n",
                 kProg, opt.prom.c_str(), image.format.word_bits, image.format.frac_bits,
                 fmt::kAWordDefault, fmt::kAFracDefault);
    return 2;
  }
  return 0;
}

// The faults of --fault: 0, or 2 after saying why.
int parse_faults(const Options& opt, const LoadedProm& image, std::vector<Fault>& faults) {
  for (const std::string& text : opt.faults) {
    Fault f{};
    // A planted PROM fault may flip any bit of the word, j included.
    const PromFormat word = opt.seg ? PromFormat{seg::kWordBits, 0}
                                    : PromFormat{squarings_word_bits(image.squarings, image.format),
                                                 image.format.frac_bits};
    if (const std::string why = parse_fault(text, word, f); !why.empty()) {
      std::fprintf(stderr, "%s: %s\n", kProg, why.c_str());
      return 2;
    }
    if ((f.model == Model::kSc && !opt.with_sc()) || (f.model == Model::kRtl && !opt.with_rtl())) {
      std::fprintf(stderr, "%s: --fault %s: model %s is not in --models %s\n", kProg, text.c_str(),
                   model_name(f.model), opt.models.c_str());
      return 2;
    }
    faults.push_back(f);
  }
  return 0;
}

// The waveforms of --trace-rtl and --trace-sc (traces[0], traces[1]),
// each checked to be creatable now rather than after the simulation: 0, or 2
// after saying why.
int check_traces(const Options& opt, std::optional<TraceRequest> (&traces)[2]) {
  for (int i = 0; i < 2; ++i) {
    const std::string& path = i == 0 ? opt.trace_rtl : opt.trace_sc;
    if (path.empty()) continue;
    const char* option = i == 0 ? "--trace-rtl" : "--trace-sc";
    if (!(i == 0 ? opt.with_rtl() : opt.with_sc())) {
      std::fprintf(stderr, "%s: %s: model %s is not in --models %s\n", kProg, option,
                   i == 0 ? "rtl" : "sc", opt.models.c_str());
      return 2;
    }
    std::string why;
    const auto format = wave::format_for(path, opt.trace_format, why);
    if (!format) {
      std::fprintf(stderr, "%s: %s %s\n", kProg, option, why.c_str());
      return 2;
    }
    // Fail now rather than after the simulation.
    const brdf::temp_files::Tracked probe(path + ".tmp");
    if (FILE* f = std::fopen((path + ".tmp").c_str(), "w")) {
      std::fclose(f);
      std::remove((path + ".tmp").c_str());
    } else {
      std::fprintf(stderr, "%s: %s %s: cannot create\n", kProg, option, path.c_str());
      return 2;
    }
    traces[i] = TraceRequest{path, *format};
  }
  return 0;
}

// The floor (clock, stimulus and checker, no models) in a process of its
// own, since SystemC elaborates only once; nullopt after saying why it failed.
std::optional<RunResult> run_floor(const Options& opt, const LoadedProm& image,
                                   const std::vector<uint32_t>& table, const SegProm& seg,
                                   const std::vector<Inputs>& directed, uint64_t random_cycles) {
  // The floor in a process of its own, since SystemC elaborates only once.
  int fds[2];
  if (pipe(fds) != 0) {
    std::fprintf(stderr, "%s: --bench: cannot create a pipe\n", kProg);
    return std::nullopt;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    std::fprintf(stderr, "%s: --bench: cannot fork\n", kProg);
    return std::nullopt;
  }
  if (pid == 0) {
    close(fds[0]);
    std::string ignored;
    const RunResult r = simulate(opt, image, table, seg, {}, false, false, directed, random_cycles,
                                 {}, {}, ignored);
    const bool sent = write(fds[1], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
    _exit(sent ? 0 : 2);
  }
  close(fds[1]);
  RunResult r;
  const bool got = read(fds[0], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
  close(fds[0]);
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  if (!got || !WIFEXITED(wstatus) || WEXITSTATUS(wstatus) != 0) {
    std::fprintf(stderr, "%s: --bench: the floor run failed\n", kProg);
    return std::nullopt;
  }
  return r;
}

// --stream: the wrapper's bench, once its options are checked.
int run_stream_bench(Options& opt, const LoadedProm& image) {
  if (opt.bench || !opt.trace_rtl.empty() || !opt.trace_sc.empty()) {
    std::fprintf(stderr, "%s: --stream: no --bench, --trace-rtl or --trace-sc\n", kProg);
    return 2;
  }
  if (!opt.vectors_out.empty() && !opt.with_rtl()) {
    std::fprintf(stderr, "%s: --vectors-out: expected --models both or rtl (it records the RTL)\n",
                 kProg);
    return 2;
  }
  if (!opt.vectors_out.empty())
    if (const std::string why =
            check_writable({opt.vectors_out + ".stim", opt.vectors_out + ".out"});
        !why.empty())
      return brdf::cli::fail(kProg, 2, why);
  if (!opt.seed_given) opt.seed = std::random_device{}();
  StreamConfig config;
  config.seed = opt.seed;
  config.cycles = opt.cycles;
  config.with_sc = opt.with_sc();
  config.with_rtl = opt.with_rtl();
  config.out_reg = opt.out_reg == 1;
  config.faults = opt.faults;
  config.prom_path = opt.prom;
  config.vectors_out = opt.vectors_out;
  return run_stream(config, image, prom_table_squarings(image.squarings, image.format));
}

// --seg: the image of --prom (a directory, default rom/seg), checked, and
// the table the golden reference computes: 0, or 2 after saying why.
int load_seg(Options& opt, SegProm& seg) {
  if (opt.squarings != 0 || opt.pipeline != 0 || opt.stream || !opt.manifest.empty())
    return brdf::cli::fail(kProg, 2,
                           "--seg: no --squarings, --pipeline, --stream or --manifest (the "
                           "image's directory holds its manifest)");
  if (opt.prom.empty()) opt.prom = BRDF_ROM_DIR "/seg";
  const seg::LoadedSegTable image = seg::load_checked_seg_table(opt.prom);
  if (!image.error.empty()) return brdf::cli::fail(kProg, 2, image.error);
  seg.image = image.words;
  seg.table = seg::seg_table();
  return 0;
}

// The block's (or, with --seg, the segmented quadratic's) lockstep.
int run_lockstep(Options& opt, const LoadedProm& image, const SegProm& seg) {
  std::vector<Fault> faults;
  if (const int rc = parse_faults(opt, image, faults); rc != 0) return rc;
  std::optional<TraceRequest> traces[2];  // rtl, sc
  if (const int rc = check_traces(opt, traces); rc != 0) return rc;
  const bool with_sc = opt.with_sc(), with_rtl = opt.with_rtl();
  if (!opt.seed_given) opt.seed = std::random_device{}();

  std::vector<Inputs> directed;
  // The hard cos codes of each n depend on its a (the clamp's edge).
  const std::vector<uint32_t> table = prom_table_squarings(image.squarings, image.format);
  std::vector<uint32_t> a_words = table;
  for (uint32_t& w : a_words) w = fixed::squarings_a(w, image.format.word_bits);
  if (opt.stimulus == "directed" || opt.stimulus == "all")
    directed = directed_vectors(a_words, image.format.frac_bits);
  if (opt.seg && (opt.stimulus == "directed" || opt.stimulus == "all")) {
    const std::vector<Inputs> edges = seg_boundary_vectors();
    directed.insert(directed.end(), edges.begin(), edges.end());
  }
  if (opt.stimulus == "wave") directed = wave_vectors(a_words, image.format.frac_bits);
  const uint64_t random_cycles =
      opt.stimulus == "directed" || opt.stimulus == "wave" ? 0 : opt.cycles;
  std::printf("%s: %sstimulus %s (%zu directed + %" PRIu64 " random cycles), seed %" PRIu64
              ", models %s, prom %s\n",
              kProg, opt.seg ? "segmented quadratic, " : "", opt.stimulus.c_str(), directed.size(),
              random_cycles, opt.seed, opt.models.c_str(), opt.prom.c_str());
  std::fflush(stdout);

  std::optional<RunResult> floor;
  if (opt.bench && !(floor = run_floor(opt, image, table, seg, directed, random_cycles))) return 2;

  std::string trace_error;
  const RunResult r = simulate(opt, image, table, seg, faults, with_sc, with_rtl, directed,
                               random_cycles, traces[0], traces[1], trace_error);
  if (floor) print_run("floor (clock, stimulus, checker, no models)", *floor);
  print_run(("lockstep (" + std::string(with_sc && with_rtl ? "sc, rtl" : opt.models) + ", golden)")
                .c_str(),
            r);
  if (floor && r.seconds > 0)
    std::printf("ratio: the lockstep runs at %.2f of the floor's cycles/s\n",
                floor->seconds / r.seconds * static_cast<double>(r.cycles) /
                    static_cast<double>(floor->cycles));
  if (!trace_error.empty()) {
    std::fprintf(stderr, "%s: %s\n", kProg, trace_error.c_str());
    return 2;
  }
  for (int i = 0; i < 2; ++i)
    if (traces[i])
      std::printf("waveform of %s: %s\n", i == 0 ? "rtl" : "sc", traces[i]->path.c_str());
  return r.status;
}

int run(int argc, char** argv) {
  Options opt;
  brdf::cli::App app{
      "Three-way lockstep of the block: the SystemC model, the Verilated RTL and the golden "
      "reference, compared on every clock cycle."};
  app.exit_codes("0 all agree, 1 a mismatch (printed), 2 bad usage or input.");
  add_options(app, opt);
  if (const auto rc = brdf::cli::parse(app, argc, argv, kProg)) return *rc;
  if (opt.out_reg != 0 && (opt.out_reg != 1 || !opt.stream)) {
    std::fprintf(stderr, "%s: --out-reg: expected 0 or 1, with --stream; got %d%s\n", kProg,
                 opt.out_reg, opt.stream ? "" : " without --stream");
    return 2;
  }
  LoadedProm image;  // --seg: the block's formats, for the directed set's codes
  SegProm seg;
  if (opt.seg) {
    if (const int rc = load_seg(opt, seg); rc != 0) return rc;
  } else if (const int rc = load_image(opt, image); rc != 0) {
    return rc;
  }
  if (opt.pipeline != 0 && opt.stream) {
    std::fprintf(stderr, "%s: --pipeline: the stream wrapper has the paper's block only\n", kProg);
    return 2;
  }
  if (opt.stream) return run_stream_bench(opt, image);
  return run_lockstep(opt, image, seg);
}

}  // namespace
}  // namespace brdf::lockstep

int sc_main(int argc, char** argv) {
  // No note on sc_stop(): a mismatch has its own report.
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO,
                                          sc_core::SC_DO_NOTHING);
  // Nor on the waveform's time unit, which is always 1 ps.
  sc_core::sc_report_handler::set_actions(sc_core::SC_ID_TRACING_TIMESCALE_UNIT_, sc_core::SC_INFO,
                                          sc_core::SC_DO_NOTHING);
  try {
    return brdf::lockstep::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", brdf::lockstep::kProg, e.what());
    return 2;
  }
}

// SystemC prints its banner on entry to sc_elab_and_sim unless told not to.
int main(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
  return sc_core::sc_elab_and_sim(argc, argv);
}
