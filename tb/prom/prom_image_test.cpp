// The PROM image set: the committed images are fresh and consistent with each
// other, brdf-promgen fails cleanly, and load_checked_prom is strict.
#include "brdf/prom_image.h"

#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "brdf/coeff.h"
#include "brdf/format.h"
#include "brdf/prom.h"

namespace fs = std::filesystem;
using brdf::ImageFormat;
using brdf::PromFormat;

namespace {

const std::string kRom = BRDF_ROM_DIR;
const std::string kRtl = BRDF_RTL_DIR;
const std::string kPromgen = BRDF_PROMGEN;
const std::string kSrecCat = BRDF_SREC_CAT;
const fs::path kTmp = BRDF_PROM_TMP;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
  REQUIRE(out.good());
}

// A fresh, empty directory of this test's own (ctest runs tests in parallel).
fs::path fresh_dir(const std::string& name) {
  const fs::path d = kTmp / name;
  std::error_code ec;
  fs::permissions(d, fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// File name -> contents, for "untouched" checks (no temporaries, no changes).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    files[e.path().filename().string()] = e.is_regular_file() ? slurp(e.path()) : "<dir>";
  return files;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Run {
  int status;
  std::string out, err;
};

// Runs a command; stdout and stderr are captured in `capture`, which must not
// be a directory under test.
Run run(const std::vector<std::string>& argv, const fs::path& capture) {
  std::string cmd;
  for (const std::string& a : argv) cmd += quote(a) + " ";
  cmd += ">" + quote((capture / "stdout").string()) + " 2>" + quote((capture / "stderr").string());
  const int raw = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(raw));
  return {WEXITSTATUS(raw), slurp(capture / "stdout"), slurp(capture / "stderr")};
}

Run promgen(std::vector<std::string> args, const fs::path& capture) {
  args.insert(args.begin(), kPromgen);
  return run(args, capture);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// Independent readers of each format, to prove the files agree.
std::vector<uint32_t> words_of_hex(const std::string& text) {
  std::vector<uint32_t> w;
  for (const std::string& l : lines_of(text)) w.push_back(std::stoul(l, nullptr, 16));
  return w;
}

std::vector<uint32_t> words_of_mif(const std::string& text) {
  std::vector<uint32_t> w;
  bool in_content = false;
  for (const std::string& l : lines_of(text)) {
    if (l == "CONTENT BEGIN") {
      in_content = true;
      continue;
    }
    if (l == "END;") break;
    if (!in_content) continue;
    const size_t colon = l.find(':');
    REQUIRE(std::stoul(l.substr(0, colon), nullptr, 16) == w.size());
    w.push_back(std::stoul(l.substr(colon + 1), nullptr, 16));
  }
  return w;
}

std::vector<uint32_t> words_of_coe(const std::string& text) {
  const std::vector<std::string> lines = lines_of(text);
  std::vector<uint32_t> w;
  auto it = std::find(lines.begin(), lines.end(), "memory_initialization_vector=");
  REQUIRE(it != lines.end());
  for (++it; it != lines.end(); ++it) {
    const char end = it->back();
    REQUIRE((end == ',' || end == ';'));
    w.push_back(std::stoul(it->substr(0, it->size() - 1), nullptr, 16));
    if (end == ';') break;
  }
  return w;
}

// The words of the case ROM: one "10'hAAA: data_o = W'hDDDD;" line per
// address, in address order, in module brdf_prom_case with W-bit data.
std::vector<uint32_t> words_of_verilog(const std::string& text, int word_bits) {
  REQUIRE(text.find("\nmodule brdf_prom_case (\n") != std::string::npos);
  REQUIRE(text.find("output reg  [" + std::to_string(word_bits - 1) + ":0] data_o") !=
          std::string::npos);
  const std::string data = ": data_o = " + std::to_string(word_bits) + "'h";
  std::vector<uint32_t> w;
  for (const std::string& l : lines_of(text)) {
    const size_t at = l.find(data);
    if (at == std::string::npos) continue;
    REQUIRE(l.substr(0, 10) == "      10'h");
    CHECK(std::stoul(l.substr(10, at - 10), nullptr, 16) == w.size());
    w.push_back(std::stoul(l.substr(at + data.size()), nullptr, 16));
  }
  return w;
}

std::vector<uint32_t> words_of_bin(const std::string& bytes, int word_bits) {
  const size_t n = static_cast<size_t>((word_bits + 7) / 8);
  REQUIRE(bytes.size() % n == 0);
  std::vector<uint32_t> w;
  for (size_t i = 0; i < bytes.size(); i += n) {
    uint32_t v = 0;
    for (size_t b = 0; b < n; ++b)
      v |= uint32_t{static_cast<unsigned char>(bytes[i + b])} << (8 * b);
    w.push_back(v);
  }
  return w;
}

const char* const kImageNames[] = {"a_coeffs.hex", "a_coeffs.mif", "a_coeffs.coe",
                                   "a_coeffs.bin", "a_coeffs.v",   "a_coeffs.json"};

// Checks that one image set in dir, of format f, is complete and agrees with
// prom_table(f) and with itself.
void check_consistent_set(const fs::path& dir, const PromFormat& f) {
  const std::vector<uint32_t> table = brdf::prom_table(f);
  REQUIRE(table.size() == static_cast<size_t>(brdf::fmt::kPromDepth));
  const std::string hex = slurp(dir / "a_coeffs.hex");
  const std::string mif = slurp(dir / "a_coeffs.mif");
  const std::string coe = slurp(dir / "a_coeffs.coe");
  const std::string bin = slurp(dir / "a_coeffs.bin");
  const std::string rom = slurp(dir / "a_coeffs.v");

  for (const std::string& l : lines_of(hex))
    REQUIRE(l.size() == static_cast<size_t>((f.word_bits + 3) / 4));
  CHECK(words_of_hex(hex) == table);
  CHECK(words_of_mif(mif) == table);
  CHECK(mif.find("WIDTH=" + std::to_string(f.word_bits) + ";\n") != std::string::npos);
  CHECK(mif.find("DEPTH=1024;\n") != std::string::npos);
  CHECK(words_of_coe(coe) == table);
  CHECK(bin.size() == 1024u * static_cast<size_t>((f.word_bits + 7) / 8));
  CHECK(words_of_bin(bin, f.word_bits) == table);
  CHECK(words_of_verilog(rom, f.word_bits) == table);

  const brdf::LoadedProm p = brdf::load_checked_prom((dir / "a_coeffs.hex").string());
  INFO(p.error);
  REQUIRE(p.error.empty());
  CHECK(p.words == table);
  CHECK(p.format.word_bits == f.word_bits);
  CHECK(p.format.frac_bits == f.frac_bits);

  const auto m = nlohmann::json::parse(slurp(dir / "a_coeffs.json"));
  CHECK(m["word_bits"] == f.word_bits);
  CHECK(m["frac_bits"] == f.frac_bits);
  CHECK(m["int_bits"] == f.word_bits - f.frac_bits);
  CHECK(m["signed"] == false);
  CHECK(m["q_notation"] ==
        "UQ" + std::to_string(f.word_bits - f.frac_bits) + "." + std::to_string(f.frac_bits));
  CHECK(m["depth"] == 1024);
  CHECK(m["n_min"] == 1);
  CHECK(m["n_max"] == 1000);
  CHECK(m["a_n_max"]["word"] == table[1000]);
  CHECK(m["worst_quantization_error"].get<double>() == brdf::prom_worst_quantization_error(f));
  REQUIRE(m["files"].size() == 5);
  for (const char* ext : {"hex", "mif", "coe", "bin", "v"}) {
    const auto& e = m["files"][ext];
    const std::string name = std::string("a_coeffs.") + ext;
    const std::string bytes = slurp(dir / name);
    CHECK(e["file"] == name);
    CHECK(e["bytes"] == bytes.size());
    CHECK(e["sha256"] == brdf::sha256_hex(bytes));
  }
}

}  // namespace

TEST_CASE("sha256_hex gives the FIPS 180-2 test vectors", "[prom]") {
  CHECK(brdf::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(brdf::sha256_hex("abc") ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // Two blocks, and padding that needs a block of its own.
  CHECK(brdf::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(brdf::sha256_hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("committed rom/ images and rtl/brdf_format.vh equal a fresh generation", "[prom]") {
  for (const brdf::ImageFile& img :
       brdf::prom_image_set(PromFormat{}, "a_coeffs", brdf::all_image_formats())) {
    INFO("rom/" << img.name << " is stale: run scripts/update-generated");
    CHECK(slurp(fs::path(kRom) / img.name) == img.contents);
  }
  INFO("rtl/brdf_format.vh is stale: run scripts/update-generated");
  CHECK(slurp(fs::path(kRtl) / "brdf_format.vh") == brdf::verilog_format_header());
}

TEST_CASE("rtl/brdf_format.vh holds the format.h constants", "[prom]") {
  const std::string vh = slurp(fs::path(kRtl) / "brdf_format.vh");
  const std::pair<const char*, int> expected[] = {
      {"N_BITS", 10}, {"N_MIN", 1},   {"N_MAX", 1000},  {"COS_FRAC", 16}, {"COS_BITS", 18},
      {"A_WORD", 24}, {"A_FRAC", 14}, {"OUT_BITS", 17}, {"LATENCY", 4}};
  for (const auto& [name, value] : expected) {
    INFO(name);
    CHECK(vh.find(std::string("`define BRDF_") + name + " " + std::to_string(value) + "\n") !=
          std::string::npos);
  }
}

TEST_CASE("committed rom/ set is consistent: formats agree, manifest hashes match", "[prom]") {
  check_consistent_set(kRom, PromFormat{});
}

TEST_CASE("committed image holds the known words", "[prom]") {
  const brdf::LoadedProm p = brdf::load_checked_prom(kRom + "/a_coeffs.hex");
  INFO(p.error);
  REQUIRE(p.error.empty());
  REQUIRE(p.words.size() == 1024);
  CHECK(p.format.word_bits == 24);
  CHECK(p.format.frac_bits == 14);
  CHECK(p.words[0] == 0);         // a(1), for n = 0
  CHECK(p.words[1] == 0);         // a(1) = 0, the limit of formula (7)
  CHECK(p.words[2] == 1u << 14);  // a(2) = 1 exactly
  // round(a * 2^14), ties away from zero; a(1000) * 2^14 = 12885009.50075.
  CHECK(p.words[1000] == static_cast<uint32_t>(std::round(brdf::a_of_n(1000) * 16384.0)));
  CHECK(p.words[1000] == 12885010u);
  for (int addr = 1001; addr < 1024; ++addr) {
    INFO("address " << addr);
    CHECK(p.words[addr] == p.words[1000]);
  }
  for (int n = 1; n <= 1000; ++n) {
    INFO("n = " << n);
    const double err = std::fabs(p.words[n] / 16384.0 - brdf::a_of_n(n));
    REQUIRE(err <= 0.5 / 16384.0);
  }
}

TEST_CASE("worst quantization error of the default format", "[prom]") {
  const double worst = brdf::prom_worst_quantization_error();
  CHECK(worst <= std::ldexp(0.5, -14));
  CHECK(worst > std::ldexp(0.49, -14));  // 1000 roundings come close to a tie
  const auto m = nlohmann::json::parse(slurp(kRom + "/a_coeffs.json"));
  CHECK(m["worst_quantization_error"].get<double>() == worst);
}

TEST_CASE("srec_cat turns the MIF into exactly the binary image", "[prom]") {
  INFO("srec_cat not found at configure time: install the Debian package srecord");
  REQUIRE(!kSrecCat.empty());
  const fs::path d = fresh_dir("srec");
  const PromFormat formats[] = {{}, {16, 6}, {13, 3}, {20, 10}, {31, 21}};
  for (const PromFormat& f : formats) {
    INFO("word_bits " << f.word_bits << ", frac_bits " << f.frac_bits);
    const std::vector<uint32_t> t = brdf::prom_table(f);
    spit(d / "x.mif", brdf::prom_mif(t, f));
    const Run r =
        run({kSrecCat, (d / "x.mif").string(), "-mif", "-o", (d / "x.bin").string(), "-binary"}, d);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(slurp(d / "x.bin") == brdf::prom_bin(t, f));
  }
}

TEST_CASE("other formats give a consistent set", "[prom]") {
  const PromFormat formats[] = {{16, 6}, {10, 0}, {13, 3}, {20, 10}, {25, 14}, {31, 21}};
  for (const PromFormat& f : formats) {
    const std::string tag = std::to_string(f.word_bits) + "_" + std::to_string(f.frac_bits);
    INFO("--word-bits " << f.word_bits << " --frac-bits " << f.frac_bits);
    const fs::path d = fresh_dir("format_" + tag);
    const fs::path cap = fresh_dir("format_" + tag + "_capture");
    const Run r = promgen({"--out-dir", d.string(), "--word-bits", std::to_string(f.word_bits),
                           "--frac-bits", std::to_string(f.frac_bits), "--quiet"},
                          cap);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out.empty());
    CHECK(r.err.empty());
    CHECK(snapshot(d).size() == 6);
    check_consistent_set(d, f);
  }
}

TEST_CASE("brdf-promgen writes each file once, prints one line each, is deterministic", "[prom]") {
  const fs::path a = fresh_dir("determinism_a");
  const fs::path b = fresh_dir("determinism_b");
  const fs::path cap = fresh_dir("determinism_capture");
  spit(a / "a_coeffs.hex", "old\n");  // replaced, not appended to
  const Run ra =
      promgen({"--out-dir", a.string(), "--verilog-header", (a / "fmt.vh").string()}, cap);
  REQUIRE(ra.status == 0);
  CHECK(ra.err.empty());
  const std::vector<std::string> out = lines_of(ra.out);
  REQUIRE(out.size() == 7);
  CHECK(out[0] == "wrote " + (a / "a_coeffs.hex").string() + " (7168 bytes)");
  CHECK(out[6].rfind("wrote " + (a / "fmt.vh").string() + " (", 0) == 0);
  const Run rb =
      promgen({"--out-dir", b.string(), "--verilog-header", (b / "fmt.vh").string()}, cap);
  REQUIRE(rb.status == 0);
  const auto sa = snapshot(a);
  CHECK(sa.size() == 7);  // no temporaries left
  CHECK(sa == snapshot(b));
  CHECK(sa.at("fmt.vh") == slurp(kRtl + "/brdf_format.vh"));
  for (const char* name : kImageNames) CHECK(sa.at(name) == slurp(kRom + "/" + name));
}

TEST_CASE("brdf-promgen --formats writes only the formats asked for", "[prom]") {
  const fs::path d = fresh_dir("subset");
  const fs::path cap = fresh_dir("subset_capture");
  const Run r =
      promgen({"--out-dir", d.string(), "--basename", "rom_a", "--formats", "hex,json"}, cap);
  REQUIRE(r.status == 0);
  const auto s = snapshot(d);
  REQUIRE(s.size() == 2);
  CHECK(s.at("rom_a.hex") == slurp(kRom + "/a_coeffs.hex"));
  const auto m = nlohmann::json::parse(s.at("rom_a.json"));
  REQUIRE(m["files"].size() == 1);
  CHECK(m["files"]["hex"]["file"] == "rom_a.hex");
  CHECK(brdf::load_checked_prom((d / "rom_a.hex").string()).error.empty());
}

TEST_CASE("brdf-promgen errors: exit 2, one line, output dir untouched", "[prom]") {
  const fs::path d = fresh_dir("errors");
  const fs::path cap = fresh_dir("errors_capture");
  spit(d / "a_coeffs.hex", "old hex\n");
  spit(d / "a_coeffs.json", "{}\n");
  spit(d / "plain_file", "x\n");
  const auto before = snapshot(d);

  // A directory no one may create files in: as root, permissions do not
  // stop writes, but sysfs refuses new files to root too.
  const fs::path ro = fresh_dir("errors_readonly");
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  const std::string unwritable = ::access(ro.c_str(), W_OK) == 0 ? "/sys" : ro.string();

  struct Case {
    std::vector<std::string> args;
    std::string mentions;
  };
  const std::string out = d.string();
  const Case cases[] = {
      {{"--out-dir", out, "--formats", "hex,xyz"}, "xyz"},
      {{"--out-dir", out, "--formats", "hex,hex"}, "twice"},
      {{"--out-dir", out, "--formats", ""}, "--formats"},
      {{"--out-dir", out, "--word-bits", "16"}, "a(1000)"},
      {{"--out-dir", out, "--word-bits", "23"}, "a(1000)"},
      {{"--out-dir", out, "--word-bits", "40"}, "--word-bits"},
      {{"--out-dir", out, "--word-bits", "abc"}, "--word-bits"},
      {{"--out-dir", out, "--frac-bits", "25"}, "--frac-bits"},
      {{"--out-dir", out, "--frac-bits", "-1"}, "--frac-bits"},
      {{"--out-dir", out, "--bogus"}, "--bogus"},
      {{"--out-dir", out, "--basename", "x/y"}, "--basename"},
      {{"--out-dir", out + "/missing"}, out + "/missing"},
      {{"--out-dir", out + "/plain_file"}, "plain_file"},
      {{"--out-dir", unwritable}, unwritable},
      // The images' temporaries exist before the header fails: removed again.
      {{"--out-dir", out, "--verilog-header", out + "/missing/brdf_format.vh"}, "missing"},
      {{"--out-dir", out, "--verilog-header", unwritable + "/brdf_format.vh"}, unwritable},
  };
  for (const Case& c : cases) {
    std::string shown;
    for (const std::string& a : c.args) shown += " " + a;
    INFO("brdf-promgen" << shown);
    const Run r = promgen(c.args, cap);
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(lines_of(r.err).size() == 1);
    CHECK(r.err.rfind("brdf-promgen: ", 0) == 0);
    CHECK(r.err.back() == '\n');
    CHECK(r.err.find(c.mentions) != std::string::npos);
    CHECK(snapshot(d) == before);
    CHECK(snapshot(ro).empty());
  }
  fs::permissions(ro, fs::perms::owner_all);
}

TEST_CASE("brdf-promgen --help", "[prom]") {
  const fs::path cap = fresh_dir("help_capture");
  const Run r = promgen({"--help"}, cap);
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  for (const char* opt : {"--out-dir", "--basename", "--word-bits", "--frac-bits", "--formats",
                          "--verilog-header", "--quiet"})
    CHECK(r.out.find(opt) != std::string::npos);
}

namespace {

// A copy of the committed image and its manifest in a fresh directory of
// the test's own, to break one way or another.
struct LoaderFiles {
  explicit LoaderFiles(const std::string& dir) : d(fresh_dir(dir)) {}

  const fs::path d;
  const std::string hex = (d / "a_coeffs.hex").string();
  const std::string json = (d / "a_coeffs.json").string();
  const std::string good_hex = slurp(kRom + "/a_coeffs.hex");
  const std::string good_json = slurp(kRom + "/a_coeffs.json");
  const std::vector<std::string> good_lines = lines_of(good_hex);

  void reset() const {
    spit(hex, good_hex);
    spit(json, good_json);
  }
  // The load fails with one line that starts with `file` and names each
  // of `mentions`, and no words.
  void expect_error(const std::string& file, const std::vector<std::string>& mentions) const {
    const brdf::LoadedProm p = brdf::load_checked_prom(hex);
    INFO("error: " << p.error);
    CHECK(p.words.empty());
    CHECK(p.error.rfind(file + ": ", 0) == 0);
    CHECK(p.error.find('\n') == std::string::npos);
    for (const std::string& m : mentions) CHECK(p.error.find(m) != std::string::npos);
  }
  // The committed image with line i (from 0) replaced.
  void spit_with_line(size_t i, const std::string& line) const {
    std::vector<std::string> l = good_lines;
    l[i] = line;
    spit(hex, join_lines(l));
  }
};

}  // namespace

TEST_CASE("load_checked_prom accepts a copy of the committed image", "[prom]") {
  const LoaderFiles t("loader");
  t.reset();
  const brdf::LoadedProm p = brdf::load_checked_prom(t.hex, t.json);
  INFO(p.error);
  CHECK(p.error.empty());
  CHECK(p.words == brdf::prom_table());
}

TEST_CASE("load_checked_prom rejects a hex file of the wrong shape, naming it", "[prom]") {
  const LoaderFiles t("loader_shape");
  SECTION("missing file") {
    t.reset();
    fs::remove(t.hex);
    t.expect_error(t.hex, {"cannot read"});
  }
  SECTION("short file: 1023 lines") {
    t.reset();
    std::vector<std::string> l = t.good_lines;
    l.pop_back();
    spit(t.hex, join_lines(l));
    t.expect_error(t.hex, {"1023 lines", "1024"});
  }
  SECTION("long file: 1025 lines") {
    t.reset();
    std::vector<std::string> l = t.good_lines;
    l.push_back(l.back());
    spit(t.hex, join_lines(l));
    t.expect_error(t.hex, {"line 1025", "1024"});
  }
  SECTION("empty line") {
    t.reset();
    t.spit_with_line(9, "");
    t.expect_error(t.hex, {"line 10", "empty"});
  }
}

TEST_CASE("load_checked_prom rejects bad words in a hex file, naming it", "[prom]") {
  const LoaderFiles t("loader_words");
  SECTION("a non-hex line") {
    t.reset();
    t.spit_with_line(16, "00g000");
    t.expect_error(t.hex, {"line 17", "hex digits", "'g'"});
  }
  SECTION("a word with too many digits") {
    t.reset();
    t.spit_with_line(4, "1000000");
    t.expect_error(t.hex, {"line 5", "at most 6 hex digits"});
  }
  SECTION("a word too wide for a width that is no multiple of 4") {
    const PromFormat f{22, 12};
    for (const brdf::ImageFile& img :
         brdf::prom_image_set(f, "a_coeffs", {ImageFormat::kHex, ImageFormat::kJson}))
      spit(t.d / img.name, img.contents);
    REQUIRE(brdf::load_checked_prom(t.hex).error.empty());
    std::vector<std::string> l = lines_of(slurp(t.hex));
    l[7] = "400000";  // 2^22
    spit(t.hex, join_lines(l));
    t.expect_error(t.hex, {"line 8", "does not fit word_bits 22"});
  }
  SECTION("a checksum mismatch") {
    t.reset();
    REQUIRE(t.good_lines[2] == "004000");
    t.spit_with_line(2, "004001");
    t.expect_error(t.hex, {"SHA-256", "files.hex.sha256", t.json});
  }
}

TEST_CASE("load_checked_prom rejects a bad manifest, naming it", "[prom]") {
  const LoaderFiles t("loader_manifest");
  SECTION("missing manifest") {
    t.reset();
    fs::remove(t.json);
    t.expect_error(t.json, {"cannot read", "manifest", t.hex});
  }
  SECTION("manifest that is not JSON") {
    t.reset();
    spit(t.json, "{ \"word_bits\": 24,\n \"frac_bits\": 14");
    t.expect_error(t.json, {": line 2: not valid JSON: unexpected end of input (cut short)"});
  }
  SECTION("manifest with a syntax error") {
    t.reset();
    spit(t.json, "{ \"word_bits\": 24 \"frac_bits\": 14 }");
    t.expect_error(t.json, {"not valid JSON", "line 1, column"});
  }
  SECTION("manifest without the hex file's checksum") {
    t.reset();
    auto m = nlohmann::ordered_json::parse(t.good_json);
    m["files"].erase("hex");
    spit(t.json, m.dump(2));
    t.expect_error(t.json, {"files.hex.sha256"});
  }
  SECTION("manifest with a word too narrow for a(1000)") {
    t.reset();
    auto m = nlohmann::ordered_json::parse(t.good_json);
    m["word_bits"] = 20;
    spit(t.json, m.dump(2));
    t.expect_error(t.json, {"word_bits", "a(1000)"});
  }
}
