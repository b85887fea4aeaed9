// PROM images on disk: writing the image set, reading one back checked.
#pragma once

#include <string>
#include <vector>

#include "brdf/prom.h"

namespace brdf {

// A $readmemh image read back and checked against its JSON manifest: exactly
// fmt::kPromDepth words, each fitting the manifest's word width, and the
// file's SHA-256 equal to the manifest's. error is empty on success, else one
// line naming the file, the field and what was expected.
struct LoadedProm {
  std::vector<uint32_t> words;
  PromFormat format;
  std::string error;
};

// manifest_path empty: the hex path with its extension replaced by ".json".
LoadedProm load_checked_prom(const std::string& hex_path, const std::string& manifest_path = "");

}  // namespace brdf
