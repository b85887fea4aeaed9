// The report of brdf-vcddiff: what compare() found, on stdout.
#pragma once

#include <cstddef>
#include <string>

#include "compare.h"
#include "vcd.h"

namespace brdf::wave {

// The files being compared, as the report names them.
struct ComparedFiles {
  std::string path_a, path_b;
  const Waveform& a;
  const Waveform& b;
};

// Prints the summary line, the first max_diffs differences and the verdict,
// each line of the tool's own prefixed with tool. Returns r.same().
bool print_comparison(const std::string& tool, const ComparedFiles& files,
                      const CompareOptions& opt, const CompareResult& r, size_t max_diffs);

}  // namespace brdf::wave
