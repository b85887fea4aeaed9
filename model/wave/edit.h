// The deliberate edits of brdf-vcdedit, which show what the waveform
// regression catches and what it ignores.
#pragma once

#include <string>
#include <vector>

#include "vcd.h"

namespace brdf::wave {

struct Edits {
  std::vector<std::string> renames;  // OLD=NEW, full hierarchical names
  std::vector<std::string> drops;    // NAME
  std::vector<std::string> flips;    // NAME@TIME: bit 0 of the value NAME takes at TIME
  std::vector<std::string> delays;   // NAME@TIME: every change but the first TIME later
};

// Applies e to w in that order (renames, drops, flips, delays). Empty, or
// one line naming the option and its bad value.
std::string apply_edits(Waveform& w, const Edits& e);

}  // namespace brdf::wave
