#include "brdf/cli.h"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <type_traits>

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

namespace {

// Why text is not a number of type T by the syntax of cli.h, or "".
template <typename T>
std::string number_syntax(const std::string& text) {
  if constexpr (std::is_floating_point_v<T>) {
    const std::string why = "expected a finite number, got '" + text + "'";
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return why;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    return *end == '\0' && errno == 0 && std::isfinite(v) ? "" : why;
  } else {
    using Limits = std::numeric_limits<T>;
    const bool ok = std::is_signed_v<T>
                        ? parse_signed(text, Limits::min(), Limits::max()).has_value()
                        : parse_unsigned(text, Limits::max()).has_value();
    if (ok) return {};
    return "expected a whole number " + std::to_string(Limits::min()) + ".." +
           std::to_string(Limits::max()) + ", got '" + text + "'";
  }
}

template <typename T>
CLI::Validator number_validator() {
  // No description: --help keeps CLI11's own UINT, INT, FLOAT.
  return CLI::Validator([](std::string& text) { return number_syntax<T>(text); }, "");
}

}  // namespace

template <typename T>
Option* App::add_option(const std::string& name, T& value, const std::string& help) {
  CLI::Option* o = app_->add_option(name, value, help);
  if constexpr (std::is_arithmetic_v<T>) o->check(number_validator<T>());
  return adopt(o);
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

App* App::exit_codes(const std::string& meaning) {
  app_->footer("Exit: " + meaning);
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

std::optional<int> whole_int(const std::string& text) {
  const std::optional<std::int64_t> n = parse_signed(text, INT32_MIN, INT32_MAX);
  if (!n) return std::nullopt;
  return static_cast<int>(*n);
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
  // Not App::add_option: threads_range() alone speaks for every bad spelling.
  return app.adopt(app.cli().add_option("--threads", threads, help))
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

std::optional<std::uint64_t> parse_unsigned(const std::string& text, std::uint64_t hi) {
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  std::uint64_t v = 0;
  for (const char c : text) {
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (v > (UINT64_MAX - digit) / 10) return std::nullopt;  // past 2^64 - 1
    v = v * 10 + digit;
  }
  if (v > hi) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_signed(const std::string& text, std::int64_t lo,
                                         std::int64_t hi) {
  const bool negative = !text.empty() && text[0] == '-';
  const std::optional<std::uint64_t> magnitude = parse_unsigned(negative ? text.substr(1) : text);
  if (!magnitude) return std::nullopt;
  const std::uint64_t limit = negative ? std::uint64_t{1} << 63 : (std::uint64_t{1} << 63) - 1;
  if (*magnitude > limit) return std::nullopt;
  const std::int64_t v =
      negative ? static_cast<std::int64_t>(0 - *magnitude) : static_cast<std::int64_t>(*magnitude);
  if (v < lo || v > hi) return std::nullopt;
  return v;
}

std::optional<std::pair<std::uint64_t, std::uint64_t>> parse_unsigned_pair(const std::string& text,
                                                                           char sep,
                                                                           std::uint64_t hi) {
  const size_t at = text.find(sep);
  if (at == std::string::npos) return std::nullopt;
  const auto a = parse_unsigned(text.substr(0, at), hi);
  const auto b = parse_unsigned(text.substr(at + 1), hi);
  if (!a || !b) return std::nullopt;
  return std::make_pair(*a, *b);
}

std::vector<int> parse_increasing_list(const std::string& text, int lo, int hi,
                                       const std::string& option, const std::string& what,
                                       std::string& error) {
  std::vector<int> values;
  // Every item between commas, the empty ones (as in "1,,2" or "1,") too.
  for (size_t start = 0;;) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma - start);
    const std::optional<int> v = whole_int(item);
    if (!v || *v < lo || *v > hi || (!values.empty() && *v <= values.back())) {
      error = option + ": expected increasing " + what + " in " + std::to_string(lo) + ".." +
              std::to_string(hi) + " separated by commas, got '" + item + "'";
      return {};
    }
    values.push_back(*v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

std::vector<int> parse_n_list(const std::string& text, std::string& error) {
  return parse_increasing_list(text, fmt::kNMin, fmt::kNMax, "--n-list", "n", error);
}

std::vector<int> every_n() {
  std::vector<int> ns;
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) ns.push_back(n);
  return ns;
}

Option* add_increasing_list(App& command, const std::string& name, std::vector<int>& values,
                            int lo, int hi, const std::string& what, const std::string& help) {
  return command.adopt(command.cli().add_option_function<std::string>(
      name,
      [&values, name, lo, hi, what](const std::string& text) {
        std::string error;
        values = parse_increasing_list(text, lo, hi, name, what, error);
        if (!error.empty()) throw CLI::ValidationError(error);
      },
      help));
}

Option* add_n_list(App& command, std::vector<int>& ns) {
  ns = every_n();
  return add_increasing_list(command, "--n-list", ns, fmt::kNMin, fmt::kNMax, "n",
                             "only these n, increasing, e.g. 1,2,100 (default every n " +
                                 std::to_string(fmt::kNMin) + ".." + std::to_string(fmt::kNMax) +
                                 ")");
}

}  // namespace brdf::cli
