// The tool a command-line fuzz target runs. One small generated source per
// target defines it (tb/fuzz/CMakeLists.txt), so that cli_fuzz.cpp is
// compiled once for every tool.
#pragma once

namespace brdf::fuzz {

struct CliTarget {
  const char* tool;      // the path of the tool's binary
  const char* fixtures;  // files copied into every run's directory, '|'-separated
  bool sanitized;        // the tool carries the sanitizers: no address-space limit
};

extern const CliTarget kCliTarget;

}  // namespace brdf::fuzz
