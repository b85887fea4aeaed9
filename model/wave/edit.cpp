#include "edit.h"

#include <algorithm>
#include <cstdint>

namespace brdf::wave {

namespace {

Var* find(Waveform& w, const std::string& name) {
  for (Var& v : w.vars)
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

std::string apply_edits(Waveform& w, const Edits& e) {
  for (const std::string& spec : e.renames) {
    const size_t eq = spec.find('=');
    Var* v = eq == std::string::npos ? nullptr : find(w, spec.substr(0, eq));
    if (!v) return "--rename " + spec + ": expected OLD=NEW with OLD a signal of IN";
    v->name = spec.substr(eq + 1);
  }
  for (const std::string& name : e.drops) {
    Var* v = find(w, name);
    if (!v) return "--drop " + name + ": no such signal";
    w.vars.erase(w.vars.begin() + (v - w.vars.data()));
  }
  for (const std::string& spec : e.flips) {
    std::string name;
    uint64_t time = 0;
    Var* v = split_at(spec, name, time) ? find(w, name) : nullptr;
    if (!v) return "--flip " + spec + ": expected NAME@TIME with NAME a signal of IN";
    Signal& s = w.signals[v->signal];
    bool done = false;
    for (Change& c : s.changes) {
      if (c.time != time || c.value[0] == 'r') continue;
      std::string bits = expand(c.value, s.width);
      bits.back() = bits.back() == '1' ? '0' : '1';
      c.value = shorten(bits);
      done = true;
    }
    if (!done) return "--flip " + spec + ": " + name + " has no bit change at that time";
  }
  for (const std::string& spec : e.delays) {
    std::string name;
    uint64_t by = 0;
    Var* v = split_at(spec, name, by) ? find(w, name) : nullptr;
    if (!v) return "--delay " + spec + ": expected NAME@TIME with NAME a signal of IN";
    // The first change (the initial value) stays, the others move.
    std::vector<Change>& changes = w.signals[v->signal].changes;
    for (size_t i = 1; i < changes.size(); ++i) changes[i].time += by;
    for (const Change& c : w.signals[v->signal].changes) w.end_time = std::max(w.end_time, c.time);
  }

  return {};
}

}  // namespace brdf::wave
