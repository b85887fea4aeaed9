// PROM images on disk: writing the image set, reading one back checked.
//
// One table (brdf::prom_table) in six files that tools read: a $readmemh hex
// image (Verilog, Verilator, Yosys), an Intel MIF (Quartus, srec_cat), a Xilinx
// COE (Vivado), a raw little-endian binary (what `srec_cat X.mif -mif -o X.bin
// -binary` makes of the MIF), a synthesizable Verilog ROM (module
// brdf_prom_case, for flows that read no image) and a JSON manifest that
// states the format and the SHA-256 of each image. Every file is a pure function of the format: no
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
//
// The image of a block with k squaring stages (docs/accuracy.md) says so in
// its manifest's "squarings" field (absent: 0, the paper's image); its
// word_bits is then the whole word, j included. format is always the a
// field's: bits [format.word_bits - 1 : 0] of each word.
struct LoadedProm {
  std::vector<uint32_t> words;
  PromFormat format;
  int squarings = 0;
  std::string error;
};

// manifest_path empty: the hex path with its extension replaced by ".json".
LoadedProm load_checked_prom(const std::string& hex_path, const std::string& manifest_path = "");

enum class ImageFormat { kHex, kMif, kCoe, kBin, kVerilog, kJson };

// The name used on the command line and as the file extension: "hex" ...
const char* image_format_name(ImageFormat f);
std::optional<ImageFormat> parse_image_format(const std::string& name);
std::vector<ImageFormat> all_image_formats();

// One file per word, in address order. Preconditions of prom_table hold and
// words has fmt::kPromDepth entries. f is the a field's format; with
// squarings k > 0 each word also holds j above a (squarings_word_bits(k, f)
// bits in all).
std::string prom_hex(const std::vector<uint32_t>& words, const PromFormat& f, int squarings = 0);
std::string prom_mif(const std::vector<uint32_t>& words, const PromFormat& f, int squarings = 0);
std::string prom_coe(const std::vector<uint32_t>& words, const PromFormat& f, int squarings = 0);
std::string prom_bin(const std::vector<uint32_t>& words, const PromFormat& f, int squarings = 0);
// module brdf_prom_case (addr_i, data_o): data_o = words[addr_i], a case
// statement with every address; brdf_prom's Style "case" instantiates it.
std::string prom_verilog(const std::vector<uint32_t>& words, const PromFormat& f,
                         int squarings = 0);
// The same module for any table: 2^addr_bits words (fewer: the rest
// undefined), data_bits wide, after the header (comment lines, each ending
// in a newline).
std::string case_rom_verilog(const std::vector<uint64_t>& words, int addr_bits, int data_bits,
                             const std::string& header);

struct ImageFile {
  ImageFormat format;
  std::string name;      // file name, no directory: basename + "." + format name
  std::string contents;  // bytes
};

// The JSON manifest of f, listing name, size and SHA-256 of each of images
// (the JSON entries among them are skipped). squarings = 0 gives the paper's
// manifest; k > 0 adds the fields "squarings" and "fields" (where a and j sit
// in the word) and the plan of j per n.
std::string prom_manifest(const PromFormat& f, const std::vector<ImageFile>& images,
                          int squarings = 0);

// The files of one image set, in the order of formats: prom_table(f) for
// squarings = 0, prom_table_squarings(k, f) otherwise. The manifest, when
// requested, describes the other images requested with it.
// Precondition: check_squarings_format(squarings, f) is empty.
std::vector<ImageFile> prom_image_set(const PromFormat& f, const std::string& basename,
                                      const std::vector<ImageFormat>& formats, int squarings = 0);

// The committed image set of a k-stage block: "a_coeffs" for k = 0 (the
// paper's), "a_coeffs_k1" .. "a_coeffs_k3".
std::string prom_basename(int squarings);

// rtl/brdf_format.vh: `define macros of the format.h constants the RTL uses.
std::string verilog_format_header();

// Lowercase hex SHA-256 of bytes.
std::string sha256_hex(const std::string& bytes);

// Writes every (path, contents) to a temporary file in the path's directory,
// then renames them all into place. On a failure before the renames, removes
// the temporaries and leaves existing files untouched. Empty on success, else
// one line naming the file and the cause.
std::string write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

// What write_files_atomically would refuse before its renames, checked now:
// for each path, that it is no directory and that its temporary can be
// created (it is removed again). A tool calls it before a long run, so
// that an unwritable output is refused before the work, not after it, with
// the same line. Empty paths are skipped.
std::string check_writable(const std::vector<std::string>& paths);

}  // namespace brdf
