#pragma once
// The command line every tool shares: one parse that ends a bad command line
// with exit 2 and one line on stderr, and the options that several tools
// take (--threads, --n-list) with one syntax and one check.
//
//   --threads T   worker threads, 1..64
//   --n-list L    the n of a run: increasing n in 1..1000 separated by commas,
//                 no blanks and no empty items ("1,2,100,1000"); without the
//                 option every n 1..1000 (a tool's other lists of numbers,
//                 such as brdf-cost pnr --seeds, have the same syntax)
//
// Every number on a command line has one syntax, checked before CLI11
// converts it: decimal digits only (a leading '-' where the type is signed),
// no blank, no '+', nothing after the digits, and within the option's type;
// a double is a whole finite number as strtod reads it. CLI11 alone would
// wrap "-5" into an unsigned 18446744073709551611 and take " 5".
//
// App and Option are CLI11's, behind a thin layer with the same calls, so
// that CLI11 (header-only) is compiled once, in cli.cpp, and not in every
// tool: it cost each tool's main 6 to 10 s of compile.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
class Option;
class Validator;
}  // namespace CLI

namespace brdf::cli {

// A check of an option's value: CLI::Range or CLI::IsMember.
class Validator {
 public:
  explicit Validator(std::shared_ptr<const CLI::Validator> v) : v_(std::move(v)) {}
  const CLI::Validator& get() const { return *v_; }

 private:
  std::shared_ptr<const CLI::Validator> v_;
};
Validator Range(int lo, int hi);
Validator Range(double lo, double hi);
Validator IsMember(std::vector<std::string> names);

// One option or flag; its modifiers are CLI11's and chain as they do.
class Option {
 public:
  explicit Option(CLI::Option* o) : o_(o) {}
  Option* required();
  Option* capture_default_str();
  Option* check(const Validator& v);
  Option* excludes(Option* other);
  Option* each(const std::function<void(std::string)>& f);
  Option* delimiter(char separator);
  std::size_t count() const;

 private:
  CLI::Option* o_;
};

// A command line, or one of its subcommands.
class App {
 public:
  explicit App(const std::string& description = "", const std::string& name = "");
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  // T: std::string, int, unsigned, uint64_t, double or
  // std::vector<std::string> (cli.cpp instantiates these). A number's text
  // is checked by the syntax above: "--cycles: expected a whole number
  // 0..18446744073709551615, got '-5'".
  template <typename T>
  Option* add_option(const std::string& name, T& value, const std::string& help = "");
  Option* add_flag(const std::string& name, bool& value, const std::string& help = "");
  // A flag that calls f with how often it was given.
  Option* add_flag(const std::string& name, const std::function<void(std::int64_t)>& f,
                   const std::string& help = "");
  App* add_subcommand(const std::string& name, const std::string& help);
  App* require_subcommand(int count);
  // The exit statuses, printed by --help as its last line "Exit: <meaning>"
  // (every tool gives them; ctest checks each --help).
  App* exit_codes(const std::string& meaning);
  bool parsed() const;
  // CLI11 itself, for cli.cpp: an option added there is handed to adopt().
  CLI::App& cli() { return *app_; }
  Option* adopt(CLI::Option* o);

 private:
  explicit App(CLI::App* subcommand);
  std::unique_ptr<CLI::App> owned_;
  CLI::App* app_;
  std::vector<std::unique_ptr<Option>> options_;
  std::vector<std::unique_ptr<App>> subcommands_;
};

// Parses argc/argv into app. Returns the exit status when the run ends here
// (0 after printing the help asked for, 2 after "<tool>: <why>" on stderr),
// or nullopt to go on. CLI11_PARSE would exit 105, 109, ... instead.
std::optional<int> parse(App& app, int argc, const char* const* argv, const std::string& tool);

// Prints "<tool>: <what>" as one line on stderr (line breaks become blanks)
// and returns rc, for `return fail(...)`.
int fail(const std::string& tool, int rc, const std::string& what);

constexpr int kThreadsMax = 64;

// --threads into threads (its value the default), checked at parse time:
// "--threads: expected 1..64, got <value>".
Option* add_threads(App& app, unsigned& threads, const std::string& help);
Option* add_threads(App& app, int& threads, const std::string& help);

// Whole decimal numbers by the syntax above, for the options that a tool
// splits itself ("LO:HI", "WxH", "ADDR:BIT"): nullopt unless all of text is
// one number in [lo, hi].
std::optional<std::uint64_t> parse_unsigned(const std::string& text,
                                            std::uint64_t hi = UINT64_MAX);
std::optional<std::int64_t> parse_signed(const std::string& text, std::int64_t lo,
                                         std::int64_t hi);
// "A<sep>B" ("1:1000", "64x64"), each number by parse_unsigned up to hi.
std::optional<std::pair<std::uint64_t, std::uint64_t>> parse_unsigned_pair(
    const std::string& text, char sep, std::uint64_t hi = UINT64_MAX);

// An increasing list of whole numbers in lo..hi separated by commas, each by
// the syntax above, no blanks and no empty items; empty and error set to
// "<option>: expected increasing <what> in <lo>..<hi> separated by commas,
// got '<item>'" when text breaks it.
std::vector<int> parse_increasing_list(const std::string& text, int lo, int hi,
                                       const std::string& option, const std::string& what,
                                       std::string& error);

// The n of an --n-list value: parse_increasing_list over 1..1000, "n".
std::vector<int> parse_n_list(const std::string& text, std::string& error);

// Every n, kNMin..kNMax.
std::vector<int> every_n();

// The option name, a parse_increasing_list value, into values (which keep
// their default unless it is given); a value that breaks the syntax is a
// parse error.
Option* add_increasing_list(App& app, const std::string& name, std::vector<int>& values, int lo,
                            int hi, const std::string& what, const std::string& help);

// --n-list into ns, which holds every n unless the option is given.
Option* add_n_list(App& app, std::vector<int>& ns);

}  // namespace brdf::cli
