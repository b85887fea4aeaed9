#pragma once
// Splitting a command-line value such as --fault's MODEL:WHAT:ARG, and
// reading a field that names one of a few choices.
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace brdf::cli {

// The fields of text split at every sep: "a::b" gives "a", "", "b"; ""
// gives one empty field.
inline std::vector<std::string> split_fields(const std::string& text, char sep) {
  std::vector<std::string> fields;
  for (size_t start = 0;;) {
    const size_t at = text.find(sep, start);
    fields.push_back(text.substr(start, at - start));
    if (at == std::string::npos) return fields;
    start = at + 1;
  }
}

// The value that choices pairs with the name field, or nullopt.
template <typename T>
std::optional<T> choose(const std::string& field,
                        std::initializer_list<std::pair<const char*, T>> choices) {
  for (const auto& [name, value] : choices)
    if (field == name) return value;
  return std::nullopt;
}

}  // namespace brdf::cli
