// The segmented quadratic's PROM on disk (docs/seg.md): rom/seg/seg8.hex,
// its $readmemh image (one word a line, address order, 14 lowercase hex
// digits), seg8.v, the same words as the case ROM brdf_prom_case, and
// seg8.json, the manifest naming the formats, the fields of a word and the
// SHA-256 of each image. Every file is a pure function of brdf/seg_unit.h:
// regenerating gives the same bytes.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "brdf/seg_unit.h"

namespace brdf::seg {

// The configuration's id: the image files' stem and the sweep's row.
inline constexpr const char* kConfigId = "seg8";

// (file name, contents) of the three files, the manifest last.
std::vector<std::pair<std::string, std::string>> seg_image_set();

// The image in dir, read back and checked against its manifest: it names
// the configuration and its formats, the image has exactly kPromDepth lines,
// each word fits kWordBits, and the file's SHA-256 is the manifest's. error
// is empty on success, else one line naming the file and what was
// expected. The words are not compared with seg_table(): that is the
// caller's check (a fault planted on purpose must get through here).
struct LoadedSegTable {
  std::vector<uint64_t> words;
  std::string path;
  std::string error;
};
LoadedSegTable load_checked_seg_table(const std::string& dir);

}  // namespace brdf::seg
