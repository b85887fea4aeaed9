// The contact sheet (docs/render.md): a scene cast once, rendered exactly
// (pow in double) and through each configuration named, in one PNG: each
// image beside its heat map of the specular error, captioned with PSNR and
// SSIM against the exact image (on the 8-bit image and on the specular term
// alone), the worst and mean specular error, the fragments simulated and
// the block's latency from the committed cost sweep; and a CSV of the same
// figures.
#pragma once

#include <string>
#include <vector>

#include "config.h"
#include "render.h"

namespace brdf::render {

// A configuration's row of docs/cost/sweep.csv: its latency in cycles and
// in ns on each device, as written there ("" where the sweep has none).
struct SweepRow {
  bool found = false;
  int latency_cycles = 0;
  std::string hx8k_ns, up5k_ns;
};
// The rows of ids, read from the sweep at path; "" or one line naming the
// file and what is wrong. An id the sweep lacks gives found = false.
std::string read_sweep(const std::string& path, const std::vector<std::string>& ids,
                       std::vector<SweepRow>& out);
// The committed sweep, as the build names it.
std::string sweep_csv();

// Renders the sheet of opt.compare to opt.output (and opt.csv); the exit
// code of render().
int render_sheet(const Options& opt);

}  // namespace brdf::render
