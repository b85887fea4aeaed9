// brdf-methods: the accuracy of every method of computing cos^n, and of the
// quadratic with k = 0..3 squarings, for every n: the double version
// maximised over t, the fixed-point version over every cos code 0 .. 1.0
// (model/figures/methods_sweep.h: the table and the files of --out).
//
// Exit 1 when a fixed-point version strays beyond its documented bound
// from its double version, or is not monotonic in cos; 2 bad usage.
#include <string>

#include "brdf/cli.h"
#include "methods_sweep.h"
#include "plot.h"

int main(int argc, char** argv) {
  brdf::cli::App app{
      "Accuracy of every method of computing cos^n and of the quadratic with k squarings, "
      "double and fixed point, for every n."};
  app.exit_codes(
      "0 done, 1 a fixed-point version beyond its bound or not monotonic, 2 bad usage or input.");
  brdf::sweep::MethodsOptions o;
  o.tool = "brdf-methods";
  o.gnuplot = BRDF_GNUPLOT;
  o.plot_dir = BRDF_PLOT_DIR;
  bool no_png = false;
  app.add_option("--out", o.out_dir, "directory for the CSV, Markdown and PNG files");
  brdf::cli::add_n_list(app, o.ns);
  brdf::cli::add_threads(app, o.threads, "worker threads");
  app.add_flag("--no-png", no_png, "no plots");
  app.add_option("--gnuplot", o.gnuplot, "gnuplot executable")->capture_default_str();
  if (const auto rc = brdf::cli::parse(app, argc, argv, o.tool)) return *rc;
  o.png = !no_png;
  if (!o.out_dir.empty() && o.png)
    if (const std::string why = brdf::sweep::check_gnuplot(o.gnuplot); !why.empty())
      return brdf::cli::fail(o.tool, 2, why);
  if (!o.out_dir.empty())
    if (const std::string why = brdf::sweep::check_output_dir(o.out_dir); !why.empty())
      return brdf::cli::fail(o.tool, 2, why);
  return brdf::sweep::run_methods(o);
}
