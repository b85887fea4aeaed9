#include "brdf/cli.h"

#include <cstdio>

#include "brdf/format.h"

namespace brdf::cli {

std::optional<int> parse(CLI::App& app, int argc, const char* const* argv,
                         const std::string& tool) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help: the help on stdout
    return fail(tool, 2, e.what());
  }
  return std::nullopt;
}

int fail(const std::string& tool, int rc, const std::string& what) {
  std::string line = what;
  for (char& c : line)
    if (c == '\n') c = ' ';
  std::fprintf(stderr, "%s: %s\n", tool.c_str(), line.c_str());
  return rc;
}

namespace {

// text as a decimal int, all of it; nullopt if any of it is not.
std::optional<int> whole_int(const std::string& text) {
  size_t used = 0;
  try {
    const int n = std::stoi(text, &used);
    if (used == text.size()) return n;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// Checks the text, before CLI11 converts it, so that every spelling of a bad
// count (0, 65, -1, x) gets the same message.
CLI::Validator threads_range() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::optional<int> n = whole_int(text);
        if (!n || *n < 1 || *n > kThreadsMax)
          return "expected 1.." + std::to_string(kThreadsMax) + ", got " + text;
        return {};
      },
      "1.." + std::to_string(kThreadsMax));
}

template <typename Count>
CLI::Option* add_threads_option(CLI::App& app, Count& threads, const std::string& help) {
  return app.add_option("--threads", threads, help)->check(threads_range())->capture_default_str();
}

}  // namespace

CLI::Option* add_threads(CLI::App& app, unsigned& threads, const std::string& help) {
  return add_threads_option(app, threads, help);
}

CLI::Option* add_threads(CLI::App& app, int& threads, const std::string& help) {
  return add_threads_option(app, threads, help);
}

std::vector<int> parse_n_list(const std::string& text, std::string& error, NListWording wording) {
  std::vector<int> ns;
  // Every item between commas, the empty ones (as in "1,,2" or "1,") too.
  for (size_t start = 0;;) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma - start);
    const std::optional<int> n = whole_int(item);
    if (!n || *n < fmt::kNMin || *n > fmt::kNMax || (!ns.empty() && *n <= ns.back())) {
      const std::string range = std::to_string(fmt::kNMin) + ".." + std::to_string(fmt::kNMax);
      error = wording == NListWording::kRangeFirst
                  ? "--n-list: expected n in " + range + ", increasing, separated by commas"
                  : "--n-list: expected increasing n in " + range + " separated by commas";
      error += ", got '" + item + "'";
      return {};
    }
    ns.push_back(*n);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return ns;
}

std::vector<int> every_n() {
  std::vector<int> ns;
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) ns.push_back(n);
  return ns;
}

CLI::Option* add_n_list(CLI::App& app, std::vector<int>& ns, NListWording wording) {
  ns = every_n();
  return app.add_option_function<std::string>(
      "--n-list",
      [&ns, wording](const std::string& text) {
        std::string error;
        ns = parse_n_list(text, error, wording);
        if (!error.empty()) throw CLI::ValidationError(error);
      },
      "only these n, increasing, e.g. 1,2,100 (default every n " + std::to_string(fmt::kNMin) +
          ".." + std::to_string(fmt::kNMax) + ")");
}

}  // namespace brdf::cli
