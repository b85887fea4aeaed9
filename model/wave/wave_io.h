// Waveform files on disk: VCD or FST, chosen by the file name or a flag.
// FST is read and written through gtkwave's converters (fst2vcd, vcd2fst),
// since Debian has no FST library for C++; harnesses whose writer knows only
// one format (SystemC: VCD; Verilator --trace-fst: FST) write that format
// under a temporary name and TraceOutput converts and renames it when done,
// so that a waveform is never left half-written under its real name.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vcd.h"

namespace brdf::wave {

enum class Format { kVcd, kFst };
const char* extension(Format f);  // ".vcd", ".fst"

// flag "vcd" or "fst", else the extension of `path`; nullopt and the reason
// in `error` when neither decides.
std::optional<Format> format_for(const std::string& path, const std::string& flag,
                                 std::string& error);

// The help text of a --trace-format option.
inline const char* kTraceFormatHelp =
    "waveform format: vcd or fst (default: by the file name, .vcd or .fst)";

// Reads a .vcd, or a .fst through fst2vcd. On error, `error` says what is
// wrong and `line` where (0: not tied to a line); the file name is not in it.
ParseResult read_waveform(const std::string& path);

// FST's block structure (a header block first, blocks tiling the file
// exactly): "" when sound, else why not. fst2vcd can hang on a truncated
// file, so this runs first.
std::string check_fst_blocks(const std::string& bytes);

// Runs argv (argv[0] looked up on PATH unless it has a '/') with stdin and
// stderr on /dev/null, stdout into `captured` (or /dev/null if null). Kills it
// after `idle_seconds` without output. "" on exit 0, else what went wrong.
std::string run_program(const std::vector<std::string>& argv, std::string* captured,
                        int idle_seconds = 30);

// A waveform being written. The writer writes `native` format to
// writer_path(); finish() converts it to the wanted format if needed and
// renames it to `path`. A run that fails still calls finish(): its waveform
// is wanted most.
class TraceOutput {
 public:
  TraceOutput(std::string path, Format wanted, Format native);
  ~TraceOutput();  // removes the temporaries
  TraceOutput(const TraceOutput&) = delete;
  TraceOutput& operator=(const TraceOutput&) = delete;

  const std::string& path() const { return path_; }
  // Ends in the native format's extension (SystemC appends ".vcd" itself:
  // give it writer_stem()).
  const std::string& writer_path() const { return writer_path_; }
  std::string writer_stem() const;
  // "" on success, else the reason (with the file name).
  std::string finish();

 private:
  std::vector<std::string> temporaries() const;

  std::string path_, writer_path_;
  Format wanted_, native_;
  bool finished_ = false;
};

}  // namespace brdf::wave
