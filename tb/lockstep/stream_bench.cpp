// The stream lockstep (stream_bench.h). One sc_clock; on its falling edge a
// single SC_METHOD first checks what the last rising edge did (the inputs it
// sampled into the golden queue model, the ports of each model after it),
// then drives the inputs of the next rising edge from the seeded source and
// sink. docs/stream.md describes what is compared.
#include "stream_bench.h"

#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <systemc>
#include <utility>
#include <vector>

#include "brdf/cli.h"
#include "brdf/fields.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf_sc/brdf_stream.h"
#include "rtl_stream.h"
#include "stimulus.h"
#include "stream_golden.h"

namespace brdf::lockstep {

const char* kStreamFaultHelp =
    "with --stream: sc|rtl:drop:K hides s_valid from that model on the edge that takes the K-th "
    "sample; sc|rtl:ready:CYCLE forces that model's m_ready high on the first edge from CYCLE on "
    "where the sink stalls a valid result; sc|rtl:lsb:K flips spec bit 0 of that model's K-th "
    "result as the checker sees it; sc|rtl:idle:CYCLE flips spec bit 0 as the checker sees it on "
    "the first cycle from CYCLE on where that model's m_valid is low; source:hold:K makes the "
    "source withdraw the first sample from "
    "the K-th on that is not taken at once (an AXI violation)";

namespace {

constexpr const char* kProg = "brdf-lockstep";

enum class Who { kSc, kRtl, kSource };
const char* who_name(Who w) { return w == Who::kSc ? "sc" : w == Who::kRtl ? "rtl" : "source"; }

struct StreamFault {
  enum class Kind { kDrop, kReady, kLsb, kIdle, kHold } kind;
  Who who;
  uint64_t arg = 0;  // drop, lsb, hold: a sample's index (1, 2, ...); ready: a cycle
  bool done = false;
};

// An empty string on success, else what was expected.
std::string parse_stream_fault(const std::string& text, StreamFault& out) {
  const std::vector<std::string> parts = cli::split_fields(text, ':');
  const std::string where = "--fault " + text + ": ";
  if (parts.size() != 3) return where + "expected " + kStreamFaultHelp;
  const auto who =
      cli::choose<Who>(parts[0], {{"sc", Who::kSc}, {"rtl", Who::kRtl}, {"source", Who::kSource}});
  if (!who) return where + "MODEL: expected sc, rtl or source, got '" + parts[0] + "'";
  out.who = *who;
  const std::string& kind = parts[1];
  if (out.who == Who::kSource) {
    if (kind != "hold") return where + "KIND: expected hold for the source, got '" + kind + "'";
    out.kind = StreamFault::Kind::kHold;
  } else if (kind == "drop") {
    out.kind = StreamFault::Kind::kDrop;
  } else if (kind == "ready") {
    out.kind = StreamFault::Kind::kReady;
  } else if (kind == "lsb") {
    out.kind = StreamFault::Kind::kLsb;
  } else if (kind == "idle") {
    out.kind = StreamFault::Kind::kIdle;
  } else {
    return where + "KIND: expected drop, ready, lsb or idle, got '" + kind + "'";
  }
  const std::string& num = parts[2];
  const std::optional<uint64_t> arg = cli::parse_unsigned(num, INT64_MAX);
  if (!arg)
    return where + "expected " + parts[0] + ":" + kind + ":" +
           (out.kind == StreamFault::Kind::kReady || out.kind == StreamFault::Kind::kIdle ? "CYCLE"
                                                                                          : "K");
  out.arg = *arg;
  if (out.kind != StreamFault::Kind::kReady && out.kind != StreamFault::Kind::kIdle && out.arg == 0)
    return where + "K: expected 1 or more (the first sample is 1)";
  return {};
}

// Runs of cycles, each of one kind drawn from the seeded generator: all
// high (full rate), all low (a stall, up to 3000 cycles), a random level
// of 5 to 95 % for 100 to 5099 cycles, or a short burst of coin flips.
class Phases {
 public:
  explicit Phases(uint64_t seed) : rng_(seed) {}
  bool next() {
    if (left_ == 0) pick();
    --left_;
    switch (mode_) {
      case 0:
        return true;
      case 1:
        return false;
      default:
        return static_cast<double>(rng_() >> 11) * 0x1p-53 < level_;
    }
  }

 private:
  void pick() {
    const uint64_t r = rng_();
    mode_ = static_cast<int>(r & 3);
    const uint64_t len = r >> 8;
    switch (mode_) {
      case 0:
        left_ = 1 + len % 2000;
        break;
      case 1:
        left_ = 1 + len % 3000;
        break;
      case 2:
        left_ = 100 + len % 5000;
        level_ = 0.05 + 0.9 * static_cast<double>((r >> 40) & 0xffff) / 65536.0;
        break;
      default:
        left_ = 1 + len % 50;
        level_ = 0.5;
        break;
    }
  }

  std::mt19937_64 rng_;
  int mode_ = 0;
  uint64_t left_ = 0;
  double level_ = 0.5;
};

// The signals of one model that are its own: its view of s_valid and
// m_ready (so that a fault can change them for it alone) and its outputs.
struct ModelSignals {
  sc_core::sc_signal<bool> s_valid, m_ready;
  sc_core::sc_signal<bool> s_ready, m_valid, m_range_err;
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kOutBits>> m_spec;
};

struct Probe {
  Who who;
  ModelSignals* sig;
};

std::string describe(const StreamOutputs& o) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "s_ready=%d m_valid=%d m_spec=0x%05x m_range_err=%d", o.s_ready,
                o.m_valid, o.m_spec, o.m_range_err);
  return buf;
}

std::string describe(const StreamInputs& in) {
  char buf[120];
  std::snprintf(buf, sizeof buf, "rst_n=%d s_valid=%d s_n=%u s_cos=0x%05x m_ready=%d", in.rst_n,
                in.s_valid, in.s_n, in.s_cos, in.m_ready);
  return buf;
}

struct StreamResult {
  int status = 0;
  int64_t cycles = 0;
  uint64_t reset_cycles = 0;
  uint64_t full_rate = 0;     // edges with a sample in and a result out
  uint64_t sink_stall = 0;    // edges with m_valid high and m_ready low
  uint64_t backpressure = 0;  // edges with s_valid high and s_ready low
  uint64_t accepted = 0, delivered = 0, lost = 0;
  uint64_t longest_full_rate = 0;  // consecutive edges at full rate
  uint64_t distinct = 0;           // deliveries whose result differs from the one before
  double seconds = 0;
};

class StreamBench : public sc_core::sc_module {
 public:
  sc_core::sc_clock clk{"clk", 10, sc_core::SC_NS};
  sc_core::sc_signal<bool> rst_n{"rst_n", false};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kNBits>> s_n{"s_n"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kCosBits>> s_cos{"s_cos"};

  SC_HAS_PROCESS(StreamBench);
  StreamBench(const sc_core::sc_module_name& name, const StreamConfig& config, StreamGolden golden,
              std::vector<StreamFault> faults)
      : sc_core::sc_module(name),
        golden_(std::move(golden)),
        faults_(std::move(faults)),
        random_cycles_(static_cast<int64_t>(config.cycles)),
        source_(config.seed),
        sink_(config.seed ^ 0x9e3779b97f4a7c15u),
        // 2^24: practically no resets from the data generator; the bench
        // draws its own.
        data_(config.seed ^ 0x2545f4914f6cdd1du, 24),
        resets_(config.seed ^ 0x5851f42d4c957f2du),
        mix_(config.seed ^ 0x14057b7ef767814fu) {
    SC_METHOD(tick);
    sensitive << clk.negedge_event();
    dont_initialize();
    SC_METHOD(stop);
    sensitive << stop_event_;
    dont_initialize();
  }

  template <typename Model>
  void attach(Model& m, Who who) {
    auto sig = std::make_unique<ModelSignals>();
    m.clk(clk);
    m.rst_n(rst_n);
    m.s_valid(sig->s_valid);
    m.s_ready(sig->s_ready);
    m.s_n(s_n);
    m.s_cos(s_cos);
    m.m_valid(sig->m_valid);
    m.m_ready(sig->m_ready);
    m.m_spec(sig->m_spec);
    m.m_range_err(sig->m_range_err);
    probes_.push_back(Probe{who, sig.get()});
    signals_.push_back(std::move(sig));
  }

  const StreamResult& result() const { return result_; }
  void record_vectors() { record_ = true; }
  const std::string& stim_text() const { return stim_; }
  const std::string& out_text() const { return out_; }

 private:
  void tick() {
    if (!check()) {
      result_.status = 1;
      stop_event_.notify(sc_core::sc_time(1, sc_core::SC_PS));
      return;
    }
    if (draining_ && !pending_ && golden_.outstanding() == 0 && ++idle_after_drain_ > 2) {
      stop_event_.notify(sc_core::sc_time(1, sc_core::SC_PS));
      return;
    }
    ++cycle_;
    if (cycle_ > random_cycles_) draining_ = true;
    drive();
  }

  void stop() { sc_core::sc_stop(); }

  // The edge of cycle_: false after reporting a mismatch or a broken rule.
  bool check() {
    const StreamInputs in = driven_;
    const StreamOutputs before = golden_.outputs();
    if (before.m_valid && in.rst_n && in.m_ready) {
      const uint32_t word = before.m_spec | (before.m_range_err ? 1u << fmt::kOutBits : 0u);
      result_.distinct += word != last_word_;
      last_word_ = word;
    }
    const StreamOutputs exp = golden_.step(in, cycle_);
    result_.cycles = cycle_ + 1;
    result_.reset_cycles += !in.rst_n;
    const bool full = golden_.took() && golden_.gave();
    result_.full_rate += full;
    run_ = full ? run_ + 1 : 0;
    if (run_ > result_.longest_full_rate) result_.longest_full_rate = run_;
    result_.sink_stall += in.rst_n && before.m_valid && !in.m_ready;
    result_.backpressure += in.rst_n && in.s_valid && !before.s_ready;
    result_.accepted = golden_.accepted();
    result_.delivered = golden_.delivered();
    result_.lost = golden_.lost_in_reset();

    // The sink port's rule, for the bench's own source: an offered sample
    // stays, unchanged, until it is taken (or a reset ends it).
    if (offered_untaken_ && in.rst_n &&
        (!in.s_valid || in.s_n != offered_.s_n || in.s_cos != offered_.s_cos)) {
      std::fprintf(stderr,
                   "%s: the source broke the AXI rule at cycle %" PRId64
                   ": %s before the transfer of the sample offered at cycle %" PRId64 "\n",
                   kProg, cycle_, in.s_valid ? "changed the data" : "dropped s_valid",
                   offered_cycle_);
      std::fprintf(stderr, "  offered: %s\n  now:     %s\n", describe(offered_).c_str(),
                   describe(in).c_str());
      return false;
    }
    if (in.rst_n && in.s_valid && !golden_.took()) {
      if (!offered_untaken_) offered_cycle_ = cycle_;
      offered_untaken_ = true;
      offered_ = in;
    } else {
      offered_untaken_ = false;
    }

    StreamOutputs got[2];
    bool bad[2] = {false, false};
    bool any = false;
    for (size_t i = 0; i < probes_.size(); ++i) {
      got[i] = see(probes_[i], exp);
      bad[i] =
          got[i].s_ready != exp.s_ready || got[i].m_valid != exp.m_valid ||
          (exp.m_valid && (got[i].m_spec != exp.m_spec || got[i].m_range_err != exp.m_range_err));
      any |= bad[i];
    }
    // The two implementations also show the same data while m_valid is low
    // (the block's output, a bubble's or a reset's): every bit, every cycle.
    if (record_) record(in, got);
    const bool split = probes_.size() == 2 &&
                       (got[0].m_spec != got[1].m_spec || got[0].m_range_err != got[1].m_range_err);
    if (!any && !split) return true;

    std::string where;
    for (size_t i = 0; i < probes_.size(); ++i)
      if (bad[i]) where += std::string(where.empty() ? "in " : " and ") + who_name(probes_[i].who);
    if (where.empty()) where = "between rtl and sc (data while m_valid is low)";
    std::fprintf(stderr, "%s: mismatch at cycle %" PRId64 " %s\n", kProg, cycle_, where.c_str());
    std::fprintf(stderr, "  inputs: %s\n", describe(in).c_str());
    if (exp.m_valid) {
      const Pending& p = golden_.front();
      std::fprintf(stderr,
                   "  on the source port: sample %" PRIu64 ", taken at cycle %" PRId64
                   " (n=%u cos=0x%05x)\n",
                   p.index, p.taken, p.n, p.cos);
    } else {
      std::fprintf(stderr, "  on the source port: none (%zu outstanding)\n", golden_.outstanding());
    }
    std::fprintf(stderr, "  samples taken %" PRIu64 ", delivered %" PRIu64 "\n", golden_.accepted(),
                 golden_.delivered());
    std::fprintf(stderr, "  expected: %s\n", describe(exp).c_str());
    for (size_t i = 0; i < probes_.size(); ++i)
      std::fprintf(stderr, "  %-8s  %s  %s\n",
                   (std::string(who_name(probes_[i].who)) + ":").c_str(), describe(got[i]).c_str(),
                   bad[i] ? "MISMATCH" : "ok");
    return false;
  }

  // One line per edge of the RTL's inputs, as that model saw them, and one
  // of its outputs after the edge (the formats brdf_stream_replay_tb.v reads
  // and writes).
  void record(const StreamInputs& in, const StreamOutputs* got) {
    for (size_t i = 0; i < probes_.size(); ++i) {
      const Probe& p = probes_[i];
      if (p.who != Who::kRtl) continue;
      char line[64];
      std::snprintf(line, sizeof line, "%d %d %03x %05x %d\n", in.rst_n, p.sig->s_valid.read(),
                    in.s_n, in.s_cos, p.sig->m_ready.read());
      stim_ += line;
      const StreamOutputs& o = got[i];
      std::snprintf(line, sizeof line, "%d %d %d %05x\n", o.s_ready, o.m_valid, o.m_range_err,
                    o.m_spec);
      out_ += line;
    }
  }

  StreamOutputs see(const Probe& probe, const StreamOutputs& exp) {
    StreamOutputs o{probe.sig->s_ready.read(), probe.sig->m_valid.read(),
                    static_cast<uint32_t>(probe.sig->m_spec.read()), probe.sig->m_range_err.read()};
    for (StreamFault& f : faults_) {
      if (f.who != probe.who) continue;
      if (f.kind == StreamFault::Kind::kLsb && exp.m_valid && golden_.front().index == f.arg)
        o.m_spec ^= 1u;
      if (f.kind == StreamFault::Kind::kIdle && !f.done && !o.m_valid &&
          cycle_ >= static_cast<int64_t>(f.arg)) {
        o.m_spec ^= 1u;
        f.done = true;
      }
    }
    return o;
  }

  // The inputs of the edge of cycle_ (cycle_ has just been advanced).
  void drive() {
    StreamInputs next;
    // Resets: about one in 2^15 cycles, of 1 to 4 cycles, none in the drain.
    if (reset_left_ == 0 && !draining_ && (resets_() & 0x7fff) == 0)
      reset_left_ = 1 + static_cast<int>(resets_() & 3);
    next.rst_n = reset_left_ == 0;
    if (reset_left_ > 0) --reset_left_;

    // The source: a sample stays offered until taken; none in reset.
    if (golden_.took() || !next.rst_n || !driven_.rst_n) pending_ = false;
    bool withdrawn = false;
    if (pending_ && !golden_.took())
      for (StreamFault& f : faults_)
        if (f.kind == StreamFault::Kind::kHold && !f.done && offered_index_ >= f.arg) {
          withdrawn = true;  // the planted violation: s_valid low before the transfer
          pending_ = false;
          f.done = true;
        }
    const bool wants = source_.next() && !withdrawn;
    const Inputs data = data_.next();
    if (!pending_ && wants && !draining_ && next.rst_n) {
      pending_ = true;
      ++offered_index_;
      pending_n_ = data.n;
      pending_cos_ = data.cos;
      // Half the samples with n in 1 .. 32 and cos in [7/8, 1]: results
      // well above 0 that differ from one sample to the next, so that a
      // lost, doubled or reordered one shows in the data too, not only in
      // the handshake.
      const uint64_t r = mix_();
      if (r & 1) {
        pending_n_ = 1 + static_cast<uint32_t>((r >> 1) % 32);
        pending_cos_ = static_cast<uint32_t>(
            fmt::kCosOne - static_cast<int32_t>((r >> 8) % (fmt::kCosOne / 8 + 1)));
      }
    }
    next.s_valid = pending_;
    // Between samples the data lines carry anything (the next draw).
    next.s_n = pending_ ? pending_n_ : data.n;
    next.s_cos = pending_ ? pending_cos_ : data.cos;
    // The sink: ready by its phases, always in the drain.
    const bool sink = sink_.next();
    next.m_ready = draining_ || sink;

    const StreamOutputs& shown = golden_.outputs();  // what this edge will see
    rst_n.write(next.rst_n);
    s_n.write(next.s_n);
    s_cos.write(next.s_cos);
    for (const Probe& p : probes_) {
      bool s_valid = next.s_valid, m_ready = next.m_ready;
      for (StreamFault& f : faults_) {
        if (f.who != p.who) continue;
        if (f.kind == StreamFault::Kind::kDrop && next.rst_n && next.s_valid && shown.s_ready &&
            golden_.accepted() + 1 == f.arg)
          s_valid = false;
        if (f.kind == StreamFault::Kind::kReady && !f.done &&
            cycle_ >= static_cast<int64_t>(f.arg) && next.rst_n && shown.m_valid && !next.m_ready) {
          m_ready = true;
          f.done = true;
        }
      }
      p.sig->s_valid.write(s_valid);
      p.sig->m_ready.write(m_ready);
    }
    driven_ = next;
  }

  StreamGolden golden_;
  std::vector<StreamFault> faults_;
  int64_t random_cycles_;
  Phases source_, sink_;
  RandomStimulus data_;
  std::mt19937_64 resets_, mix_;
  sc_core::sc_event stop_event_;
  std::vector<std::unique_ptr<ModelSignals>> signals_;
  std::vector<Probe> probes_;

  int64_t cycle_ = 0;    // the edge check() looks at next; 0 samples the initial reset
  StreamInputs driven_;  // what that edge samples
  int reset_left_ = 0;
  bool draining_ = false;
  int idle_after_drain_ = 0;
  bool pending_ = false;  // the source offers a sample
  uint32_t pending_n_ = 0, pending_cos_ = 0;
  uint64_t offered_index_ = 0;
  bool offered_untaken_ = false;  // the last edge saw a sample offered and not taken
  StreamInputs offered_;
  int64_t offered_cycle_ = 0;
  uint64_t run_ = 0;
  uint32_t last_word_ = ~0u;
  StreamResult result_;
  bool record_ = false;
  std::string stim_, out_;  // --vectors-out
};

}  // namespace

int run_stream(const StreamConfig& config, const LoadedProm& image,
               const std::vector<uint32_t>& table) {
  std::vector<StreamFault> faults;
  for (const std::string& text : config.faults) {
    StreamFault f{};
    if (const std::string why = parse_stream_fault(text, f); !why.empty()) {
      std::fprintf(stderr, "%s: %s\n", kProg, why.c_str());
      return 2;
    }
    if ((f.who == Who::kSc && !config.with_sc) || (f.who == Who::kRtl && !config.with_rtl)) {
      std::fprintf(stderr, "%s: --fault %s: model %s is not simulated\n", kProg, text.c_str(),
                   who_name(f.who));
      return 2;
    }
    faults.push_back(f);
  }
  const int latency = fmt::latency(image.squarings);
  const int out_reg = config.out_reg ? 1 : 0;
  std::printf("%s: stream, %" PRIu64 " random cycles then the drain, seed %" PRIu64
              ", latency %d, out_reg %d, depth %d, models %s, prom %s\n",
              kProg, config.cycles, config.seed, latency, out_reg, latency + 1 + out_reg,
              config.with_sc && config.with_rtl ? "both"
              : config.with_sc                  ? "sc"
              : config.with_rtl                 ? "rtl"
                                                : "none",
              config.prom_path.c_str());
  std::fflush(stdout);

  StreamBench bench(
      "bench", config,
      StreamGolden(table, image.format.frac_bits, image.squarings, image.format.word_bits,
                   config.out_reg),
      std::move(faults));
  std::unique_ptr<RtlStream> rtl;
  std::unique_ptr<sc::BrdfStream> sc_model;
  if (config.with_rtl) {
    rtl = std::make_unique<RtlStream>("rtl", image.words, image.squarings, config.out_reg);
    bench.attach(*rtl, Who::kRtl);
  }
  if (config.with_sc) {
    sc_model = std::make_unique<sc::BrdfStream>("sc", image, config.out_reg);
    bench.attach(*sc_model, Who::kSc);
  }
  if (!config.vectors_out.empty()) bench.record_vectors();
  const auto t0 = std::chrono::steady_clock::now();
  sc_core::sc_start();
  const auto t1 = std::chrono::steady_clock::now();
  StreamResult r = bench.result();
  r.seconds = std::chrono::duration<double>(t1 - t0).count();
  // Drained: every sample taken came out, unless a reset cleared it.
  if (r.status == 0 && r.accepted != r.delivered + r.lost) {
    std::fprintf(stderr,
                 "%s: not drained: %" PRIu64 " taken, %" PRIu64 " delivered, %" PRIu64
                 " cleared by resets\n",
                 kProg, r.accepted, r.delivered, r.lost);
    r.status = 1;
  }
  std::printf("lockstep stream: cycles %" PRId64 " (%" PRIu64 " in reset), samples taken %" PRIu64
              ", delivered %" PRIu64 " (%" PRIu64
              " unlike the one before), cleared by resets %" PRIu64 "; edges at full rate %" PRIu64
              " (longest run %" PRIu64 "), sink stalling %" PRIu64 ", source held back %" PRIu64
              "; mismatches %d, %.3f s, %.3g cycles/s\n",
              r.cycles, r.reset_cycles, r.accepted, r.delivered, r.distinct, r.lost, r.full_rate,
              r.longest_full_rate, r.sink_stall, r.backpressure, r.status, r.seconds,
              r.seconds > 0 ? static_cast<double>(r.cycles) / r.seconds : 0.0);
  if (r.status == 0 && !config.vectors_out.empty()) {
    const std::string why =
        write_files_atomically({{config.vectors_out + ".stim", bench.stim_text()},
                                {config.vectors_out + ".out", bench.out_text()}});
    if (!why.empty()) {
      std::fprintf(stderr, "%s: --vectors-out: %s\n", kProg, why.c_str());
      return 2;
    }
  }
  return r.status;
}

}  // namespace brdf::lockstep
