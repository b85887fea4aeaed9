#pragma once
// The check of another simulator's trace of a unit against its golden
// model, shared by brdf-pow-exhaustive and brdf-seg-exhaustive
// (--check-trace): tb/icarus/brdf_pow_tb.v and brdf_seg_tb.v under Icarus
// write every clock edge as one line, its inputs and the outputs after it,
//
//   rst_n in_valid n(hex) cos(hex) | out_valid range_err spec(hex)
//
// and the outputs after the edge of line t must be those of line
// t - (latency - 1)'s inputs, or all 0 when a reset lies in between (or
// the line is one of the first): the contract of every unit with
// brdf_block's ports.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "brdf/cli.h"
#include "brdf/format.h"
#include "lane_check.h"

namespace brdf::exhaustive {

// Every line of the trace at path against golden(n, cos) -> a result with
// .spec and .range_err, at `latency`; messages start "<tool>: <id>: ". 0 all
// equal, 1 a mismatch, 2 an unreadable file, a malformed line or no edges.
template <typename Golden>
int check_trace_file(const char* tool, const std::string& id, const std::string& path, int latency,
                     Golden&& golden) {
  std::ifstream in(path);
  if (!in) return cli::fail(tool, 2, path + ": cannot read");
  struct Input {
    uint32_t n, cos;
    bool valid;
  };
  std::vector<Input> inputs;
  long last_reset = -1;  // the line of the last edge in reset
  std::string line;
  for (long t = 0; std::getline(in, line); ++t) {
    unsigned rst_n, valid, n, cos, out_valid, range_err, spec;
    char tail;
    if (std::sscanf(line.c_str(), "%1u %1u %3x %5x | %1u %1u %5x %c", &rst_n, &valid, &n, &cos,
                    &out_valid, &range_err, &spec, &tail) != 7 ||
        rst_n > 1 || valid > 1 || out_valid > 1 || range_err > 1 || n >= fmt::kPromDepth ||
        cos >= kCosCodes || spec >= (1u << fmt::kOutBits))
      return cli::fail(tool, 2,
                       path + ":" + std::to_string(t + 1) +
                           ": expected 'rst_n in_valid n cos | out_valid range_err spec' (bits "
                           "0 or 1, n, cos and spec in hex), got '" +
                           line + "'");
    inputs.push_back({n, cos, valid == 1});
    if (rst_n == 0) last_reset = t;
    const long from = t - (latency - 1);
    const bool due = from >= 0 && from > last_reset;
    uint32_t want = pack(0, false, false);
    if (due) {
      const Input& x = inputs[static_cast<size_t>(from)];
      const auto r = golden(x.n, x.cos);
      want = pack(r.spec, r.range_err, x.valid);
    }
    const uint32_t got = pack(spec, range_err == 1, out_valid == 1);
    if (got != want) {
      const std::string why =
          due ? "of line " + std::to_string(from + 1) + "'s inputs" : "a reset lies in between";
      std::fprintf(stderr, "%s: %s: %s:%ld: expected %s (%s), got %s\n", tool, id.c_str(),
                   path.c_str(), t + 1, describe(want).c_str(), why.c_str(), describe(got).c_str());
      return 1;
    }
  }
  if (inputs.empty()) return cli::fail(tool, 2, path + ": no edges");
  std::printf("%s: %s: %zu edges of %s, every output equal to the golden model's at latency %d\n",
              tool, id.c_str(), inputs.size(), path.c_str(), latency);
  return 0;
}

}  // namespace brdf::exhaustive
