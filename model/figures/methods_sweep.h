// The sweep of brdf-methods: the accuracy of every method of computing
// cos^n, and of the quadratic with k = 0..3 squarings, for every n: the
// double version maximised over t, the fixed-point version over every cos
// code 0 .. 1.0.
#pragma once

#include <string>
#include <vector>

namespace brdf::sweep {

struct MethodsOptions {
  std::string tool;     // prefixes every line on stderr
  std::vector<int> ns;  // increasing
  unsigned threads = 2;
  std::string out_dir;  // "": the table on stdout alone
  bool png = true;
  std::string gnuplot;
  std::string plot_dir;  // the gnuplot scripts
};

// Prints the accuracy table (Markdown) and, with out_dir, writes
//   methods.csv         that table
//   methods_per_n.csv   n, then <id>_rel_fixed, <id>_abs_fixed per method
//   squarings.csv       n, then per k: j, the PROM word, a, the figures, the
//                       largest distance of the fixed point from the double
//   accuracy_table.md   the table as printed
// and their plots methods.png and squarings.png. Returns the exit status:
// 0, 1 when a fixed-point version strays beyond its documented bound from
// its double version or is not monotonic in cos, 2 when an output fails.
int run_methods(const MethodsOptions& o);

}  // namespace brdf::sweep
