// The pow unit's tables on disk (docs/pow.md): per configuration of
// brdf/pow_unit.h a $readmemh image of each table, rom/pow/<id>_log2.hex and
// <id>_exp2.hex (one word a line, in segment order, (word bits + 3) / 4
// lowercase hex digits), and a JSON manifest <id>.json naming the RTL
// parameters, the fields of each word and the SHA-256 of each image; and
// rom/pow/configs.txt, the ids, one a line, which the build reads. Every
// file is a pure function of the configuration: regenerating gives the
// same bytes.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "brdf/pow_unit.h"

namespace brdf::pow {

// A file's bytes; nullopt (errno set) when it cannot be read.
std::optional<std::string> read_file(const std::string& path);
// A $readmemh image of word_bits-bit words, one a line, (word_bits + 3) / 4
// lowercase hex digits; and its parse, exactly depth words, or one line
// naming the file, the line and what was expected (per_line: what a line
// is, for the message).
std::string hex_image(const std::vector<uint64_t>& words, int word_bits);
std::string parse_hex_image(const std::string& path, const std::string& text, int word_bits,
                            size_t depth, const char* per_line, std::vector<uint64_t>& words);

// One table's image text.
std::string table_hex(const TableFields& tf, const std::vector<uint64_t>& words);

// (file name, contents) of the three files of cfg, the manifest last.
std::vector<std::pair<std::string, std::string>> pow_image_set(const PowConfig& cfg);
// The contents of configs.txt for these configurations.
std::string pow_config_index(const std::vector<PowConfig>& configs);

// The images of cfg in dir, read back and checked against their manifest
// <id>.json: it names cfg and its parameters, each image has exactly the
// table's depth of lines, each word fits the table's width, and each file's
// SHA-256 is the manifest's. error is empty on success, else one line
// naming the file and what was expected. The words are not compared with
// pow_tables(cfg): that is the caller's check (a fault planted on purpose
// must get through here).
struct LoadedPowTables {
  PowTables tables;
  std::string log2_path, exp2_path;
  std::string error;
};
LoadedPowTables load_checked_pow_tables(const PowConfig& cfg, const std::string& dir);

}  // namespace brdf::pow
