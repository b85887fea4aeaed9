#include "compare.h"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace brdf::wave {
namespace {

// The name a signal is matched and reported by. The RTL's generate blocks
// (lowRISC style, g_ and a name) read as the SystemC model names its parts
// (docs/waveforms.md): a loop's block g_<x>[<i>] is <x><i>, a conditional
// one, g_<x> without an index, adds no level. So g_sq[2].y_q is sq2.y_q and
// g_sq[1].g_first.j_q3 is sq1.j_q3, in the RTL's waveforms and its goldens.
std::string canonical_name(const std::string& name) {
  std::string out;
  size_t begin = 0;
  while (begin <= name.size()) {
    size_t end = name.find('.', begin);
    if (end == std::string::npos) end = name.size();
    std::string part = name.substr(begin, end - begin);
    const bool scope = end < name.size();
    const size_t open = part.find('[');
    if (scope && part.compare(0, 2, "g_") == 0 && part.size() > 2 && open != 2) {
      const bool indexed = open != std::string::npos && open + 2 < part.size() &&
                           part.find_first_not_of("0123456789", open + 1) == part.size() - 1 &&
                           part.back() == ']';
      if (indexed)
        part = part.substr(2, open - 2) + part.substr(open + 1, part.size() - open - 2);
      else if (open == std::string::npos)
        part.clear();
    }
    if (!part.empty()) out += (out.empty() ? "" : ".") + part;
    begin = end + 1;
  }
  return out;
}

// Name below the scope -> var, for the vars under `scope`. Vars whose
// canonical names coincide (the pipelined block's g_pipe.add1.c_i and the
// paper's add1.c_i) keep the names they have: one would otherwise hide the
// other, the first declared, and declaration order would matter.
std::map<std::string, const Var*> keyed(const Waveform& w, const std::string& scope) {
  const std::string prefix = scope.empty() ? "" : scope + ".";
  std::vector<std::pair<std::string, const Var*>> below;
  std::map<std::string, int> uses;
  for (const Var& v : w.vars)
    if (v.name.compare(0, prefix.size(), prefix) == 0 && v.name.size() > prefix.size()) {
      below.emplace_back(v.name.substr(prefix.size()), &v);
      ++uses[canonical_name(below.back().first)];
    }
  std::map<std::string, const Var*> out;
  for (const auto& [name, v] : below) {
    const std::string key = canonical_name(name);
    out.emplace(uses[key] > 1 ? name : key, v);
  }
  return out;
}

size_t depth(const std::string& name) { return std::count(name.begin(), name.end(), '.'); }

std::string last_part(const std::string& name) {
  const size_t dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

// Times whose last value is '1' after a time whose last value was not.
std::vector<uint64_t> rising_edges(const Signal& clock) {
  std::vector<uint64_t> edges;
  char before = 'x';
  for (const Change& c : clock.changes) {
    // changes hold one value per time (the parser keeps the last).
    const char now = c.value.empty() || c.value[0] == 'r' ? 'x' : c.value.back();
    if (now == '1' && before != '1') edges.push_back(c.time);
    before = now;
  }
  return edges;
}

// A period in the units of a file: `text` with a unit, or a bare number of
// A's units (scaled for B by the two timescales).
std::optional<uint64_t> period_units(const std::string& text, const Waveform& file,
                                     const Waveform& a, std::string& error) {
  size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  if (digits == 0 || digits > 18) {
    error = "--period " + text + ": expected a number of time units, e.g. 10000 or 10ns";
    return std::nullopt;
  }
  const uint64_t number = std::stoull(text.substr(0, digits));
  std::string unit = text.substr(digits);
  while (!unit.empty() && unit.front() == ' ') unit.erase(0, 1);
  uint64_t fs = 0;
  if (unit.empty()) {
    if (&file == &a || a.timescale_fs == 0 || file.timescale_fs == 0) {
      if (number == 0) {
        error = "--period " + text + ": expected a period above 0";
        return std::nullopt;
      }
      return number;
    }
    if (number > UINT64_MAX / a.timescale_fs) {
      error = "--period " + text + ": too long";
      return std::nullopt;
    }
    fs = number * a.timescale_fs;
  } else {
    const uint64_t per = parse_timescale("1" + unit);
    if (per == 0 || number > UINT64_MAX / per) {
      error = "--period " + text + ": expected a unit of s, ms, us, ns, ps or fs";
      return std::nullopt;
    }
    fs = number * per;
  }
  if (file.timescale_fs == 0) {
    error = "--period " + text + ": the file has no $timescale; give the period in its units";
    return std::nullopt;
  }
  if (fs == 0 || fs % file.timescale_fs != 0) {
    error = "--period " + text + ": not a whole number of the file's time units (" +
            format_time_fs(file.timescale_fs) + ")";
    return std::nullopt;
  }
  return fs / file.timescale_fs;
}

}  // namespace

std::string format_time(uint64_t t, const Waveform& w) {
  if (w.timescale_fs == 0) return std::to_string(t);
  if (t != 0 && w.timescale_fs > UINT64_MAX / t) return std::to_string(t) + " units";
  return format_time_fs(t * w.timescale_fs);
}

std::string display_value(const std::string* value, int width) {
  if (value == nullptr) return "none";
  if (!value->empty() && (*value)[0] == 'r') return value->substr(1);
  const std::string bits = expand(*value, width);
  if (width == 1) return bits;
  if (width > 64 || bits.find_first_of("xz") != std::string::npos) return "b" + bits;
  uint64_t v = 0;
  for (char c : bits) v = v << 1 | static_cast<uint64_t>(c == '1');
  static const char* hex = "0123456789abcdef";
  std::string digits;
  for (int i = (width + 3) / 4 - 1; i >= 0; --i) digits += hex[(v >> (4 * i)) & 15];
  return "0x" + digits;
}

namespace {

using Keyed = std::map<std::string, const Var*>;

// The sample times of each file every `options.period`, or an error.
bool sample_by_period(const Waveform& a, const Waveform& b, const CompareOptions& options,
                      std::vector<uint64_t>& ta, std::vector<uint64_t>& tb, CompareResult& r) {
  const auto pa = period_units(options.period, a, a, r.error);
  if (!pa) {
    r.error_file = 1;
    return false;
  }
  const auto pb = period_units(options.period, b, a, r.error);
  if (!pb) {
    r.error_file = 2;
    return false;
  }
  // Bounded, since a hostile file can end at time 2^64 - 1.
  constexpr uint64_t kMaxCycles = uint64_t{1} << 30;
  if (a.end_time / *pa >= kMaxCycles || b.end_time / *pb >= kMaxCycles) {
    r.error_file = a.end_time / *pa >= kMaxCycles ? 1 : 2;
    r.error = "--period " + options.period + " gives more than 2^30 cycles";
    return false;
  }
  for (uint64_t t = 0; t <= a.end_time; t += *pa) {
    ta.push_back(t);
    if (t > UINT64_MAX - *pa) break;
  }
  for (uint64_t t = 0; t <= b.end_time; t += *pb) {
    tb.push_back(t);
    if (t > UINT64_MAX - *pb) break;
  }
  r.sampling = "every " + options.period;
  return true;
}

// The clock's name below the scope: `options.clock`, or the shallowest
// 1-bit clk or clk_i of A; "" with the error set if there is none.
std::string find_clock(const Keyed& ka, const CompareOptions& options, CompareResult& r) {
  std::string clock = options.clock;
  if (!clock.empty()) return clock;
  for (const auto& [name, var] : ka) {
    const std::string last = last_part(name);
    if (var->width != 1 || (last != "clk" && last != "clk_i")) continue;
    if (clock.empty() || depth(name) < depth(clock)) clock = name;
  }
  if (clock.empty()) {
    r.error_file = 1;
    r.error = "no 1-bit signal named clk or clk_i" +
              (options.scope_a.empty() ? "" : " under '" + options.scope_a + "'") +
              "; give --clock or --period";
  }
  return clock;
}

// The sample times of each file at the clock's rising edges, or an error.
bool sample_by_clock(const Waveform& a, const Waveform& b, const Keyed& ka, const Keyed& kb,
                     const CompareOptions& options, std::vector<uint64_t>& ta,
                     std::vector<uint64_t>& tb, CompareResult& r) {
  const std::string clock = find_clock(ka, options, r);
  if (clock.empty()) return false;
  const auto ca = ka.find(clock), cb = kb.find(clock);
  for (int side = 1; side <= 2; ++side) {
    const auto& k = side == 1 ? ka : kb;
    const auto c = side == 1 ? ca : cb;
    if (c == k.end() || c->second->width != 1) {
      r.error_file = side;
      r.error = c == k.end() ? "no clock signal '" + clock + "'"
                             : "clock '" + clock + "' is " + std::to_string(c->second->width) +
                                   " bits wide; expected 1";
      return false;
    }
  }
  ta = rising_edges(a.signals[ca->second->signal]);
  tb = rising_edges(b.signals[cb->second->signal]);
  r.sampling = "at the rising edges of " + clock;
  return true;
}

// The names in one file only; differences unless they are ignored.
void note_presence(const Keyed& ka, const Keyed& kb, const CompareOptions& options,
                   CompareResult& r) {
  for (const auto& [name, var] : ka)
    if (!kb.count(name)) r.only_a.push_back(name);
  for (const auto& [name, var] : kb)
    if (!ka.count(name)) r.only_b.push_back(name);
  if (options.ignore_missing) return;
  for (const std::string& name : r.only_a) {
    Difference d;
    d.name = name;
    d.note = "only in A";
    r.differences.push_back(d);
  }
  for (const std::string& name : r.only_b) {
    Difference d;
    d.name = name;
    d.note = "only in B";
    r.differences.push_back(d);
  }
}

// One signal in both files: its first differing cycle and how many differ.
void compare_signal(const std::string& name, const Var& va, const Var& vb, const Waveform& a,
                    const Waveform& b, const std::vector<uint64_t>& ta,
                    const std::vector<uint64_t>& tb, CompareResult& r) {
  ++r.compared;
  if (va.width != vb.width) {
    Difference d;
    d.name = name;
    d.note = "width " + std::to_string(va.width) + " in A, " + std::to_string(vb.width) + " in B";
    r.differences.push_back(d);
    return;
  }
  const Signal& sa = a.signals[va.signal];
  const Signal& sb = b.signals[vb.signal];
  size_t cursor_a = 0, cursor_b = 0;
  std::optional<Difference> first;
  uint64_t count = 0;
  for (uint64_t k = 0; k < r.cycles; ++k) {
    const std::string* x = value_at(sa, ta[k], cursor_a);
    const std::string* y = value_at(sb, tb[k], cursor_b);
    // No value yet reads as all x.
    const bool equal = (x ? *x : "x") == (y ? *y : "x");
    if (equal) continue;
    ++count;
    if (!first) {
      first = Difference{
          name, k, ta[k], tb[k], display_value(x, va.width), display_value(y, vb.width), 0, ""};
    }
  }
  if (first) {
    first->cycles_differ = count;
    r.differences.push_back(*first);
  }
}

}  // namespace

CompareResult compare(const Waveform& a, const Waveform& b, const CompareOptions& options) {
  CompareResult r;
  const auto ka = keyed(a, options.scope_a);
  const auto kb = keyed(b, options.scope_b);
  if (ka.empty() || kb.empty()) {
    r.error_file = ka.empty() ? 1 : 2;
    const std::string& scope = ka.empty() ? options.scope_a : options.scope_b;
    r.error = scope.empty() ? "no signals" : "no signals under scope '" + scope + "'";
    return r;
  }

  std::vector<uint64_t> ta, tb;
  const bool sampled = options.period.empty() ? sample_by_clock(a, b, ka, kb, options, ta, tb, r)
                                              : sample_by_period(a, b, options, ta, tb, r);
  if (!sampled) return r;
  r.cycles_a = ta.size();
  r.cycles_b = tb.size();
  r.cycles = std::min(ta.size(), tb.size());

  note_presence(ka, kb, options, r);
  for (const auto& [name, va] : ka) {
    const auto it = kb.find(name);
    if (it != kb.end()) compare_signal(name, *va, *it->second, a, b, ta, tb, r);
  }
  std::stable_sort(r.differences.begin(), r.differences.end(),
                   [](const Difference& x, const Difference& y) {
                     return x.cycle != y.cycle ? x.cycle < y.cycle : x.name < y.name;
                   });
  return r;
}

}  // namespace brdf::wave
