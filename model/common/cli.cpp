#include "brdf/cli.h"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>

#include "brdf/format.h"

namespace brdf::cli {

Validator Range(int lo, int hi) { return Validator(std::make_shared<CLI::Range>(lo, hi)); }
Validator Range(double lo, double hi) { return Validator(std::make_shared<CLI::Range>(lo, hi)); }
Validator IsMember(std::vector<std::string> names) {
  return Validator(std::make_shared<CLI::IsMember>(std::move(names)));
}

Option* Option::required() {
  o_->required();
  return this;
}
Option* Option::capture_default_str() {
  o_->capture_default_str();
  return this;
}
Option* Option::check(const Validator& v) {
  o_->check(v.get());
  return this;
}
Option* Option::excludes(Option* other) {
  o_->excludes(other->o_);
  return this;
}
Option* Option::each(const std::function<void(std::string)>& f) {
  o_->each(f);
  return this;
}
Option* Option::delimiter(char separator) {
  o_->delimiter(separator);
  return this;
}
std::size_t Option::count() const { return o_->count(); }

App::App(const std::string& description, const std::string& name)
    : owned_(std::make_unique<CLI::App>(description, name)), app_(owned_.get()) {}
App::App(CLI::App* subcommand) : app_(subcommand) {}
App::~App() = default;

Option* App::adopt(CLI::Option* o) {
  options_.push_back(std::make_unique<Option>(o));
  return options_.back().get();
}

template <typename T>
Option* App::add_option(const std::string& name, T& value, const std::string& help) {
  return adopt(app_->add_option(name, value, help));
}
template Option* App::add_option(const std::string&, std::string&, const std::string&);
template Option* App::add_option(const std::string&, int&, const std::string&);
template Option* App::add_option(const std::string&, unsigned&, const std::string&);
template Option* App::add_option(const std::string&, uint64_t&, const std::string&);
template Option* App::add_option(const std::string&, double&, const std::string&);
template Option* App::add_option(const std::string&, std::vector<std::string>&,
                                 const std::string&);

Option* App::add_flag(const std::string& name, bool& value, const std::string& help) {
  return adopt(app_->add_flag(name, value, help));
}
Option* App::add_flag(const std::string& name, const std::function<void(std::int64_t)>& f,
                      const std::string& help) {
  return adopt(app_->add_flag_function(name, f, help));
}

App* App::add_subcommand(const std::string& name, const std::string& help) {
  subcommands_.push_back(std::unique_ptr<App>(new App(app_->add_subcommand(name, help))));
  return subcommands_.back().get();
}

App* App::require_subcommand(int count) {
  app_->require_subcommand(count);
  return this;
}

bool App::parsed() const { return app_->parsed(); }

std::optional<int> parse(App& command, int argc, const char* const* argv,
                         const std::string& tool) {
  CLI::App& app = command.cli();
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
Option* add_threads_option(App& app, Count& threads, const std::string& help) {
  return app.add_option("--threads", threads, help)
      ->check(Validator(std::make_shared<CLI::Validator>(threads_range())))
      ->capture_default_str();
}

}  // namespace

Option* add_threads(App& app, unsigned& threads, const std::string& help) {
  return add_threads_option(app, threads, help);
}

Option* add_threads(App& app, int& threads, const std::string& help) {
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

Option* add_n_list(App& command, std::vector<int>& ns, NListWording wording) {
  ns = every_n();
  return command.adopt(command.cli().add_option_function<std::string>(
      "--n-list",
      [&ns, wording](const std::string& text) {
        std::string error;
        ns = parse_n_list(text, error, wording);
        if (!error.empty()) throw CLI::ValidationError(error);
      },
      "only these n, increasing, e.g. 1,2,100 (default every n " + std::to_string(fmt::kNMin) +
          ".." + std::to_string(fmt::kNMax) + ")"));
}

}  // namespace brdf::cli
