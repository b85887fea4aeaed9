// libFuzzer target: the waveform readers of tb/wave, parse_vcd and (for
// inputs starting with an FST block type, 0x00 or 0xfe, which no VCD text
// does) check_fst_blocks, the guard in front of fst2vcd.
//
// Checked for a VCD that parses: an error carries a line within the text;
// write_vcd of it parses again, with each of its options, and means the same
// (every name with its width and its value over time; identifier codes and
// the order of declarations may change); and the comparator finds the
// waveform equal to itself and to its rewrite with declarations reversed (or
// refuses both alike, e.g. for want of a clock).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "compare.h"
#include "vcd.h"
#include "wave_io.h"

namespace {

namespace wave = brdf::wave;

[[noreturn]] void fail(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "fuzz_wave: %s %s\n", what, detail.c_str());
  std::abort();
}

size_t lines_of(const std::string& text) {
  size_t n = 1;
  for (char c : text) n += c == '\n';
  return n;
}

wave::Waveform reparse(const std::string& text, const char* how) {
  wave::ParseResult r = wave::parse_vcd(text);
  if (!r.ok())
    fail(how, "does not parse: line " + std::to_string(r.line) + ": " + r.error + "\n" + text);
  return std::move(r.wave);
}

// What a waveform says, independent of its layout: per declared name, its
// width and the value that holds after each time with a change (the last of
// several at one time; a repeated value is no change).
std::vector<std::string> meaning(const wave::Waveform& w) {
  std::vector<std::string> out;
  for (const wave::Var& v : w.vars) {
    std::string m = v.name + " " + std::to_string(v.width) + ":";
    std::vector<wave::Change> held;
    for (const wave::Change& c : w.signals[v.signal].changes) {
      if (!held.empty() && held.back().time == c.time) held.pop_back();
      if (held.empty() || held.back().value != c.value) held.push_back(c);
    }
    for (const wave::Change& c : held) m += " " + std::to_string(c.time) + "=" + c.value;
    out.push_back(m);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (size > 0 && (data[0] == 0x00 || data[0] == 0xfe)) {
    const std::string why = wave::check_fst_blocks(text);
    if (!why.empty() && why.find('\n') != std::string::npos) fail("FST error of several lines");
    return 0;
  }
  const wave::ParseResult r = wave::parse_vcd(text);
  if (!r.ok()) {
    if (r.line > lines_of(text)) fail("error line beyond the text", r.error);
    if (r.error.find('\n') != std::string::npos) fail("error of several lines", r.error);
    return 0;
  }
  for (const wave::Var& v : r.wave.vars) {
    if (v.signal >= r.wave.signals.size()) fail("var without its signal", v.name);
    if (v.width < 1 || v.width > wave::kMaxWidth) fail("width out of range", v.name);
  }

  const std::vector<std::string> said = meaning(r.wave);
  wave::WriteOptions plain, minimal, offset;
  minimal.minimal_values = true;
  offset.code_offset = 17;
  for (const wave::WriteOptions* o : {&plain, &minimal, &offset}) {
    const wave::Waveform w = reparse(wave::write_vcd(r.wave, *o), "write_vcd's output");
    if (meaning(w) != said)
      fail("write_vcd changed what the waveform says\n", wave::write_vcd(r.wave));
  }

  wave::WriteOptions reversed;
  reversed.reverse_declarations = true;
  const wave::Waveform rev = reparse(wave::write_vcd(r.wave, reversed), "reversed declarations");
  const wave::CompareResult self = wave::compare(r.wave, r.wave, {});
  const wave::CompareResult c = wave::compare(r.wave, rev, {});
  if (self.error.empty() != c.error.empty()) fail("compare refuses one of two equal waveforms");
  if (self.error.empty() && !self.same()) fail("a waveform differs from itself");
  if (c.error.empty() && !c.same())
    fail("a waveform differs from its rewrite",
         c.differences.empty() ? std::string("(cycle counts)") : c.differences.front().name);
  return 0;
}
