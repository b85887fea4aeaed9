#pragma once
// The command line every tool shares: one parse that ends a bad command line
// with exit 2 and one line on stderr, and the options that several tools
// take (--threads, --n-list) with one syntax and one check.
//
//   --threads T   worker threads, 1..64
//   --n-list L    the n of a run: increasing n in 1..1000 separated by commas,
//                 no blanks and no empty items ("1,2,100,1000"); without the
//                 option every n 1..1000
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace brdf::cli {

// Parses argc/argv into app. Returns the exit status when the run ends here
// (0 after printing the help asked for, 2 after "<tool>: <why>" on stderr),
// or nullopt to go on. CLI11_PARSE would exit 105, 109, ... instead.
std::optional<int> parse(CLI::App& app, int argc, const char* const* argv, const std::string& tool);

// Prints "<tool>: <what>" as one line on stderr (line breaks become blanks)
// and returns rc, for `return fail(...)`.
int fail(const std::string& tool, int rc, const std::string& what);

constexpr int kThreadsMax = 64;

// --threads into threads (its value the default), checked at parse time:
// "--threads: expected 1..64, got <value>".
CLI::Option* add_threads(CLI::App& app, unsigned& threads, const std::string& help);
CLI::Option* add_threads(CLI::App& app, int& threads, const std::string& help);

// The same words in another order: the tools' tests pin both.
enum class NListWording {
  kRangeFirst,  // "--n-list: expected n in 1..1000, increasing, ..."
  kOrderFirst,  // "--n-list: expected increasing n in 1..1000 ..."
};

// The n of an --n-list value; empty and error set to "--n-list: expected
// ..., got '<item>'" when text breaks the syntax above.
std::vector<int> parse_n_list(const std::string& text, std::string& error,
                              NListWording wording = NListWording::kOrderFirst);

// Every n, kNMin..kNMax.
std::vector<int> every_n();

// --n-list into ns, which holds every n unless the option is given; a value
// that breaks the syntax is a parse error.
CLI::Option* add_n_list(CLI::App& app, std::vector<int>& ns,
                        NListWording wording = NListWording::kOrderFirst);

}  // namespace brdf::cli
