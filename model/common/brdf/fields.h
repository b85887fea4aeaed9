#pragma once
// Splitting a command-line value such as --fault's MODEL:WHAT:ARG.
#include <string>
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

}  // namespace brdf::cli
