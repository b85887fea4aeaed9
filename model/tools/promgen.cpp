// brdf-promgen: writes the PROM image set of a(n) (hex, MIF, COE, binary,
// Verilog case ROM, JSON manifest), or with --squarings K that of a block with K squaring
// stages (j and a per n), and, on request, rtl/brdf_format.vh; or with
// --pow ID|all the tables of the log2/exp2 pow unit (docs/pow.md).
//
// Exit status: 0 written; 2 bad input or usage (one line on stderr, nothing
// written). All files of a run are written to temporary names first and
// renamed together, so a failed run leaves existing files as they were.
#include <sys/stat.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "brdf/cli.h"
#include "brdf/format.h"
#include "brdf/pow_image.h"
#include "brdf/pow_unit.h"
#include "brdf/seg_image.h"
#include "brdf/prom.h"
#include "brdf/datapath.h"
#include "brdf/prom_image.h"
#include "brdf/squarings.h"

namespace {

constexpr int kExitUsage = 2;

constexpr const char* kTool = "brdf-promgen";

int fail(const std::string& message) { return brdf::cli::fail(kTool, kExitUsage, message); }

bool is_directory(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// "hex,mif": each format once. Empty, or why not.
std::string parse_formats(const std::string& text, std::vector<brdf::ImageFormat>& formats) {
  for (size_t start = 0;;) {
    const size_t comma = text.find(',', start);
    const std::string name = text.substr(start, comma - start);
    const std::optional<brdf::ImageFormat> f = brdf::parse_image_format(name);
    if (!f) return "--formats: unknown format '" + name + "'; expected hex, mif, coe, bin, v or json";
    for (brdf::ImageFormat seen : formats)
      if (seen == *f) return "--formats: " + name + " given twice";
    formats.push_back(*f);
    if (comma == std::string::npos) return {};
    start = comma + 1;
  }
}

// The portable file-name characters only: the name goes into the JSON
// manifest, which holds UTF-8 text, and into every flow's scripts.
std::string check_basename(const std::string& basename) {
  const bool portable = basename.find_first_not_of(
                            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                            "0123456789._-") == std::string::npos;
  if (basename.empty() || basename == "." || basename == ".." || !portable)
    return "--basename: expected a file name of letters, digits, '.', '_' and '-', got '" +
           basename + "'";
  return {};
}

}  // namespace

// Every file into place at once, then (unless quiet) one line each.
int write_all(const std::vector<std::pair<std::string, std::string>>& files, bool quiet) {
  if (const std::string error = brdf::write_files_atomically(files); !error.empty())
    return fail(error);
  if (!quiet)
    for (const auto& [path, contents] : files)
      std::cout << "wrote " << path << " (" << contents.size() << " bytes)\n";
  return 0;
}

// --pow ID: the tables of one configuration of the pow unit, or of all.
int write_pow_tables(const std::string& pow_id, const std::string& out_dir, bool quiet) {
  std::string error;
  const std::vector<brdf::pow::PowConfig> configs = brdf::pow::pow_configs_named(pow_id, error);
  if (configs.empty()) return fail(error);
  if (!is_directory(out_dir)) return fail("--out-dir: " + out_dir + " is not an existing directory");
  std::vector<std::pair<std::string, std::string>> files;
  for (const brdf::pow::PowConfig& c : configs) {
    if (const std::string why = brdf::pow::check_pow_config(c); !why.empty()) return fail(why);
    if (const std::string why = brdf::pow::check_pow_tables(c, brdf::pow::pow_tables(c));
        !why.empty())
      return fail(why);
    for (auto& [name, contents] : brdf::pow::pow_image_set(c))
      files.emplace_back(out_dir + "/" + name, std::move(contents));
  }
  if (pow_id == "all")
    files.emplace_back(out_dir + "/configs.txt", brdf::pow::pow_config_index(configs));
  return write_all(files, quiet);
}

// --seg: the segmented quadratic's PROM (docs/seg.md).
int write_seg_table(const std::string& out_dir, bool quiet) {
  if (!is_directory(out_dir)) return fail("--out-dir: " + out_dir + " is not an existing directory");
  if (const std::string why = brdf::seg::check_seg_table(brdf::seg::seg_table()); !why.empty())
    return fail(why);
  std::vector<std::pair<std::string, std::string>> files;
  for (auto& [name, contents] : brdf::seg::seg_image_set())
    files.emplace_back(out_dir + "/" + name, std::move(contents));
  return write_all(files, quiet);
}

int main(int argc, char** argv) {
  std::string out_dir = ".";
  std::string basename;
  int squarings = 0;
  brdf::PromFormat format;
  std::string formats_text = "hex,mif,coe,bin,v,json";
  std::string header_path, datapaths_path;
  bool quiet = false;
  std::string pow_id;
  bool seg = false;

  brdf::cli::App app{
      "Writes the PROM image set of a(n), the coefficient of the specular term\n"
      "a*t^2 + (1 - a)*t ~ cos^n(gamma), n = 1..1000: BASENAME.hex ($readmemh), .mif (Intel),\n"
      ".coe (Xilinx), .bin (raw, little-endian), .v (a synthesizable case ROM, module\n"
      "brdf_prom_case) and .json (manifest with SHA-256 of each).\n"
      "--squarings K writes the image of a block with K squaring stages instead: j above a\n"
      "in each word (docs/accuracy.md).",
      "brdf-promgen"};
  app.exit_codes("0 written, 2 bad input or usage (nothing written).");
  app.add_option("--out-dir", out_dir, "Existing directory to write the images to")
      ->capture_default_str();
  app.add_option("--basename", basename,
                 "File name of the images, without extension (default a_coeffs, or "
                 "a_coeffs_kK with --squarings K)");
  app.add_option("--squarings", squarings,
                 "Squaring stages of the block, 0..3 (0: the paper's image)")
      ->capture_default_str();
  app.add_option("--word-bits", format.word_bits, "Width of a PROM word (unsigned)")
      ->capture_default_str();
  app.add_option("--frac-bits", format.frac_bits, "Fraction bits of a PROM word")
      ->capture_default_str();
  app.add_option("--formats", formats_text, "Comma-separated subset of hex,mif,coe,bin,v,json")
      ->capture_default_str();
  app.add_option("--verilog-header", header_path,
                 "Also write the Verilog `define header of model/golden/brdf/format.h "
                 "(rtl/brdf_format.vh; its widths are format.h's, not --word-bits/--frac-bits)");
  app.add_flag("--quiet", quiet, "Print nothing on success");
  app.add_option("--datapaths", datapaths_path,
                 "Also write the datapaths' CMake table (rtl/datapaths.cmake)");
  app.add_option("--pow", pow_id,
                 "Instead: the tables of the log2/exp2 pow unit's configuration ID "
                 "(ID_log2.hex, ID_exp2.hex, ID.json), or of all and configs.txt (docs/pow.md)");

  app.add_flag("--seg", seg,
               "Instead: the segmented quadratic's PROM (seg8.hex, seg8.v, seg8.json; docs/seg.md)");

  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;

  if (!pow_id.empty()) return write_pow_tables(pow_id, out_dir, quiet);
  if (seg) return write_seg_table(out_dir, quiet);

  if (const std::string bad = brdf::check_squarings_format(squarings, format); !bad.empty()) {
    // The check names the field ("frac_bits: ..."); say the option.
    const std::string field = bad.substr(0, bad.find(':'));
    const char* option = field == "frac_bits"   ? "--frac-bits"
                         : field == "squarings" ? "--squarings"
                                                : "--word-bits";
    return fail(option + bad.substr(field.size()));
  }
  if (basename.empty()) basename = brdf::prom_basename(squarings);

  std::vector<brdf::ImageFormat> formats;
  if (const std::string why = parse_formats(formats_text, formats); !why.empty()) return fail(why);

  if (const std::string why = check_basename(basename); !why.empty()) return fail(why);
  if (!is_directory(out_dir))
    return fail("--out-dir: " + out_dir + " is not an existing directory");

  std::vector<std::pair<std::string, std::string>> files;
  for (brdf::ImageFile& img : brdf::prom_image_set(format, basename, formats, squarings))
    files.emplace_back(out_dir + "/" + img.name, std::move(img.contents));
  if (!header_path.empty()) files.emplace_back(header_path, brdf::verilog_format_header());
  if (!datapaths_path.empty()) files.emplace_back(datapaths_path, brdf::datapaths_cmake());

  return write_all(files, quiet);
}
