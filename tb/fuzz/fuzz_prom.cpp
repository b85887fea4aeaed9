// libFuzzer target: the PROM image reader, brdf::load_checked_prom.
//
// Input: the JSON manifest, a line "%%", then the $readmemh image (without
// the line, the whole input is the image and the manifest a minimal one of
// the default format). "@SHA@" in the manifest becomes the SHA-256 of the
// image, so that inputs can reach the accepting path; a fuzzer would never
// guess a hash.
//
// load_checked_prom reads only from paths, so both parts go to files in a
// temporary directory each run (see docs/robustness.md for the text-based
// function that would avoid it).
//
// Checked: an error is one line naming one of the two files, and leaves no
// words; success gives exactly fmt::kPromDepth words that fit the manifest's
// word_bits, in a format check_prom_format accepts, from an image whose
// SHA-256 is the manifest's, and the manifest's integers are exactly the
// format's (not wrapped into range by a narrowing conversion).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "brdf/format.h"
#include "brdf/prom.h"
#include "brdf/prom_image.h"
#include "brdf/squarings.h"
#include "cli_run.h"

namespace {

const std::string& dir() {
  static const std::string* d = [] {
    auto* p = new std::string(brdf::fuzz::make_temp_dir("brdf-fuzz-prom-"));
    std::atexit([] { brdf::fuzz::remove_tree(dir()); });
    return p;
  }();
  return *d;
}

[[noreturn]] void fail(const char* what, const brdf::LoadedProm& p) {
  std::fprintf(stderr, "fuzz_prom: %s (error: '%s', %zu words)\n", what, p.error.c_str(),
               p.words.size());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string manifest =
      R"({"word_bits": 24, "frac_bits": 14, "depth": 1024, "files": {"hex": {"sha256": "@SHA@"}}})";
  std::string image = input;
  if (const size_t sep = input.find("\n%%\n"); sep != std::string::npos) {
    manifest = input.substr(0, sep);
    image = input.substr(sep + 4);
  }
  for (size_t at = manifest.find("@SHA@"); at != std::string::npos; at = manifest.find("@SHA@"))
    manifest.replace(at, 5, brdf::sha256_hex(image));

  const std::string hex_path = dir() + "/p.hex", json_path = dir() + "/p.json";
  brdf::fuzz::write_file(hex_path, image);
  brdf::fuzz::write_file(json_path, manifest);
  const brdf::LoadedProm p = brdf::load_checked_prom(hex_path);

  if (!p.error.empty()) {
    if (p.error.find('\n') != std::string::npos) fail("error of more than one line", p);
    if (p.error.rfind(hex_path + ": ", 0) != 0 && p.error.rfind(json_path + ": ", 0) != 0)
      fail("error not naming the file", p);
    if (!p.words.empty()) fail("words kept despite the error", p);
    return 0;
  }
  if (p.words.size() != static_cast<size_t>(brdf::fmt::kPromDepth)) fail("wrong word count", p);
  if (!brdf::check_prom_format(p.format).empty()) fail("accepted a bad format", p);
  // The whole word: a, and for squarings > 0 the count j above it.
  const int word_bits = brdf::squarings_word_bits(p.squarings, p.format);
  for (uint32_t w : p.words)
    if (word_bits < 32 && (w >> word_bits) != 0) fail("word too wide", p);
  if (manifest.find(brdf::sha256_hex(image)) == std::string::npos) fail("SHA-256 not checked", p);
  const nlohmann::json m = nlohmann::json::parse(manifest);
  if (m.at("word_bits") != word_bits || m.at("frac_bits") != p.format.frac_bits ||
      m.at("depth") != brdf::fmt::kPromDepth)
    fail("manifest integers differ from the format read", p);
  return 0;
}
