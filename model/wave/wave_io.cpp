#include "wave_io.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "brdf/process.h"
#include "brdf/temp_files.h"

#ifndef BRDF_FST2VCD
#define BRDF_FST2VCD "fst2vcd"
#endif
#ifndef BRDF_VCD2FST
#define BRDF_VCD2FST "vcd2fst"
#endif

namespace brdf::wave {
namespace {

bool ends_with(const std::string& s, const char* suffix) {
  const size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// An FST file's block structure, read back: a writer that meets a full disk
// carries on and closes a cut file without a word (Verilator's does).
std::string check_fst_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && in.fail()) return std::string("cannot read it back: ") + std::strerror(errno);
  if (bytes.empty()) return "empty file";
  return check_fst_blocks(bytes);
}

// A VCD file's ends, read back: SystemC's writer, too, carries on past a
// failed write. A file cut short by a full disk almost always ends inside a
// line; one cut exactly at a line's end is not seen here.
std::string check_vcd_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : -1;
  if (size < 0) return std::string("cannot read it back: ") + std::strerror(errno);
  if (size == 0) return "empty file";
  char first = 0, last = 0;
  in.seekg(0);
  in.get(first);
  in.seekg(size - 1);
  in.get(last);
  if (!in) return std::string("cannot read it back: ") + std::strerror(errno);
  if (first != '$' || last != '\n') return "cut short (it does not end with a whole line)";
  return {};
}

std::string program_name(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

const char* extension(Format f) { return f == Format::kVcd ? ".vcd" : ".fst"; }

std::optional<Format> format_for(const std::string& path, const std::string& flag,
                                 std::string& error) {
  if (flag == "vcd") return Format::kVcd;
  if (flag == "fst") return Format::kFst;
  if (!flag.empty()) {
    error = "--trace-format " + flag + ": expected vcd or fst";
    return std::nullopt;
  }
  if (ends_with(path, ".vcd")) return Format::kVcd;
  if (ends_with(path, ".fst")) return Format::kFst;
  error =
      path + ": unknown waveform type; expected a name ending in .vcd or .fst, or --trace-format";
  return std::nullopt;
}

std::string check_fst_blocks(const std::string& bytes) {
  // Block types of gtkwave's fstapi.h: 0 header, 1..8 data, hierarchy and
  // geometry, 254 a whole-file zlib wrapper, 255 skip.
  size_t pos = 0;
  bool first = true;
  while (pos < bytes.size()) {
    const auto type = static_cast<unsigned char>(bytes[pos]);
    if ((first && type != 0 && type != 254) || (type > 8 && type < 254))
      return "not an FST file (block type " + std::to_string(type) + " at byte " +
             std::to_string(pos) + ")";
    if (bytes.size() - pos < 9)
      return "truncated FST file (block header at byte " + std::to_string(pos) + " is cut short)";
    uint64_t length = 0;
    for (int i = 1; i <= 8; ++i)
      length = length << 8 | static_cast<unsigned char>(bytes[pos + static_cast<size_t>(i)]);
    if (length < 8 || length > bytes.size() - pos - 1)
      return "truncated FST file (block at byte " + std::to_string(pos) + " claims " +
             std::to_string(length) + " bytes, " + std::to_string(bytes.size() - pos - 1) +
             " left)";
    pos += 1 + static_cast<size_t>(length);
    first = false;
  }
  return {};
}

std::string run_program(const std::vector<std::string>& argv, std::string* captured,
                        int idle_seconds) {
  const std::string name = program_name(argv.at(0));
  int fds[2] = {-1, -1};
  if (captured && pipe2(fds, O_CLOEXEC) != 0)
    return "cannot create a pipe for " + name + ": " + std::strerror(errno);
  brdf::process::Spawn child;
  child.open(0, "/dev/null", O_RDONLY);
  if (captured)
    child.dup2(fds[1], 1);
  else
    child.open(1, "/dev/null", O_WRONLY);
  child.open(2, "/dev/null", O_WRONLY);
  pid_t pid = 0;
  const int spawned = child.start(argv, pid);
  if (captured) close(fds[1]);
  if (spawned != 0) {
    if (captured) close(fds[0]);
    return "cannot run " + argv[0] + ": " + std::strerror(spawned);
  }
  bool hung = false;
  if (captured) {
    char buf[1 << 16];
    while (true) {
      pollfd p{fds[0], POLLIN, 0};
      const int ready = poll(&p, 1, idle_seconds * 1000);
      if (ready < 0 && errno == EINTR) continue;
      if (ready <= 0) {
        hung = true;
        kill(pid, SIGKILL);
        break;
      }
      const ssize_t got = read(fds[0], buf, sizeof buf);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) break;
      captured->append(buf, static_cast<size_t>(got));
    }
    close(fds[0]);
  }
  int status = 0;
  if (const int rc = brdf::process::wait_for(pid, status); rc != 0)
    return "cannot wait for " + name + ": " + std::strerror(rc);
  if (hung) return name + " gave no output for " + std::to_string(idle_seconds) + " s; stopped";
  if (WIFSIGNALED(status)) return name + " died of signal " + std::to_string(WTERMSIG(status));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return name + " failed (exit " + std::to_string(WEXITSTATUS(status)) + ")";
  return {};
}

ParseResult read_waveform(const std::string& path) {
  ParseResult r;
  const bool vcd = ends_with(path, ".vcd"), fst = ends_with(path, ".fst");
  if (!vcd && !fst) {
    r.error = "unknown file type; expected a name ending in .vcd or .fst";
    return r;
  }
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) {
    r.error = std::string("cannot open: ") + std::strerror(errno);
    return r;
  }
  if (!S_ISREG(st.st_mode)) {
    r.error = "not a regular file";
    return r;
  }
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<size_t>(st.st_size), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(text.size()))) {
    r.error = std::string("cannot read: ") + std::strerror(errno);
    return r;
  }
  if (vcd) return parse_vcd(text);
  if (text.empty()) {
    r.error = "empty file";
    return r;
  }
  if (const std::string why = check_fst_blocks(text); !why.empty()) {
    r.error = why;
    return r;
  }
  std::string converted;
  if (const std::string why = run_program({BRDF_FST2VCD, "-f", path}, &converted); !why.empty()) {
    r.error = "not a readable FST file: " + why;
    return r;
  }
  r = parse_vcd(converted);
  if (!r.ok()) r.error = "in fst2vcd's output: " + r.error;
  return r;
}

TraceOutput::TraceOutput(std::string path, Format wanted, Format native)
    : path_(std::move(path)),
      writer_path_(path_ + ".tmp" + extension(native)),
      wanted_(wanted),
      native_(native) {
  // Every temporary goes if the run is interrupted (brdf/temp_files.h),
  // the FST writers' hierarchy files (NAME.hier, removed at their close)
  // included.
  for (const std::string& t : temporaries()) temp_files::add(t);
  std::remove(writer_path_.c_str());
}

TraceOutput::~TraceOutput() {
  for (const std::string& t : temporaries()) {
    std::remove(t.c_str());
    temp_files::remove(t);
  }
}

std::vector<std::string> TraceOutput::temporaries() const {
  return {writer_path_, writer_path_ + ".hier", path_ + ".tmp", path_ + ".tmp.hier"};
}

std::string TraceOutput::writer_stem() const {
  return writer_path_.substr(0, writer_path_.size() - std::strlen(extension(native_)));
}

std::string TraceOutput::finish() {
  if (finished_) return {};
  finished_ = true;
  std::string ready = writer_path_;
  // Writers do not say when a write fails (a full disk): read back.
  const std::string written =
      native_ == Format::kFst ? check_fst_file(writer_path_) : check_vcd_file(writer_path_);
  if (!written.empty())
    return path_ + ": writing " + writer_path_ + " failed (disk full?): " + written;
  if (wanted_ != native_) {
    ready = path_ + ".tmp";
    const std::vector<std::string> argv =
        native_ == Format::kFst
            ? std::vector<std::string>{BRDF_FST2VCD, "-f", writer_path_, "-o", ready}
            : std::vector<std::string>{BRDF_VCD2FST, "-v", writer_path_, "-f", ready};
    if (const std::string why = run_program(argv, nullptr); !why.empty())
      return path_ + ": converting " + writer_path_ + ": " + why;
    std::remove(writer_path_.c_str());
    const std::string converted =
        wanted_ == Format::kFst ? check_fst_file(ready) : check_vcd_file(ready);
    if (!converted.empty())
      return path_ + ": writing " + ready + " failed (disk full?): " + converted;
  }
  if (std::rename(ready.c_str(), path_.c_str()) != 0)
    return path_ + ": cannot rename " + ready + " into place: " + std::strerror(errno);
  // Untracked only once renamed: an interrupt before would leave it.
  temp_files::remove(ready);
  return {};
}

}  // namespace brdf::wave
