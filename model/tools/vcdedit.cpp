// brdf-vcdedit: rewrites a VCD file with deliberate changes, to show what the
// waveform regression catches (a changed latency, a one-LSB change, a renamed
// or missing signal) and what it ignores (another date, declaration order,
// identifier codes, leading zeros).
//
//   brdf-vcdedit IN.vcd OUT.vcd [--date TEXT] [--reverse] [--code-offset N]
//                [--minimal-values] [--rename OLD=NEW] [--drop NAME]
//                [--flip NAME@TIME] [--delay NAME@TIME]
//
// Aliases (names sharing one identifier code) change together.
//
// Exit 0: written; 2: bad usage or input (one line on stderr).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <string>

#include "brdf/prom_image.h"
#include "vcd.h"
#include "wave_io.h"

namespace {

constexpr const char* kTool = "brdf-vcdedit";

int bad_input(const std::string& what) {
  std::fprintf(stderr, "%s: %s\n", kTool, what.c_str());
  return 2;
}

brdf::wave::Var* find(brdf::wave::Waveform& w, const std::string& name) {
  for (brdf::wave::Var& v : w.vars)
    if (v.name == name) return &v;
  return nullptr;
}

// "NAME@TIME"
bool split_at(const std::string& text, std::string& name, uint64_t& time) {
  const size_t at = text.rfind('@');
  if (at == std::string::npos || at == 0 || at + 1 == text.size()) return false;
  const std::string t = text.substr(at + 1);
  if (t.find_first_not_of("0123456789") != std::string::npos || t.size() > 18) return false;
  name = text.substr(0, at);
  time = std::stoull(t);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Rewrites a VCD file with deliberate changes (for the waveform regression's tests)."};
  std::string in_path, out_path, date;
  bool reverse = false, minimal = false;
  int code_offset = 0;
  std::vector<std::string> renames, drops, flips, delays;
  app.add_option("IN", in_path, "VCD (or FST) to read")->required();
  app.add_option("OUT", out_path, "VCD to write")->required();
  app.add_option("--date", date, "replace $date");
  app.add_flag("--reverse", reverse, "declare scopes and signals in reverse order");
  app.add_option("--code-offset", code_offset, "start the identifier codes N codes later")
      ->check(CLI::Range(0, 1000000));
  app.add_flag("--minimal-values", minimal, "write vectors without leading zeros");
  app.add_option("--rename", renames, "OLD=NEW: rename a signal (full hierarchical names)");
  app.add_option("--drop", drops, "NAME: remove a signal");
  app.add_option("--flip", flips, "NAME@TIME: flip bit 0 of the value NAME takes at TIME");
  app.add_option(
      "--delay", delays,
      "NAME@TIME: every change of NAME but its first (the initial value) happens TIME units "
      "later");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    return bad_input(e.what());
  }

  brdf::wave::ParseResult r = brdf::wave::read_waveform(in_path);
  if (!r.ok())
    return bad_input(in_path + (r.line ? ":" + std::to_string(r.line) : "") + ": " + r.error);
  brdf::wave::Waveform& w = r.wave;
  if (!date.empty()) w.date = date;

  for (const std::string& spec : renames) {
    const size_t eq = spec.find('=');
    brdf::wave::Var* v = eq == std::string::npos ? nullptr : find(w, spec.substr(0, eq));
    if (!v) return bad_input("--rename " + spec + ": expected OLD=NEW with OLD a signal of IN");
    v->name = spec.substr(eq + 1);
  }
  for (const std::string& name : drops) {
    brdf::wave::Var* v = find(w, name);
    if (!v) return bad_input("--drop " + name + ": no such signal");
    w.vars.erase(w.vars.begin() + (v - w.vars.data()));
  }
  for (const std::string& spec : flips) {
    std::string name;
    uint64_t time = 0;
    brdf::wave::Var* v = split_at(spec, name, time) ? find(w, name) : nullptr;
    if (!v) return bad_input("--flip " + spec + ": expected NAME@TIME with NAME a signal of IN");
    brdf::wave::Signal& s = w.signals[v->signal];
    bool done = false;
    for (brdf::wave::Change& c : s.changes) {
      if (c.time != time || c.value[0] == 'r') continue;
      std::string bits = brdf::wave::expand(c.value, s.width);
      bits.back() = bits.back() == '1' ? '0' : '1';
      c.value = brdf::wave::shorten(bits);
      done = true;
    }
    if (!done) return bad_input("--flip " + spec + ": " + name + " has no bit change at that time");
  }
  for (const std::string& spec : delays) {
    std::string name;
    uint64_t by = 0;
    brdf::wave::Var* v = split_at(spec, name, by) ? find(w, name) : nullptr;
    if (!v) return bad_input("--delay " + spec + ": expected NAME@TIME with NAME a signal of IN");
    // The first change (the initial value) stays, the others move.
    std::vector<brdf::wave::Change>& changes = w.signals[v->signal].changes;
    for (size_t i = 1; i < changes.size(); ++i) changes[i].time += by;
    for (const brdf::wave::Change& c : w.signals[v->signal].changes)
      w.end_time = std::max(w.end_time, c.time);
  }

  brdf::wave::WriteOptions options;
  options.reverse_declarations = reverse;
  options.code_offset = code_offset;
  options.minimal_values = minimal;
  if (const std::string err =
          brdf::write_files_atomically({{out_path, brdf::wave::write_vcd(w, options)}});
      !err.empty())
    return bad_input(err);
  return 0;
}
