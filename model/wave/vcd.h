// A small reader and writer of VCD waveforms (IEEE 1364 §18), for the
// waveform regression: parse_vcd() turns text into signals and their value
// changes, or into one error with its line; nothing global, no exceptions on
// bad input, every input accepted or refused (a libFuzzer target can call
// parse_vcd on any bytes).
//
// What is kept: the timescale, every $var with its hierarchical name (scopes
// joined by '.'; a '.' inside a name is a scope too, and a name with an
// empty part, "a..b" or "a.", is refused), width and identifier code, and every value change with its
// time. What is skipped: $date, $version, $comment, unknown $keyword sections
// and the $dumpvars/$dumpall/$dumpon/$dumpoff brackets (their values are
// ordinary changes). Values are normalized to exactly `width` characters of
// 0 1 x z, most significant first, by VCD's left-extension rule (0 or 1
// extends with 0, x with x, z with z), so "b1" and "b0001" are the same
// 4-bit value. Reals ('r') are kept as text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace brdf::wave {

// Widths above this are refused (no real design traces wider signals; it
// bounds memory on hostile input).
constexpr int kMaxWidth = 1 << 16;

// A value in its shortest form: the fewest characters of 0 1 x z, most
// significant first, that extend to it by VCD's rule (so equal values have
// equal text at any width, and memory stays bounded by the input); a real is
// "r" and its text. expand() gives all `width` characters.
struct Change {
  uint64_t time = 0;
  std::string value;
};

// One identifier code: the values it takes. Aliases ($var lines sharing a
// code) share one Signal.
struct Signal {
  int width = 1;
  std::vector<Change> changes;  // in time order; several at one time: the last one holds
};

struct Var {
  std::string name;  // scopes.name, with a single-bit select kept: "a.b.bus[3]"
  std::string type;  // wire, reg, logic, parameter, real, ...
  std::string code;  // the identifier code of the file
  int width = 1;
  size_t signal = 0;  // index into Waveform::signals
  size_t line = 0;    // where it was declared
};

struct Waveform {
  // One time unit in femtoseconds; 0 when the file has no $timescale.
  uint64_t timescale_fs = 0;
  std::string date, version;  // as written, trimmed (kept for the writer)
  std::vector<Var> vars;      // in declaration order
  std::vector<Signal> signals;
  uint64_t end_time = 0;  // the last time marker or change
};

struct ParseResult {
  Waveform wave;
  std::string error;  // empty: parsed; else what is wrong, without file or line
  size_t line = 0;    // the line of the error (1-based); 0: not tied to a line
  bool ok() const { return error.empty(); }
};

// Parses the whole text of a VCD file.
ParseResult parse_vcd(std::string_view text);

// "1ps", "10 ns", ...: femtoseconds per unit, or 0 if malformed.
uint64_t parse_timescale(std::string_view text);
// Femtoseconds as the largest unit that divides them: "370 ns", "5 ps".
std::string format_time_fs(uint64_t fs);

// How write_vcd lays the file out; the defaults give a plain, stable file.
struct WriteOptions {
  bool reverse_declarations = false;  // vars and scopes in reverse order
  int code_offset = 0;                // first identifier code: '!' + offset
  bool minimal_values = false;        // drop leading zeros of vectors, as some writers do
};

// The waveform as VCD text: scopes rebuilt from the names (all "module"),
// one identifier code per Signal, values at full width, a "#t" per time.
std::string write_vcd(const Waveform& w, const WriteOptions& options = {});

// The shortest form of a 0 1 x z string (any case), by the extension rule.
std::string shorten(std::string_view bits);
// A shortest-form value at `width` characters (a real as it is).
std::string expand(const std::string& value, int width);

// The value of `s` after every change at or before `time`, or nullptr if it
// has none yet. `cursor` makes calls with non-decreasing times linear
// (start it at 0).
const std::string* value_at(const Signal& s, uint64_t time, size_t& cursor);

}  // namespace brdf::wave
