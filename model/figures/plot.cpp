#include "plot.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "brdf/prom_image.h"
#include "brdf/temp_files.h"

namespace brdf::sweep {

std::string csv_number(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string check_output_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return dir + ": cannot create the directory: " + ec.message();
  const std::string probe = dir + "/.probe.tmp" + std::to_string(::getpid());
  const temp_files::Tracked tracked(probe);  // unlinked if the run is interrupted
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return dir + ": cannot create a file in it: " + std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return {};
}

std::string check_gnuplot(const std::string& gnuplot) {
  // execlp's search: a name with a slash as it is, else each PATH entry.
  std::vector<std::string> candidates;
  if (gnuplot.find('/') != std::string::npos) {
    candidates.push_back(gnuplot);
  } else if (!gnuplot.empty()) {
    const char* env = std::getenv("PATH");
    const std::string path = env ? env : "/usr/bin:/bin";
    for (size_t start = 0; start <= path.size();) {
      size_t colon = path.find(':', start);
      if (colon == std::string::npos) colon = path.size();
      const std::string dir = colon > start ? path.substr(start, colon - start) : ".";
      candidates.push_back(dir + "/" + gnuplot);
      start = colon + 1;
    }
  }
  for (const std::string& c : candidates) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(c, ec) && ::access(c.c_str(), X_OK) == 0) return {};
  }
  return "--gnuplot " + gnuplot + ": not an executable" +
         (gnuplot.find('/') == std::string::npos ? " on PATH" : "") +
         " (or --no-png for the CSV files only)";
}

std::string write_outputs(const std::string& dir,
                          const std::vector<std::pair<std::string, std::string>>& files) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return dir + ": cannot create the directory: " + ec.message();
  std::vector<std::pair<std::string, std::string>> paths;
  for (const auto& [name, contents] : files) paths.emplace_back(dir + "/" + name, contents);
  return write_files_atomically(paths);
}

std::string plot_png(const std::string& gnuplot, const std::string& script, const std::string& dir,
                     const std::string& png_name) {
  const std::string final_path = dir + "/" + png_name;
  const std::string tmp = final_path + ".tmp";
  const temp_files::Tracked tracked(tmp);  // gnuplot's output, unlinked on an interrupt
  // Single quotes delimit gnuplot strings: refuse paths holding one.
  const std::string plot_dir = std::filesystem::path(script).parent_path().string();
  if (dir.find('\'') != std::string::npos || plot_dir.find('\'') != std::string::npos)
    return dir + ": a quote in a path cannot be passed to gnuplot";
  const std::string vars =
      "datadir='" + dir + "'; outfile='" + tmp + "'; plotdir='" + plot_dir + "'";
  const pid_t pid = fork();
  if (pid < 0) return std::string("gnuplot: cannot fork: ") + std::strerror(errno);
  if (pid == 0) {
    execlp(gnuplot.c_str(), gnuplot.c_str(), "-e", vars.c_str(), script.c_str(),
           static_cast<char*>(nullptr));
    std::fprintf(stderr, "%s: cannot run: %s\n", gnuplot.c_str(), std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return std::string("gnuplot: wait: ") + std::strerror(errno);
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !std::filesystem::exists(tmp, ec)) {
    std::filesystem::remove(tmp, ec);
    return script + ": gnuplot failed (exit " +
           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "), no " + png_name;
  }
  std::filesystem::rename(tmp, final_path, ec);
  if (ec) return final_path + ": cannot rename: " + ec.message();
  return {};
}

std::string write_outputs_and_plots(const std::string& tool, std::FILE* log, const std::string& dir,
                                    const std::vector<std::pair<std::string, std::string>>& files,
                                    const std::string& gnuplot,
                                    const std::vector<std::pair<std::string, std::string>>& plots) {
  if (const std::string why = write_outputs(dir, files); !why.empty()) return why;
  for (const auto& f : files)
    std::fprintf(log, "%s: wrote %s/%s\n", tool.c_str(), dir.c_str(), f.first.c_str());
  for (const auto& [script, png] : plots) {
    if (const std::string why = plot_png(gnuplot, script, dir, png); !why.empty()) return why;
    std::fprintf(log, "%s: wrote %s/%s\n", tool.c_str(), dir.c_str(), png.c_str());
  }
  return {};
}

}  // namespace brdf::sweep
