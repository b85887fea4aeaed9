// What the figure tools share: numbers for CSV, the output files, gnuplot.
#pragma once

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace brdf::sweep {

// A double as CSV text, %.<digits>g: the same bytes on every run. Nine
// digits tell every figure apart; six keep the per-n tables small.
std::string csv_number(double v, int digits = 9);

// Creates dir if need be and checks that a file can be created in it, so
// that a tool refuses an unwritable --out before its computation rather
// than after. Empty on success, else one line.
std::string check_output_dir(const std::string& dir);

// Checks that `gnuplot` names an executable (a path, or a name on PATH), so
// that a tool refuses a bad --gnuplot before it writes anything. Empty on
// success, else one line.
std::string check_gnuplot(const std::string& gnuplot);

// Writes every (name, contents) into dir, each through a temporary file
// renamed when all are complete. Empty on success, else one line.
std::string write_outputs(const std::string& dir,
                          const std::vector<std::pair<std::string, std::string>>& files);

// Runs `gnuplot -e "datadir='<dir>'; outfile='<tmp>'; plotdir='<script's
// dir>'" <script>` and renames the PNG it wrote to <dir>/<png_name>. Empty
// on success, else one line.
std::string plot_png(const std::string& gnuplot, const std::string& script, const std::string& dir,
                     const std::string& png_name);

// A tool's outputs: write_outputs() of files, then plot_png() of every
// (script path, PNG name) of plots, each file named on log as
// "<tool>: wrote <dir>/<name>". Empty on success, else one line.
std::string write_outputs_and_plots(const std::string& tool, std::FILE* log, const std::string& dir,
                                    const std::vector<std::pair<std::string, std::string>>& files,
                                    const std::string& gnuplot,
                                    const std::vector<std::pair<std::string, std::string>>& plots);

}  // namespace brdf::sweep
