// brdf-cost report: joins what the stages of the sweep wrote into a work
// folder, and writes the report (report.md), the table (sweep.csv), the
// input-precision table (precision.csv) and the plots.
//
//   <work>/software.json         brdf-cost software (required)
//   <work>/bench.json            brdf-cost-bench --benchmark_format=json
//   <work>/rtl/<id>.json         brdf-cost-rtl-<id> --out
//   <work>/pnr/<id>-<dev>.json   brdf-cost pnr --out
//
// Any of the last three may be missing (the report then shows "—"); a file
// that is there but malformed, or that describes another configuration
// than configs.txt, is an input error. Where the RTL and the golden model
// both measured the same configuration over the same n, their figures must
// be equal bit for bit.
#pragma once

#include <string>

namespace brdf::cost {

struct ReportOptions {
  std::string work, configs, out;
  std::string gnuplot = "gnuplot";
  std::string plot_dir;                   // the .gp scripts
  std::string machine;                    // one line describing the machine, for the report
  std::string command = "scripts/cost";  // how the report was made
  double seconds = 0;                     // how long the sweep took, 0: unknown
  bool png = true;
};

// 0: written; 1: the RTL and the golden model disagree; 2: bad input (error
// holds one line).
int write_report(const ReportOptions& o, std::string& error);

}  // namespace brdf::cost
