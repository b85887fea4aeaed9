#include "vcd.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <unordered_map>

namespace brdf::wave {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

bool is_bit(char c) { return c == '0' || c == '1' || c == 'x' || c == 'X' || c == 'z' || c == 'Z'; }

char lower_bit(char c) { return c == 'X' ? 'x' : c == 'Z' ? 'z' : c; }

// A token for a message: printable, short.
std::string quote(std::string_view tok) {
  static const char* hex = "0123456789abcdef";
  std::string out = "'";
  for (size_t i = 0; i < tok.size() && i < 32; ++i) {
    const auto c = static_cast<unsigned char>(tok[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (tok.size() > 32) out += "...";
  return out + "'";
}

// Whitespace-separated tokens with the line each starts on.
class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}
  bool next(std::string_view& tok, size_t& line) {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ == text_.size()) return false;
    const size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    tok = text_.substr(start, pos_ - start);
    line = line_;
    return true;
  }
  size_t line() const { return line_; }
  // The last line of the text (its final newline starts no new line).
  size_t last_line() const { return !text_.empty() && text_.back() == '\n' ? line_ - 1 : line_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  size_t line_ = 1;
};

// How many leading characters of lowercase bits the rest extends to.
size_t redundant_prefix(std::string_view s) {
  size_t drop = 0;
  while (drop + 1 < s.size()) {
    const char next = s[drop + 1];
    const char fill = next == '1' ? '0' : next;
    if (s[drop] != fill) break;
    ++drop;
  }
  return drop;
}

bool parse_u64(std::string_view s, uint64_t& out) {
  if (s.empty() || s.size() > 20) return false;
  uint64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    const uint64_t d = static_cast<uint64_t>(c - '0');
    if (v > (UINT64_MAX - d) / 10) return false;
    v = v * 10 + d;
  }
  out = v;
  return true;
}

// A bit select: "[3]" (kept in the name) or "[7:0]" (the width says it).
bool is_select(std::string_view s, bool& single) {
  if (s.size() < 3 || s.front() != '[' || s.back() != ']') return false;
  const std::string_view inner = s.substr(1, s.size() - 2);
  const size_t colon = inner.find(':');
  uint64_t v = 0;
  if (colon == std::string_view::npos) {
    single = true;
    return parse_u64(inner, v);
  }
  single = false;
  return parse_u64(inner.substr(0, colon), v) && parse_u64(inner.substr(colon + 1), v);
}

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text), lex_(text) {}

  ParseResult run() {
    ParseResult r;
    bool blank = true;
    for (char c : text_) blank &= is_space(c);
    if (blank) return fail(r, "empty file", 0);
    if (!header(r) || !body(r)) return r;
    if (text_.back() != '\n')
      return fail(r, "the last line ends without a newline (truncated?)", lex_.last_line());
    r.wave = std::move(wave_);
    return r;
  }

 private:
  static ParseResult& fail(ParseResult& r, std::string what, size_t line) {
    r.error = std::move(what);
    r.line = line;
    return r;
  }

  // The tokens up to the $end of the section `keyword` opened at `line`.
  bool section(ParseResult& r, std::string_view keyword, size_t line,
               std::vector<std::string_view>& out) {
    out.clear();
    std::string_view tok;
    size_t at = 0;
    while (lex_.next(tok, at)) {
      if (tok == "$end") return true;
      out.push_back(tok);
    }
    fail(r, std::string(keyword) + " has no $end (truncated?)", line);
    return false;
  }

  static std::string joined(const std::vector<std::string_view>& toks, const char* sep) {
    std::string s;
    for (size_t i = 0; i < toks.size(); ++i) {
      if (i) s += sep;
      s += toks[i];
    }
    return s;
  }

  bool header(ParseResult& r) {
    std::string_view tok;
    size_t line = 0;
    std::vector<std::string_view> args;
    std::vector<std::string> scopes;
    std::unordered_map<std::string, size_t> names;  // full name -> var
    while (true) {
      if (!lex_.next(tok, line)) {
        fail(r, "ends before $enddefinitions (truncated?)", lex_.last_line());
        return false;
      }
      if (tok == "$enddefinitions") {
        if (!section(r, tok, line, args)) return false;
        if (!args.empty()) {
          fail(r, "$enddefinitions: expected $end, got " + quote(args[0]), line);
          return false;
        }
        if (!scopes.empty()) {
          fail(r, "$enddefinitions inside $scope " + scopes.back() + " (no $upscope)", line);
          return false;
        }
        return true;
      }
      if (tok.empty() || tok[0] != '$') {
        fail(r, "expected a $keyword in the header, got " + quote(tok), line);
        return false;
      }
      const std::string keyword(tok);
      if (!section(r, keyword, line, args)) return false;
      if (keyword == "$date") {
        wave_.date = joined(args, " ");
      } else if (keyword == "$version") {
        wave_.version = joined(args, " ");
      } else if (keyword == "$timescale") {
        wave_.timescale_fs = parse_timescale(joined(args, ""));
        if (wave_.timescale_fs == 0) {
          fail(r,
               "$timescale: expected 1, 10 or 100 and s, ms, us, ns, ps or fs, got " +
                   quote(joined(args, " ")),
               line);
          return false;
        }
      } else if (keyword == "$scope") {
        if (args.size() != 2) {
          fail(r, "$scope: expected a type and a name", line);
          return false;
        }
        scopes.emplace_back(args[1]);
      } else if (keyword == "$upscope") {
        if (!args.empty() || scopes.empty()) {
          fail(r, args.empty() ? "$upscope without $scope" : "$upscope: expected $end", line);
          return false;
        }
        scopes.pop_back();
      } else if (keyword == "$var") {
        if (!var(r, args, line, scopes, names)) return false;
      }
      // $comment and any other section: skipped.
    }
  }

  bool var(ParseResult& r, const std::vector<std::string_view>& args, size_t line,
           const std::vector<std::string>& scopes, std::unordered_map<std::string, size_t>& names) {
    bool single = false;
    if (args.size() < 4 || args.size() > 5 || (args.size() == 5 && !is_select(args[4], single))) {
      fail(r, "$var: expected TYPE WIDTH CODE NAME [SELECT] $end", line);
      return false;
    }
    uint64_t width = 0;
    if (!parse_u64(args[1], width) || width < 1 || width > static_cast<uint64_t>(kMaxWidth)) {
      fail(r, "$var: width " + quote(args[1]) + ": expected 1.." + std::to_string(kMaxWidth), line);
      return false;
    }
    std::string ref(args[3]);
    // A select written onto the name: "bus[7:0]" drops the range.
    if (const size_t open = ref.find('['); open != std::string::npos && open > 0) {
      bool attached_single = false;
      if (is_select(std::string_view(ref).substr(open), attached_single) && !attached_single)
        ref.resize(open);
    }
    if (args.size() == 5 && single) ref += args[4];
    std::string name;
    for (const std::string& s : scopes) name += s + ".";
    name += ref;
    // '.' separates scopes in a name (as in SystemC's dotted trace names):
    // a dot inside a reference or a scope name is a level of hierarchy, and
    // write_vcd gives it back as a $scope. An empty level has no such form,
    // so a name with one is refused rather than rewritten into another.
    if (name.front() == '.' || name.back() == '.' || name.find("..") != std::string::npos) {
      fail(r,
           "$var " + quote(args[3]) + ": name " + quote(name) +
               " has an empty part between dots ('.' separates scopes)",
           line);
      return false;
    }

    Var v;
    v.name = name;
    v.type = std::string(args[0]);
    v.code = std::string(args[2]);
    v.width = static_cast<int>(width);
    v.line = line;
    const auto known = codes_.find(args[2]);
    if (known == codes_.end()) {
      v.signal = wave_.signals.size();
      wave_.signals.push_back(Signal{v.width, {}});
      codes_.emplace(args[2], v.signal);
    } else {
      v.signal = known->second;
      if (wave_.signals[v.signal].width != v.width) {
        fail(r,
             "$var " + name + ": code " + quote(v.code) + " was declared with width " +
                 std::to_string(wave_.signals[v.signal].width) + ", here " +
                 std::to_string(v.width),
             line);
        return false;
      }
    }
    if (const auto dup = names.find(name); dup != names.end()) {
      fail(r,
           "$var " + name + ": declared twice (first at line " +
               std::to_string(wave_.vars[dup->second].line) + ")",
           line);
      return false;
    }
    names.emplace(name, wave_.vars.size());
    wave_.vars.push_back(std::move(v));
    return true;
  }

  // value: lowercase 0 1 x z, or "r" and a real's text.
  bool change(ParseResult& r, std::string_view code, std::string value, size_t line) {
    const auto it = codes_.find(code);
    if (it == codes_.end()) {
      fail(r, "value change for undeclared identifier code " + quote(code), line);
      return false;
    }
    Signal& s = wave_.signals[it->second];
    if (value[0] != 'r') {
      // Wider than declared: only leading zeros may go.
      if (value.size() > static_cast<size_t>(s.width)) {
        const size_t extra = value.size() - static_cast<size_t>(s.width);
        if (value.find_first_not_of('0') < extra) {
          fail(r,
               "value of " + std::to_string(value.size()) + " bits for the " +
                   std::to_string(s.width) + "-bit code " + quote(code),
               line);
          return false;
        }
        value.erase(0, extra);
      }
      value.erase(0, redundant_prefix(value));
    }
    if (!s.changes.empty() && s.changes.back().time == now_)
      s.changes.back().value = std::move(value);
    else
      s.changes.push_back(Change{now_, std::move(value)});
    return true;
  }

  bool body(ParseResult& r) {
    std::string_view tok;
    size_t line = 0;
    std::vector<std::string_view> args;
    bool in_dump = false;
    while (lex_.next(tok, line)) {
      const char c = tok[0];
      if (c == '#') {
        uint64_t t = 0;
        if (!parse_u64(tok.substr(1), t)) {
          fail(r, "expected a time '#N' (N < 2^64), got " + quote(tok), line);
          return false;
        }
        if (t < now_) {
          fail(r, "time " + std::to_string(t) + " goes back from " + std::to_string(now_), line);
          return false;
        }
        now_ = t;
        wave_.end_time = t;
      } else if (tok == "$dumpvars" || tok == "$dumpall" || tok == "$dumpon" || tok == "$dumpoff") {
        if (in_dump) {
          fail(r, std::string(tok) + " inside another $dump section", line);
          return false;
        }
        in_dump = true;
      } else if (tok == "$end") {
        if (!in_dump) {
          fail(r, "$end without a section", line);
          return false;
        }
        in_dump = false;
      } else if (tok == "$comment") {
        if (!section(r, tok, line, args)) return false;
      } else if (c == '$') {
        fail(r, "unexpected " + quote(tok) + " among the value changes", line);
        return false;
      } else if (is_bit(c)) {
        if (tok.size() < 2) {
          fail(r, "value " + quote(tok) + " without an identifier code", line);
          return false;
        }
        if (!change(r, tok.substr(1), std::string(1, lower_bit(c)), line)) return false;
      } else if (c == 'b' || c == 'B' || c == 'r' || c == 'R') {
        const std::string_view v = tok.substr(1);
        bool good = !v.empty();
        std::string value;
        if (c == 'b' || c == 'B') {
          for (char b : v) {
            good &= is_bit(b);
            value += lower_bit(b);
          }
        } else if (good) {
          const std::string text(v);
          char* end = nullptr;
          std::strtod(text.c_str(), &end);
          good = end == text.c_str() + text.size();
          value = "r" + text;
        }
        if (!good) {
          fail(r, "malformed value " + quote(tok), line);
          return false;
        }
        std::string_view code;
        size_t code_line = 0;
        if (!lex_.next(code, code_line)) {
          fail(r, "value " + quote(tok) + " without an identifier code (truncated?)", line);
          return false;
        }
        if (!change(r, code, std::move(value), code_line)) return false;
      } else {
        fail(r, "expected a time, a value change or a $keyword, got " + quote(tok), line);
        return false;
      }
    }
    if (in_dump) {
      fail(r, "ends inside a $dump section (truncated?)", lex_.last_line());
      return false;
    }
    for (const Signal& s : wave_.signals)
      if (!s.changes.empty()) wave_.end_time = std::max(wave_.end_time, s.changes.back().time);
    return true;
  }

  std::string_view text_;
  Lexer lex_;
  Waveform wave_;
  // Keys view the text, which outlives the parse.
  std::unordered_map<std::string_view, size_t> codes_;
  uint64_t now_ = 0;
};

// Identifier code number i: base 94 over '!'..'~'.
std::string code_of(size_t i) {
  std::string s;
  do {
    s += static_cast<char>('!' + i % 94);
    i /= 94;
  } while (i > 0);
  return s;
}

}  // namespace

ParseResult parse_vcd(std::string_view text) { return Parser(text).run(); }

uint64_t parse_timescale(std::string_view text) {
  size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  const std::string_view number = text.substr(0, digits);
  std::string_view unit = text.substr(digits);
  while (!unit.empty() && is_space(unit.front())) unit.remove_prefix(1);
  uint64_t scale = 0;
  if (number == "1")
    scale = 1;
  else if (number == "10")
    scale = 10;
  else if (number == "100")
    scale = 100;
  else
    return 0;
  static const std::pair<const char*, uint64_t> units[] = {
      {"fs", 1},          {"ps", 1000},          {"ns", 1000000},
      {"us", 1000000000}, {"ms", 1000000000000}, {"s", 1000000000000000}};
  for (const auto& [name, fs] : units)
    if (unit == name) return scale * fs;
  return 0;
}

std::string format_time_fs(uint64_t fs) {
  static const std::pair<const char*, uint64_t> units[] = {
      {"s", 1000000000000000}, {"ms", 1000000000000}, {"us", 1000000000},
      {"ns", 1000000},         {"ps", 1000},          {"fs", 1}};
  for (const auto& [name, per] : units)
    if (fs % per == 0 && (fs != 0 || per == 1000)) return std::to_string(fs / per) + " " + name;
  return std::to_string(fs) + " fs";
}

std::string shorten(std::string_view bits) {
  std::string s;
  s.reserve(bits.size());
  for (char c : bits) s += lower_bit(c);
  s.erase(0, redundant_prefix(s));
  return s;
}

std::string expand(const std::string& value, int width) {
  if (value.empty() || value[0] == 'r' || value.size() >= static_cast<size_t>(width)) return value;
  const char fill = value[0] == '1' ? '0' : value[0];
  return std::string(static_cast<size_t>(width) - value.size(), fill) + value;
}

const std::string* value_at(const Signal& s, uint64_t time, size_t& cursor) {
  if (cursor > s.changes.size()) cursor = 0;
  if (cursor > 0 && s.changes[cursor - 1].time > time) cursor = 0;
  while (cursor < s.changes.size() && s.changes[cursor].time <= time) ++cursor;
  return cursor == 0 ? nullptr : &s.changes[cursor - 1].value;
}

std::string write_vcd(const Waveform& w, const WriteOptions& options) {
  std::string out;
  out += "$date\n  " + w.date + "\n$end\n";
  out += "$version\n  " + w.version + "\n$end\n";
  if (w.timescale_fs != 0) {
    // The largest unit that divides the scale; the factor is 1, 10 or 100.
    std::string t = format_time_fs(w.timescale_fs);
    t.erase(std::remove(t.begin(), t.end(), ' '), t.end());
    out += "$timescale " + t + " $end\n";
  }

  // Vars grouped by scope path, scopes in order of first appearance.
  std::vector<size_t> order(w.vars.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (options.reverse_declarations) std::reverse(order.begin(), order.end());
  // One code per signal that some var still names, numbered in var order.
  std::vector<std::string> codes(w.signals.size());
  size_t next_code = static_cast<size_t>(std::max(0, options.code_offset));
  for (const Var& v : w.vars)
    if (v.signal < codes.size() && codes[v.signal].empty()) codes[v.signal] = code_of(next_code++);

  struct Scope {
    std::map<std::string, size_t> index;  // child name -> position in children
    std::vector<std::pair<std::string, Scope>> children;
    std::vector<size_t> vars;
  };
  Scope root;
  for (size_t i : order) {
    const std::string& name = w.vars[i].name;
    Scope* s = &root;
    size_t start = 0;
    for (size_t dot; (dot = name.find('.', start)) != std::string::npos; start = dot + 1) {
      const std::string part = name.substr(start, dot - start);
      auto it = s->index.find(part);
      if (it == s->index.end()) {
        it = s->index.emplace(part, s->children.size()).first;
        s->children.emplace_back(part, Scope{});
      }
      s = &s->children[it->second].second;
    }
    s->vars.push_back(i);
  }
  auto emit = [&](auto&& self, const Scope& s) -> void {
    for (size_t i : s.vars) {
      const Var& v = w.vars[i];
      const size_t dot = v.name.rfind('.');
      std::string ref = dot == std::string::npos ? v.name : v.name.substr(dot + 1);
      if (v.width > 1 && ref.find('[') == std::string::npos)
        ref += " [" + std::to_string(v.width - 1) + ":0]";
      out += "$var " + (v.type.empty() ? std::string("wire") : v.type) + " " +
             std::to_string(v.width) + " " + codes[v.signal] + " " + ref + " $end\n";
    }
    for (const auto& [name, child] : s.children) {
      out += "$scope module " + name + " $end\n";
      self(self, child);
      out += "$upscope $end\n";
    }
  };
  emit(emit, root);
  out += "$enddefinitions $end\n";

  // Every change, merged in time order (stable: signal order within a time).
  std::vector<std::pair<uint64_t, std::pair<size_t, size_t>>> all;
  for (size_t i = 0; i < w.signals.size(); ++i)
    for (size_t k = 0; !codes[i].empty() && k < w.signals[i].changes.size(); ++k)
      all.push_back({w.signals[i].changes[k].time, {i, k}});
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  bool first = true;
  uint64_t now = 0;
  for (const auto& [time, at] : all) {
    if (first || time != now) {
      out += "#" + std::to_string(time) + "\n";
      now = time;
      first = false;
    }
    const Signal& s = w.signals[at.first];
    const std::string& v = s.changes[at.second].value;
    const std::string& code = codes[at.first];
    if (v[0] == 'r')
      out += v + " " + code + "\n";
    else if (s.width == 1)
      out += v + code + "\n";
    else
      out += "b" + (options.minimal_values ? v : expand(v, s.width)) + " " + code + "\n";
  }
  if (first || w.end_time != now) out += "#" + std::to_string(w.end_time) + "\n";
  return out;
}

}  // namespace brdf::wave
