// brdf-user-flow-check: the output of a user-flow testbench (user_flow_tb.sv,
// user_flow_stream_tb.sv) against the golden datapath, bit for bit.
//
//   brdf-user-flow-check <output file>
//
// A result line, "<bench>: n <hex> cos <hex> spec <hex> range_err <0|1>",
// must equal fixed::spec() of the paper's PROM word prom_table()[n] and
// fixed::range_error(n); the line "<bench>: <count> results" must follow the
// results and count them, at least one. Other lines (the simulator's own)
// are skipped. Exit: 0 every result equal, 1 a difference or a malformed or
// missing count, 2 bad usage or an unreadable file.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "brdf/cli.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/prom.h"

namespace {

constexpr const char* kTool = "brdf-user-flow-check";

std::string hex(uint32_t v, int digits) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%0*x", digits, v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  brdf::cli::App app{"A user-flow testbench's results against the golden datapath, bit for bit."};
  app.add_option("file", path, "the testbench's output")->required();
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;

  std::ifstream in(path);
  if (!in) return brdf::cli::fail(kTool, 2, path + ": cannot open");

  namespace fmt = brdf::fmt;
  namespace fixed = brdf::fixed;
  const std::vector<uint32_t> table = brdf::prom_table();
  const std::regex result_re(
      "^[a-z_]+: n ([0-9a-f]{3}) cos ([0-9a-f]{5}) spec ([0-9a-f]{5}) range_err ([01])$");
  const std::regex count_re("^[a-z_]+: ([0-9]+) results$");
  long results = 0;
  long counted = -1;
  long line_no = 0;
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = path + ": line " + std::to_string(line_no) + ": ";
    if (std::regex_match(line, m, result_re)) {
      if (counted >= 0) return brdf::cli::fail(kTool, 1, where + "a result after the count");
      const uint32_t n = static_cast<uint32_t>(std::stoul(m[1], nullptr, 16));
      const uint32_t cos = static_cast<uint32_t>(std::stoul(m[2], nullptr, 16));
      const uint32_t spec = static_cast<uint32_t>(std::stoul(m[3], nullptr, 16));
      const bool range_err = m[4] == "1";
      if (n >= (1u << fmt::kNBits) || cos >= (1u << fmt::kCosBits))
        return brdf::cli::fail(kTool, 1, where + "n or cos beyond the block's inputs");
      const uint32_t want = fixed::spec(table[n], cos);
      const bool want_range_err = fixed::range_error(n);
      if (spec != want || range_err != want_range_err)
        return brdf::cli::fail(kTool, 1,
                               where + "n " + hex(n, 3) + " cos " + hex(cos, 5) + ": spec " +
                                   hex(spec, 5) + " range_err " + (range_err ? "1" : "0") +
                                   ", golden spec " + hex(want, 5) + " range_err " +
                                   (want_range_err ? "1" : "0"));
      ++results;
    } else if (std::regex_match(line, m, count_re)) {
      if (counted >= 0) return brdf::cli::fail(kTool, 1, where + "a second count");
      counted = std::stol(m[1]);
    }
  }
  if (counted < 0) return brdf::cli::fail(kTool, 1, path + ": no '<bench>: <count> results' line");
  if (counted != results || results == 0)
    return brdf::cli::fail(kTool, 1,
                           path + ": " + std::to_string(results) + " result lines, the count says " +
                               std::to_string(counted) + " (expected at least one)");
  std::printf("%s: %ld results, equal to the golden datapath\n", path.c_str(), results);
  return 0;
}
