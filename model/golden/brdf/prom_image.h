// PROM images on disk: writing the image set, reading one back checked.
//
// One table (brdf::prom_table) in five files that tools read: a $readmemh hex
// image (Verilog, Verilator, Yosys), an Intel MIF (Quartus, srec_cat), a Xilinx
// COE (Vivado), a raw little-endian binary (what `srec_cat X.mif -mif -o X.bin
// -binary` makes of the MIF) and a JSON manifest that states the format and
// the SHA-256 of each image. Every file is a pure function of the format: no
// dates, no paths, so regenerating gives the same bytes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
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

enum class ImageFormat { kHex, kMif, kCoe, kBin, kJson };

// The name used on the command line and as the file extension: "hex" ...
const char* image_format_name(ImageFormat f);
std::optional<ImageFormat> parse_image_format(const std::string& name);
std::vector<ImageFormat> all_image_formats();

// One file per word, in address order. Preconditions of prom_table hold and
// words has fmt::kPromDepth entries.
std::string prom_hex(const std::vector<uint32_t>& words, const PromFormat& f);
std::string prom_mif(const std::vector<uint32_t>& words, const PromFormat& f);
std::string prom_coe(const std::vector<uint32_t>& words, const PromFormat& f);
std::string prom_bin(const std::vector<uint32_t>& words, const PromFormat& f);

struct ImageFile {
  ImageFormat format;
  std::string name;      // file name, no directory: basename + "." + format name
  std::string contents;  // bytes
};

// The JSON manifest of f, listing name, size and SHA-256 of each of images
// (the JSON entries among them are skipped).
std::string prom_manifest(const PromFormat& f, const std::vector<ImageFile>& images);

// The files of one image set, in the order of formats. The manifest, when
// requested, describes the other images requested with it.
// Precondition: check_prom_format(f) is empty.
std::vector<ImageFile> prom_image_set(const PromFormat& f, const std::string& basename,
                                      const std::vector<ImageFormat>& formats);

// rtl/brdf_format.vh: `define macros of the format.h constants the RTL uses.
std::string verilog_format_header();

// Lowercase hex SHA-256 of bytes.
std::string sha256_hex(const std::string& bytes);

// Writes every (path, contents) to a temporary file in the path's directory,
// then renames them all into place. On a failure before the renames, removes
// the temporaries and leaves existing files untouched. Empty on success, else
// one line naming the file and the cause.
std::string write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace brdf
