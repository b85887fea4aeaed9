#include "brdf/prom_image.h"

#include "brdf/seg_unit.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "brdf/coeff.h"
#include "brdf/format.h"
#include "brdf/squarings.h"
#include "brdf/temp_files.h"

namespace brdf {
namespace {

using ordered_json = nlohmann::ordered_json;

int hex_digits(int bits) { return (bits + 3) / 4; }
int bytes_per_word(int bits) { return (bits + 7) / 8; }

// value in exactly `digits` lowercase hex digits (the low ones).
std::string hex_word(uint64_t value, int digits) {
  std::string out(static_cast<size_t>(digits), '0');
  for (int i = digits - 1; i >= 0; --i, value >>= 4) out[i] = "0123456789abcdef"[value & 0xf];
  return out;
}

// "hi:lo" of a field of `bits` bits from bit `lo`.
std::string bit_range(int lo, int bits) {
  return std::to_string(lo + bits - 1) + ":" + std::to_string(lo);
}

int word_bits_of(const PromFormat& f, int squarings) { return squarings_word_bits(squarings, f); }

std::string q_notation(const PromFormat& f) {
  return "UQ" + std::to_string(f.word_bits - f.frac_bits) + "." + std::to_string(f.frac_bits);
}

// One comment line shared by the MIF and the COE, so a reader of either knows
// what the words are without the manifest.
std::string describe(const PromFormat& f, int squarings) {
  const std::string n_min = std::to_string(fmt::kNMin);
  const std::string n_max = std::to_string(fmt::kNMax);
  if (squarings == 0)
    return "a(n) of formula (7), n = " + n_min + ".." + n_max + " at address n (address 0: a(" +
           n_min + "), above " + n_max + ": a(" + n_max + ")), " + q_notation(f) +
           ", rounded to nearest";
  return "block with " + std::to_string(squarings) + " squaring stages: word(n) = j << " +
         std::to_string(f.word_bits) + " | a, j and a fitted per n, n = " + n_min + ".." + n_max +
         " at address n (address 0: word(" + n_min + "), above " + n_max + ": word(" + n_max +
         ")); bits " + bit_range(f.word_bits, squarings_j_bits(squarings)) + " j, bits " +
         bit_range(0, f.word_bits) + " a " + q_notation(f) + ", rounded to nearest";
}

std::string errno_text() { return std::strerror(errno); }

// Reads a whole file; nullopt (errno set) when it cannot be opened or read.
std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return ss.str();
}

std::string printable(char c) {
  if (c >= 0x20 && c < 0x7f) return std::string("'") + c + "'";
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(c));
  return buf;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The manifest's integer field, or an error line.
std::optional<int> int_field(const ordered_json& j, const char* key, const std::string& path,
                             std::string& error) {
  const auto it = j.find(key);
  // In int's range: get<int>() would wrap 2^32 + 24 to 24.
  if (it == j.end() || !it->is_number_integer() ||
      (it->is_number_unsigned() ? it->get<uint64_t>() > INT_MAX
                                : it->get<int64_t>() < INT_MIN || it->get<int64_t>() > INT_MAX)) {
    error = path + ": field " + key + ": expected an integer";
    return std::nullopt;
  }
  return it->get<int>();
}

}  // namespace

namespace {

// Each format's name and writer, in the order of ImageFormat; the manifest
// has none (it needs the others' bytes first).
struct FormatEntry {
  ImageFormat format;
  const char* name;
  std::string (*write)(const std::vector<uint32_t>&, const PromFormat&, int);
};
const FormatEntry kFormats[] = {{ImageFormat::kHex, "hex", prom_hex},
                                {ImageFormat::kMif, "mif", prom_mif},
                                {ImageFormat::kCoe, "coe", prom_coe},
                                {ImageFormat::kBin, "bin", prom_bin},
                                {ImageFormat::kVerilog, "v", prom_verilog},
                                {ImageFormat::kJson, "json", nullptr}};

const FormatEntry& entry(ImageFormat f) {
  for (const FormatEntry& e : kFormats)
    if (e.format == f) return e;
  return kFormats[0];  // every ImageFormat is in the table
}

}  // namespace

const char* image_format_name(ImageFormat f) { return entry(f).name; }

std::vector<ImageFormat> all_image_formats() {
  std::vector<ImageFormat> all;
  for (const FormatEntry& e : kFormats) all.push_back(e.format);
  return all;
}

std::optional<ImageFormat> parse_image_format(const std::string& name) {
  for (ImageFormat f : all_image_formats())
    if (name == image_format_name(f)) return f;
  return std::nullopt;
}

std::string prom_hex(const std::vector<uint32_t>& words, const PromFormat& f, int squarings) {
  std::string out;
  for (uint32_t w : words) out += hex_word(w, hex_digits(word_bits_of(f, squarings))) + "\n";
  return out;
}

std::string prom_mif(const std::vector<uint32_t>& words, const PromFormat& f, int squarings) {
  std::string out = "-- " + describe(f, squarings) + "\n";
  out += "WIDTH=" + std::to_string(word_bits_of(f, squarings)) + ";\n";
  out += "DEPTH=" + std::to_string(words.size()) + ";\n\n";
  out += "ADDRESS_RADIX=HEX;\nDATA_RADIX=HEX;\n\nCONTENT BEGIN\n";
  for (size_t addr = 0; addr < words.size(); ++addr)
    out += "  " + hex_word(addr, hex_digits(fmt::kNBits)) + " : " +
           hex_word(words[addr], hex_digits(word_bits_of(f, squarings))) + ";\n";
  out += "END;\n";
  return out;
}

std::string prom_coe(const std::vector<uint32_t>& words, const PromFormat& f, int squarings) {
  std::string out = "; " + describe(f, squarings) + "\n";
  out += "memory_initialization_radix=16;\nmemory_initialization_vector=\n";
  const int digits = hex_digits(word_bits_of(f, squarings));
  for (size_t addr = 0; addr < words.size(); ++addr)
    out += hex_word(words[addr], digits) + (addr + 1 == words.size() ? ";\n" : ",\n");
  return out;
}

std::string prom_bin(const std::vector<uint32_t>& words, const PromFormat& f, int squarings) {
  std::string out;
  const int n = bytes_per_word(word_bits_of(f, squarings));
  for (uint32_t w : words)
    for (int b = 0; b < n; ++b) out += static_cast<char>((w >> (8 * b)) & 0xffu);
  return out;
}

std::string case_rom_verilog(const std::vector<uint64_t>& words, int addr_bits, int data_bits,
                             const std::string& header) {
  const std::string addr_w = std::to_string(addr_bits);
  const std::string data_w = std::to_string(data_bits);
  std::string out = header +
      "`default_nettype none\n"
      "\n"
      "// Named for its role, not its file: one name in every image set.\n"
      "/* verilator lint_off DECLFILENAME */\n"
      "module brdf_prom_case (\n"
      "  input  wire [" + std::to_string(addr_bits - 1) + ":0] addr_i,\n"
      "  output reg  [" + std::to_string(data_bits - 1) + ":0] data_o\n"
      ");\n"
      "\n"
      "  always @(*) begin\n"
      "    case (addr_i)\n";
  const int digits = hex_digits(data_bits);
  for (size_t addr = 0; addr < words.size(); ++addr)
    out += "      " + addr_w + "'h" + hex_word(addr, hex_digits(addr_bits)) + ": data_o = " + data_w +
           "'h" + hex_word(words[addr], digits) + ";\n";
  out +=
      "    endcase\n"
      "  end\n"
      "\n"
      "endmodule\n"
      "/* verilator lint_on DECLFILENAME */\n"
      "\n"
      "`default_nettype wire\n";
  return out;
}

std::string prom_verilog(const std::vector<uint32_t>& words, const PromFormat& f, int squarings) {
  const std::string header =
      "// Generated by brdf-promgen from model/golden/brdf/format.h: do not edit\n"
      "// (scripts/update-generated rewrites it).\n"
      "// " + describe(f, squarings) + "\n"
      "//\n"
      "// The PROM's words as a case statement, for flows that read no $readmemh\n"
      "// image (ASIC synthesis): brdf_block #(.Squarings(" + std::to_string(squarings) +
      "), .PromStyle(\"case\")) reads\n"
      "// them through brdf_prom's registered read. Every rom/a_coeffs*.v defines\n"
      "// this one module, for its own Squarings: compile exactly one.\n";
  return case_rom_verilog(std::vector<uint64_t>(words.begin(), words.end()), fmt::kNBits,
                          word_bits_of(f, squarings), header);
}

namespace {

ordered_json file_list(const std::vector<ImageFile>& images) {
  ordered_json files = ordered_json::object();
  for (const ImageFile& img : images) {
    if (img.format == ImageFormat::kJson) continue;
    files[image_format_name(img.format)] = {
        {"file", img.name}, {"bytes", img.contents.size()}, {"sha256", sha256_hex(img.contents)}};
  }
  return files;
}

// The address fields of a manifest: the PROM's depth, the range of n, and
// which word each address reads; `word` names the word ("a" for the paper's
// image), first is the word at address 0.
void add_address_fields(ordered_json& j, const std::string& word, uint32_t first) {
  const std::string n_min = std::to_string(fmt::kNMin);
  const std::string n_max = std::to_string(fmt::kNMax);
  j["depth"] = fmt::kPromDepth;
  j["address_bits"] = fmt::kNBits;
  j["n_min"] = fmt::kNMin;
  j["n_max"] = fmt::kNMax;
  j["address_map"] = {
      {"0", word + "(" + n_min + ") = " + std::to_string(first)},
      {n_min + ".." + n_max, word + "(n), n = address"},
      {std::to_string(fmt::kNMax + 1) + ".." + std::to_string(fmt::kPromDepth - 1),
       word + "(" + n_max + ")"},
      {"why", "RG1 addresses the PROM with the raw n: out-of-range n read the " + word +
                  " of the nearest valid n, so the datapath needs no clamp on n (range_err_o "
                  "flags them)"},
  };
}

// The paper's manifest (k = 0), unchanged since the first image set.
std::string paper_manifest(const PromFormat& f, const std::vector<ImageFile>& images) {
  const std::vector<uint32_t> words = prom_table(f);
  const double worst = prom_worst_quantization_error(f);

  ordered_json j;
  j["description"] =
      "PROM of the coefficient a(n) of the specular term a*t^2 + (1 - a)*t ~ t^n, "
      "t = cos(gamma)";
  j["generator"] = "brdf-promgen (model/tools/promgen.cpp) from model/golden/brdf/format.h";
  j["word_bits"] = f.word_bits;
  j["frac_bits"] = f.frac_bits;
  j["int_bits"] = f.word_bits - f.frac_bits;
  j["signed"] = false;
  j["q_notation"] = q_notation(f);
  add_address_fields(j, "a", words[0]);
  j["formula"] = "(7) a = ( cos^(n-1)(arctg(1/sqrt(n-1))) - 1 ) / ( cos(arctg(1/sqrt(n-1))) - 1 )";
  j["evaluation"] =
      "a = -expm1((n - 1) * ln t) * n * (1 + t), t = sqrt((n - 1) / n) = "
      "cos(arctg(1/sqrt(n-1))), ln t = log1p(-1/n) / 2: (7) with 1 - t = (1/n) / "
      "(1 + t), free of its cancellation; a(1) = 0 (the limit of 0/0), a(2) = 1 "
      "(brdf::a_of_n, model/golden/coeff.cpp)";
  j["rounding"] =
      "word = round(a * 2^" + std::to_string(f.frac_bits) + "), to nearest, ties away from zero";
  j["a_n_max"] = {{"n", fmt::kNMax}, {"a", a_of_n(fmt::kNMax)}, {"word", words[fmt::kNMax]}};
  j["worst_quantization_error"] = worst;
  j["worst_quantization_error_lsb"] = std::ldexp(worst, f.frac_bits);
  j["files"] = file_list(images);
  return j.dump(2) + "\n";
}

// The manifest of a k-stage image (k > 0): the paper's fields where they
// apply, word_bits the whole word, and where a and j sit in it.
std::string squarings_manifest(const PromFormat& f, const std::vector<ImageFile>& images,
                               const SquaringsPlan& plan, const std::vector<uint32_t>& words) {
  const int k = plan.k;
  const int j_bits = squarings_j_bits(k);

  ordered_json j;
  j["description"] =
      "PROM of the specular block with " + std::to_string(k) + " squaring stages: per n, j (0.." +
      std::to_string(k) +
      ") and a, the block computing "
      "clamp(a*t^2 + (1 - a)*t, 0, 1)^(2^j) ~ t^n, t = cos(gamma) (docs/accuracy.md)";
  j["generator"] = "brdf-promgen --squarings " + std::to_string(k) +
                   " (model/tools/promgen.cpp) from model/golden/brdf/format.h";
  j["squarings"] = k;
  j["word_bits"] = f.word_bits + j_bits;
  j["frac_bits"] = f.frac_bits;
  j["int_bits"] = f.word_bits - f.frac_bits;
  j["signed"] = false;
  j["q_notation"] = q_notation(f);
  j["fields"] = {
      {"a",
       {{"bits", bit_range(0, f.word_bits)},
        {"word_bits", f.word_bits},
        {"frac_bits", f.frac_bits},
        {"q_notation", q_notation(f)},
        {"meaning", "the coefficient a fitted for (n, j)"}}},
      {"j",
       {{"bits", bit_range(f.word_bits, j_bits)},
        {"word_bits", j_bits},
        {"range", "0.." + std::to_string(k)},
        {"meaning", "the squaring stages n uses: stage i squares when j >= i"}}},
  };
  add_address_fields(j, "word", words[0]);
  // The plan as ranges of n per j, and the largest a.
  ordered_json plan_j = ordered_json::object();
  int largest = fmt::kNMin;
  for (int n = fmt::kNMin; n <= fmt::kNMax;) {
    int m = n;
    while (m < fmt::kNMax && plan.per_n[m + 1].j == plan.per_n[n].j) ++m;
    plan_j[std::to_string(n) + ".." + std::to_string(m)] = plan.per_n[n].j;
    n = m + 1;
  }
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n)
    if (plan.per_n[n].a > plan.per_n[largest].a) largest = n;
  j["j_of_n"] = plan_j;
  j["fit"] =
      "per (n, j): the a >= 0 minimising the worst relative error of the double model "
      "where t^n >= 0.56; per n: the j of 0.." +
      std::to_string(k) +
      " with the smallest (ties: fewer stages) (brdf::plan_squarings, model/golden/squarings.cpp)";
  j["rounding"] =
      "a field = round(a * 2^" + std::to_string(f.frac_bits) + "), to nearest, ties away from zero";
  j["largest_a"] = {{"n", largest}, {"a", plan.per_n[largest].a}, {"word", words[largest]}};
  j["files"] = file_list(images);
  return j.dump(2) + "\n";
}

struct Table {
  std::vector<uint32_t> words;
  SquaringsPlan plan;  // k > 0 only
};

Table table_of(const PromFormat& f, int squarings) {
  Table t;
  if (squarings == 0) {
    t.words = prom_table(f);
    return t;
  }
  t.plan = plan_squarings(squarings, fit_all_squarings(squarings));
  t.words = prom_table_squarings(t.plan, f);
  return t;
}

std::string manifest_of(const PromFormat& f, const std::vector<ImageFile>& images, int squarings,
                        const Table& t) {
  return squarings == 0 ? paper_manifest(f, images)
                        : squarings_manifest(f, images, t.plan, t.words);
}

}  // namespace

std::string prom_manifest(const PromFormat& f, const std::vector<ImageFile>& images,
                          int squarings) {
  if (squarings == 0) return paper_manifest(f, images);
  return manifest_of(f, images, squarings, table_of(f, squarings));
}

std::string prom_basename(int squarings) {
  return squarings == 0 ? "a_coeffs" : "a_coeffs_k" + std::to_string(squarings);
}

std::vector<ImageFile> prom_image_set(const PromFormat& f, const std::string& basename,
                                      const std::vector<ImageFormat>& formats, int squarings) {
  const Table table = table_of(f, squarings);
  const std::vector<uint32_t>& words = table.words;
  std::vector<ImageFile> images;
  for (ImageFormat fm : formats) {
    ImageFile img{fm, basename + "." + image_format_name(fm), {}};
    if (const auto write = entry(fm).write) img.contents = write(words, f, squarings);
    images.push_back(std::move(img));
  }
  for (ImageFile& img : images)
    if (img.format == ImageFormat::kJson) img.contents = manifest_of(f, images, squarings, table);
  return images;
}

std::string verilog_format_header() {
  const std::pair<const char*, int> macros[] = {
      {"N_BITS", fmt::kNBits},        {"N_MIN", fmt::kNMin},       {"N_MAX", fmt::kNMax},
      {"COS_FRAC", fmt::kCosFrac},    {"COS_BITS", fmt::kCosBits}, {"A_WORD", fmt::kAWordDefault},
      {"A_FRAC", fmt::kAFracDefault}, {"OUT_BITS", fmt::kOutBits}, {"LATENCY", fmt::kLatency},
      {"LATENCY_PIPELINED", fmt::kLatencyPipelined},
      {"SQUARING_EDGES_PIPELINED", fmt::kSquaringStages[1]},
  };
  std::string out =
      "// Generated by `brdf-promgen --verilog-header` from model/golden/brdf/format.h:\n"
      "// do not edit; scripts/update-generated rewrites it and ctest checks it.\n"
      "`ifndef BRDF_FORMAT_VH\n"
      "`define BRDF_FORMAT_VH\n";
  for (const auto& [name, value] : macros)
    out += std::string("`define BRDF_") + name + " " + std::to_string(value) + "\n";
  // fmt::latency(K, P) for the RTL's parameters: one definition of the
  // block's latency for its users (the stream wrapper, the formal bench).
  std::string latency_of;
  for (int p = 0; p < fmt::kMaxPipeline; ++p)
    latency_of += "(P) == " + std::to_string(p) + " ? " + std::to_string(fmt::kQuadStages[p]) +
                  " + " + std::to_string(fmt::kSquaringStages[p]) + " * (K) : ";
  latency_of += std::to_string(fmt::kQuadStages[fmt::kMaxPipeline]) + " + " +
                std::to_string(fmt::kSquaringStages[fmt::kMaxPipeline]) + " * (K)";
  out += "`define BRDF_LATENCY_OF(K, P) (" + latency_of + ")\n";
  // The segmented quadratic (brdf/seg_unit.h, rtl/brdf_seg.v).
  const std::pair<const char*, int> seg_macros[] = {
      {"LATENCY", seg::kLatency},        {"SEGMENTS", seg::kSegments},
      {"SEG_BITS", seg::kSegBits},       {"BOUNDARY_SHIFT", seg::kBoundaryShift},
      {"S_BITS", seg::kSBits},           {"X_BITS", seg::kXBits},
      {"V_SHIFT", seg::kVShift},         {"V_BITS", seg::kVBits},
      {"EXACT_SETS", seg::kExactSets},   {"GROUP_BITS", seg::kGroupBits},
      {"SET_BITS", seg::kSetBits},       {"ADDR_BITS", seg::kAddrBits},
      {"C_BITS", seg::kCBits},           {"B_BITS", seg::kBBits},
      {"A_BITS", seg::kABits},           {"WORD", seg::kWordBits},
      {"Q_BITS", seg::kQBits},           {"B_SHIFT", seg::kBShift},
      {"P_BITS", seg::kPBits},           {"C_SHIFT", seg::kCShift},
      {"OUT_SHIFT", seg::kOutShift},
  };
  for (const auto& [name, value] : seg_macros)
    out += std::string("`define BRDF_SEG_") + name + " " + std::to_string(value) + "\n";
  for (int i = 1; i <= seg::kSegments; ++i)
    out += "`define BRDF_SEG_BOUNDARY_" + std::to_string(i) + " " +
           std::to_string(seg::kBoundaries[static_cast<size_t>(i)]) + "\n";
  out += "`endif\n";
  return out;
}

namespace {

// A hidden name in the target's directory, so the rename stays on one file
// system and half-written files never carry the final name.
std::string temporary_name(const std::string& path) {
  const size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + file + ".tmp" + std::to_string(::getpid());
}

std::string refuse_directory(const std::string& path) {
  // A rename fails onto a directory.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    return path + ": is a directory; expected a file name";
  return {};
}

}  // namespace

std::string check_writable(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) {
    if (path.empty()) continue;
    if (std::string why = refuse_directory(path); !why.empty()) return why;
    const std::string tmp = temporary_name(path);
    const temp_files::Tracked tracked(tmp);  // unlinked if the run is interrupted
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      const std::string why = errno_text();
      return path + ": cannot create temporary file " + tmp + ": " + why;
    }
    ::close(fd);
    ::unlink(tmp.c_str());
  }
  return {};
}

std::string write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> temps;
  auto remove_temps = [&temps](size_t from) {
    for (size_t i = from; i < temps.size(); ++i) {
      ::unlink(temps[i].c_str());
      temp_files::remove(temps[i]);
    }
  };
  // Every directory refused before any file is replaced, so that the set is
  // written whole or not at all.
  for (const auto& [path, contents] : files)
    if (std::string why = refuse_directory(path); !why.empty()) return why;
  for (const auto& [path, contents] : files) {
    const std::string tmp = temporary_name(path);
    temp_files::add(tmp);  // unlinked if the run is interrupted
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      const std::string why = errno_text();
      temp_files::remove(tmp);
      remove_temps(0);
      return path + ": cannot create temporary file " + tmp + ": " + why;
    }
    temps.push_back(tmp);
    size_t done = 0;
    while (done < contents.size()) {
      const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      done += static_cast<size_t>(n);
    }
    const std::string why = done < contents.size() ? errno_text() : "";
    if (::close(fd) != 0 || done < contents.size()) {
      const std::string cause = why.empty() ? errno_text() : why;
      remove_temps(0);
      return path + ": cannot write temporary file " + tmp + ": " + cause;
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temps[i].c_str(), files[i].first.c_str()) != 0) {
      const std::string why = errno_text();
      remove_temps(i);
      return files[i].first + ": cannot rename " + temps[i] + " into place: " + why;
    }
    temp_files::remove(temps[i]);
  }
  return {};
}

namespace {

// The manifest beside a hex image: its name with .json for the extension.
std::string manifest_beside(const std::string& hex_path) {
  const size_t slash = hex_path.rfind('/');
  const size_t dot = hex_path.rfind('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_ext ? hex_path.substr(0, dot) : hex_path) + ".json";
}

// The manifest as a JSON object; "" or what is wrong.
std::string read_manifest(const std::string& mpath, const std::string& hex_path, ordered_json& m) {
  const std::optional<std::string> mtext = read_file(mpath);
  if (!mtext)
    return mpath + ": cannot read (" + errno_text() + "); expected the JSON manifest of " +
           hex_path;
  try {
    m = ordered_json::parse(*mtext);
  } catch (const nlohmann::json::parse_error& e) {
    // A file cut short: the parser reads one byte past its end.
    if (e.byte > mtext->size())
      return mpath + ": line " +
             std::to_string(1 + std::count(mtext->begin(), mtext->end() - (mtext->empty() ? 0 : 1),
                                           '\n')) +
             ": not valid JSON: unexpected end of input (cut short)";
    return mpath + ": not valid JSON: " + e.what();
  } catch (const nlohmann::json::exception& e) {
    return mpath + ": not valid JSON: " + e.what();
  }
  if (!m.is_object()) return mpath + ": expected a JSON object";
  return "";
}

// The manifest's word_bits, frac_bits, depth and squarings into r.format
// and r.squarings; the whole word's width, or nullopt with r.error set.
std::optional<int> read_word_format(const ordered_json& m, const std::string& mpath,
                                    LoadedProm& r) {
  const std::optional<int> word_bits = int_field(m, "word_bits", mpath, r.error);
  if (!word_bits) return std::nullopt;
  const std::optional<int> frac_bits = int_field(m, "frac_bits", mpath, r.error);
  if (!frac_bits) return std::nullopt;
  const std::optional<int> depth = int_field(m, "depth", mpath, r.error);
  if (!depth) return std::nullopt;
  if (*depth != fmt::kPromDepth) {
    r.error = mpath + ": field depth: expected " + std::to_string(fmt::kPromDepth) + ", got " +
              std::to_string(*depth);
    return std::nullopt;
  }
  // "squarings" absent: the paper's image, word_bits all of a.
  int squarings = 0;
  if (m.contains("squarings")) {
    const std::optional<int> k = int_field(m, "squarings", mpath, r.error);
    if (!k) return std::nullopt;
    if (*k < 1 || *k > fmt::kMaxSquarings) {
      r.error = mpath + ": field squarings: expected 1.." + std::to_string(fmt::kMaxSquarings) +
                " (absent for none), got " + std::to_string(*k);
      return std::nullopt;
    }
    squarings = *k;
  }
  r.format = PromFormat{*word_bits - squarings_j_bits(squarings), *frac_bits};
  r.squarings = squarings;
  if (const std::string bad = check_squarings_format(squarings, r.format); !bad.empty()) {
    r.error = mpath + ": field " + bad;
    return std::nullopt;
  }
  return word_bits;
}

constexpr const char* kShaField = "files.hex.sha256";

// The image's SHA-256 as the manifest gives it; "" if it gives none.
std::string manifest_sha(const ordered_json& m) {
  if (m.contains("files") && m["files"].is_object() && m["files"].contains("hex") &&
      m["files"]["hex"].is_object() && m["files"]["hex"].contains("sha256") &&
      m["files"]["hex"]["sha256"].is_string())
    return m["files"]["hex"]["sha256"].get<std::string>();
  return "";
}

// One line of the image, a word of at most word_bits; "" or what is wrong
// (`where` names the file and the line).
std::string parse_word(const std::string& text, size_t pos, size_t end, int word_bits,
                       const std::string& where, const std::string& mpath, uint32_t& word) {
  const int max_digits = hex_digits(word_bits);
  if (end == pos) return where + "empty; expected a word in hex";
  uint64_t value = 0;
  for (size_t i = pos; i < end; ++i) {
    const int d = hex_value(text[i]);
    if (d < 0) return where + "expected only hex digits, got " + printable(text[i]);
    if (static_cast<int>(i - pos) >= max_digits)
      return where + "expected at most " + std::to_string(max_digits) + " hex digits (word_bits " +
             std::to_string(word_bits) + " in " + mpath + ")";
    value = value * 16 + static_cast<uint64_t>(d);
  }
  if (value >> word_bits != 0)
    return where + "word 0x" + text.substr(pos, end - pos) + " does not fit word_bits " +
           std::to_string(word_bits) + " of " + mpath;
  word = static_cast<uint32_t>(value);
  return "";
}

// Every word of the image, one a line, exactly the PROM's depth; "" or
// what is wrong.
std::string parse_words(const std::string& text, const std::string& hex_path,
                        const std::string& mpath, int word_bits, std::vector<uint32_t>& words) {
  size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++line;
    const std::string where = hex_path + ": line " + std::to_string(line) + ": ";
    if (line > fmt::kPromDepth)
      return where + "expected exactly " + std::to_string(fmt::kPromDepth) +
             " lines, one word per address";
    uint32_t word = 0;
    if (std::string bad = parse_word(text, pos, end, word_bits, where, mpath, word); !bad.empty())
      return bad;
    words.push_back(word);
    pos = end + 1;
  }
  if (line != fmt::kPromDepth)
    return hex_path + ": " + std::to_string(line) + " lines; expected exactly " +
           std::to_string(fmt::kPromDepth) + ", one word per address";
  return "";
}

}  // namespace

LoadedProm load_checked_prom(const std::string& hex_path, const std::string& manifest_path) {
  LoadedProm r;
  const std::string mpath = manifest_path.empty() ? manifest_beside(hex_path) : manifest_path;

  const std::optional<std::string> text = read_file(hex_path);
  if (!text) {
    r.error = hex_path + ": cannot read (" + errno_text() + "); expected a $readmemh PROM image";
    return r;
  }
  // The manifest before the words: it says how wide a word may be.
  ordered_json m;
  r.error = read_manifest(mpath, hex_path, m);
  if (!r.error.empty()) return r;
  const std::optional<int> word_bits = read_word_format(m, mpath, r);
  if (!word_bits) return r;
  const std::string want_sha = manifest_sha(m);
  if (want_sha.size() != 64) {
    r.error = mpath + ": field " + kShaField + ": expected the 64-digit SHA-256 of " + hex_path;
    return r;
  }

  r.error = parse_words(*text, hex_path, mpath, *word_bits, r.words);
  if (r.error.empty()) {
    const std::string got_sha = sha256_hex(*text);
    if (got_sha != want_sha)
      r.error = hex_path + ": SHA-256 " + got_sha + " differs from " + kShaField + " " + want_sha +
                " in " + mpath;
  }
  if (!r.error.empty()) r.words.clear();
  return r;
}

}  // namespace brdf
