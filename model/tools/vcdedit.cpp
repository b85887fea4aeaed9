// brdf-vcdedit: rewrites a VCD file with deliberate changes, to show what the
// waveform regression catches (a changed latency, a one-LSB change, a renamed
// or missing signal) and what it ignores (another date, declaration order,
// identifier codes, leading zeros).
//
//   brdf-vcdedit IN.vcd OUT.vcd [--date TEXT] [--reverse] [--code-offset N]
//                [--minimal-values] [--rename OLD=NEW] [--drop NAME]
//                [--flip NAME@TIME] [--delay NAME@TIME]
//
// Aliases (names sharing one identifier code) change together.
//
// Exit 0: written; 2: bad usage or input (one line on stderr).
#include <cstdio>
#include <fstream>
#include <string>

#include "brdf/cli.h"
#include "brdf/prom_image.h"
#include "edit.h"
#include "vcd.h"
#include "wave_io.h"

namespace {

constexpr const char* kTool = "brdf-vcdedit";

int bad_input(const std::string& what) { return brdf::cli::fail(kTool, 2, what); }

}  // namespace

int main(int argc, char** argv) {
  brdf::cli::App app{
      "Rewrites a VCD file with deliberate changes (for the waveform regression's tests)."};
  app.exit_codes("0 written, 2 bad usage or input.");
  std::string in_path, out_path, date;
  bool reverse = false, minimal = false;
  int code_offset = 0;
  brdf::wave::Edits edits;
  app.add_option("IN", in_path, "VCD (or FST) to read")->required();
  app.add_option("OUT", out_path, "VCD to write")->required();
  app.add_option("--date", date, "replace $date");
  app.add_flag("--reverse", reverse, "declare scopes and signals in reverse order");
  app.add_option("--code-offset", code_offset, "start the identifier codes N codes later")
      ->check(brdf::cli::Range(0, 1000000));
  app.add_flag("--minimal-values", minimal, "write vectors without leading zeros");
  app.add_option("--rename", edits.renames, "OLD=NEW: rename a signal (full hierarchical names)");
  app.add_option("--drop", edits.drops, "NAME: remove a signal");
  app.add_option("--flip", edits.flips, "NAME@TIME: flip bit 0 of the value NAME takes at TIME");
  app.add_option(
      "--delay", edits.delays,
      "NAME@TIME: every change of NAME but its first (the initial value) happens TIME units "
      "later");
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;

  brdf::wave::ParseResult r = brdf::wave::read_waveform(in_path);
  if (!r.ok())
    return bad_input(in_path + (r.line ? ":" + std::to_string(r.line) : "") + ": " + r.error);
  brdf::wave::Waveform& w = r.wave;
  if (!date.empty()) w.date = date;

  if (const std::string why = brdf::wave::apply_edits(w, edits); !why.empty())
    return bad_input(why);

  brdf::wave::WriteOptions options;
  options.reverse_declarations = reverse;
  options.code_offset = code_offset;
  options.minimal_values = minimal;
  if (const std::string err =
          brdf::write_files_atomically({{out_path, brdf::wave::write_vcd(w, options)}});
      !err.empty())
    return bad_input(err);
  return 0;
}
