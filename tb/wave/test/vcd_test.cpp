// The VCD reader, writer and comparator on small hand-written files.
#include "vcd.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "compare.h"
#include "wave_io.h"

using namespace brdf::wave;

namespace {

// Two signals in two scopes, a clock of period 10: the shape of the
// project's waveforms.
const char* kSmall =
    "$date today $end\n"
    "$version a writer $end\n"
    "$timescale 1ps $end\n"
    "$scope module top $end\n"
    "$var wire 1 ! clk $end\n"
    "$scope module blk $end\n"
    "$var wire 4 \" data [3:0] $end\n"
    "$var reg 1 # flag $end\n"
    "$var wire 1 ! clk_i $end\n"
    "$upscope $end\n"
    "$upscope $end\n"
    "$enddefinitions $end\n"
    "$comment initial values $end\n"
    "$dumpvars\n"
    "1!\n"
    "b0 \"\n"
    "0#\n"
    "$end\n"
    "#5\n"
    "0!\n"
    "#10\n"
    "1!\n"
    "b101 \"\n"
    "#15\n"
    "0!\n"
    "1#\n"
    "#20\n"
    "1!\n"
    "bx1 \"\n"
    "#25\n"
    "0!\n";

Waveform parsed(const std::string& text) {
  ParseResult r = parse_vcd(text);
  INFO(r.error << " at line " << r.line);
  REQUIRE(r.ok());
  return r.wave;
}

ParseResult failed(const std::string& text) {
  ParseResult r = parse_vcd(text);
  REQUIRE_FALSE(r.ok());
  return r;
}

}  // namespace

TEST_CASE("names, widths, aliases and the timescale are read") {
  const Waveform w = parsed(kSmall);
  CHECK(w.timescale_fs == 1000);
  CHECK(w.date == "today");
  REQUIRE(w.vars.size() == 4);
  CHECK(w.vars[0].name == "top.clk");
  CHECK(w.vars[1].name == "top.blk.data");
  CHECK(w.vars[1].width == 4);
  CHECK(w.vars[2].name == "top.blk.flag");
  CHECK(w.vars[3].name == "top.blk.clk_i");
  CHECK(w.vars[3].signal == w.vars[0].signal);  // one code, two names
  CHECK(w.signals.size() == 3);
  CHECK(w.end_time == 25);
}

TEST_CASE("vector values follow the left-extension rule") {
  CHECK(shorten("0001") == "1");
  CHECK(shorten("0101") == "101");
  CHECK(shorten("xx01") == "x01");
  CHECK(shorten("zzzz") == "z");
  CHECK(shorten("1000") == "1000");
  CHECK(shorten("XZ") == "xz");
  CHECK(expand("1", 4) == "0001");
  CHECK(expand("x01", 5) == "xxx01");
  CHECK(expand("z", 3) == "zzz");
  CHECK(expand("0", 1) == "0");
  const Waveform w = parsed(kSmall);
  const Signal& data = w.signals[w.vars[1].signal];
  REQUIRE(data.changes.size() == 3);
  CHECK(expand(data.changes[1].value, 4) == "0101");
  CHECK(expand(data.changes[2].value, 4) == "xxx1");
}

TEST_CASE("a value wider than its signal may only drop leading zeros") {
  const std::string head = "$timescale 1ns $end $var wire 3 a v $end $enddefinitions $end\n#0\n";
  const Waveform w = parsed(head + "b0000101 a\n");
  CHECK(expand(w.signals[0].changes[0].value, 3) == "101");
  const ParseResult r = failed(head + "b1000 a\n");
  CHECK(r.line == 3);
  CHECK(r.error == "value of 4 bits for the 3-bit code 'a'");
}

TEST_CASE("the last of several changes at one time holds") {
  const Waveform w =
      parsed("$var wire 1 a v $end $enddefinitions $end\n#0\n0a\n1a\n#3\n0a\n#3\n1a\n");
  REQUIRE(w.signals[0].changes.size() == 2);
  CHECK(w.signals[0].changes[0].value == "1");
  CHECK(w.signals[0].changes[1].time == 3);
  CHECK(w.signals[0].changes[1].value == "1");
}

TEST_CASE("value_at gives the value after all changes up to a time") {
  const Waveform w = parsed(kSmall);
  const Signal& flag = w.signals[w.vars[2].signal];
  size_t cursor = 0;
  CHECK(*value_at(flag, 0, cursor) == "0");
  CHECK(*value_at(flag, 14, cursor) == "0");
  CHECK(*value_at(flag, 15, cursor) == "1");
  CHECK(*value_at(flag, 100, cursor) == "1");
  CHECK(*value_at(flag, 3, cursor) == "0");  // back in time: starts over
  const Waveform late = parsed("$var wire 1 a v $end $enddefinitions $end\n#7\n1a\n");
  cursor = 0;
  CHECK(value_at(late.signals[0], 6, cursor) == nullptr);
}

TEST_CASE("bit selects: a single bit stays in the name, a range does not") {
  const Waveform w = parsed(
      "$scope module m $end\n"
      "$var wire 1 a bus [3] $end\n"
      "$var wire 1 b bus[2] $end\n"
      "$var wire 8 c word[7:0] $end\n"
      "$var wire 8 d other [7:0] $end\n"
      "$upscope $end $enddefinitions $end\n");
  CHECK(w.vars[0].name == "m.bus[3]");
  CHECK(w.vars[1].name == "m.bus[2]");
  CHECK(w.vars[2].name == "m.word");
  CHECK(w.vars[3].name == "m.other");
}

TEST_CASE("timescales and times are parsed and printed") {
  CHECK(parse_timescale("1ps") == 1000);
  CHECK(parse_timescale("10 ns") == 10000000);
  CHECK(parse_timescale("100fs") == 100);
  CHECK(parse_timescale("1 s") == 1000000000000000);
  CHECK(parse_timescale("2ps") == 0);
  CHECK(parse_timescale("1 hour") == 0);
  CHECK(format_time_fs(370000000) == "370 ns");
  CHECK(format_time_fs(5000) == "5 ps");
  CHECK(format_time_fs(0) == "0 ps");
  CHECK(format_time_fs(1500) == "1500 fs");
}

TEST_CASE("malformed input is refused with its line") {
  struct Case {
    const char* text;
    size_t line;
    const char* error;
  };
  const Case cases[] = {
      {"", 0, "empty file"},
      {" \n\n", 0, "empty file"},
      {"$date x $end\n", 1, "ends before $enddefinitions (truncated?)"},
      {"hello\n", 1, "expected a $keyword in the header, got 'hello'"},
      {"\x89PNG\r\n", 1, "expected a $keyword in the header, got '\\x89PNG'"},
      {"$var wire 1 a\n", 1, "$var has no $end (truncated?)"},
      {"$var wire 0 a v $end\n", 1, "$var: width '0': expected 1..65536"},
      {"$var wire 99999999999 a v $end\n", 1, "$var: width '99999999999': expected 1..65536"},
      {"$var wire 1 a $end\n", 1, "$var: expected TYPE WIDTH CODE NAME [SELECT] $end"},
      {"$var wire 1 a v [x] $end\n", 1, "$var: expected TYPE WIDTH CODE NAME [SELECT] $end"},
      {"$var wire 1 a v $end\n$var wire 2 a w $end\n", 2,
       "$var w: code 'a' was declared with width 1, here 2"},
      {"$var wire 1 a v $end\n$var wire 1 b v $end\n", 2,
       "$var v: declared twice (first at line 1)"},
      {"$upscope $end\n", 1, "$upscope without $scope"},
      {"$scope module m $end $enddefinitions $end\n", 1,
       "$enddefinitions inside $scope m (no $upscope)"},
      {"$timescale 3 ps $end\n", 1,
       "$timescale: expected 1, 10 or 100 and s, ms, us, ns, ps or fs, got '3 ps'"},
      {"$var wire 1 a v $end $enddefinitions $end\n#5\n#4\n", 3, "time 4 goes back from 5"},
      {"$var wire 1 a v $end $enddefinitions $end\n#x\n", 2,
       "expected a time '#N' (N < 2^64), got '#x'"},
      {"$var wire 1 a v $end $enddefinitions $end\n#99999999999999999999\n", 2,
       "expected a time '#N' (N < 2^64), got '#99999999999999999999'"},
      {"$var wire 1 a v $end $enddefinitions $end\n1b\n", 2,
       "value change for undeclared identifier code 'b'"},
      {"$var wire 1 a v $end $enddefinitions $end\n1\n", 2, "value '1' without an identifier code"},
      {"$var wire 4 a v $end $enddefinitions $end\nb102 a\n", 2, "malformed value 'b102'"},
      {"$var wire 4 a v $end $enddefinitions $end\nb10\n", 2,
       "value 'b10' without an identifier code (truncated?)"},
      {"$var real 64 a v $end $enddefinitions $end\nr1.5x a\n", 2, "malformed value 'r1.5x'"},
      {"$var wire 1 a v $end $enddefinitions $end\n$dumpvars\n1a\n", 3,
       "ends inside a $dump section (truncated?)"},
      {"$var wire 1 a v $end $enddefinitions $end\n$end\n", 2, "$end without a section"},
      {"$var wire 1 a v $end $enddefinitions $end\n$scope module m $end\n", 2,
       "unexpected '$scope' among the value changes"},
      {"$var wire 1 a v $end $enddefinitions $end\n?a\n", 2,
       "expected a time, a value change or a $keyword, got '?a'"},
      {"$var wire 1 a v $end $enddefinitions $end\n#0\n1a", 3,
       "the last line ends without a newline (truncated?)"},
  };
  for (const Case& c : cases) {
    INFO("input: " << c.text);
    const ParseResult r = failed(c.text);
    CHECK(r.error == c.error);
    CHECK(r.line == c.line);
  }
}

TEST_CASE("a dot in a name is a scope, and a name with an empty part is refused") {
  // A dotted reference is written back as scopes, with the same name.
  const Waveform w = parsed(
      "$scope module top $end\n"
      "$var wire 4 ! su.b [3:0] $end\n"
      "$upscope $end $enddefinitions $end\n#0\nb1 !\n");
  CHECK(w.vars[0].name == "top.su.b");
  const Waveform back = parsed(write_vcd(w));
  REQUIRE(back.vars.size() == 1);
  CHECK(back.vars[0].name == "top.su.b");
  CHECK(write_vcd(back) == write_vcd(w));
  // No $scope can give an empty level back: refused, with the line.
  for (const char* ref : {"su.", ".su", "a..b", "."}) {
    INFO(ref);
    const ParseResult r = failed(std::string("$scope module top $end\n$var wire 1 ! ") + ref +
                                 " $end\n$upscope $end $enddefinitions $end\n");
    CHECK(r.line == 2);
    CHECK(r.error.find("empty part between dots") != std::string::npos);
  }
  const ParseResult r = failed("$scope module a.. $end\n$var wire 1 ! x $end\n");
  CHECK(r.line == 2);
}

TEST_CASE("the writer's output reads back the same, whatever the layout") {
  const Waveform w = parsed(kSmall);
  for (const bool reverse : {false, true}) {
    for (const bool minimal : {false, true}) {
      WriteOptions o;
      o.reverse_declarations = reverse;
      o.code_offset = reverse ? 500 : 0;
      o.minimal_values = minimal;
      const Waveform back = parsed(write_vcd(w, o));
      const CompareResult r = compare(w, back, {});
      INFO("reverse " << reverse << ", minimal " << minimal);
      CHECK(r.same());
      CHECK(r.compared == 4);
      CHECK(back.end_time == w.end_time);
      CHECK(back.timescale_fs == w.timescale_fs);
    }
  }
}

TEST_CASE("compare samples at rising edges and names the first difference") {
  const Waveform a = parsed(kSmall);
  std::string changed = kSmall;
  changed.replace(changed.find("b101 \""), 6, "b100 \"");
  const CompareResult r = compare(a, parsed(changed), {});
  CHECK(r.sampling == "at the rising edges of top.clk");
  CHECK(r.cycles == 3);  // edges at 0, 10 and 20
  REQUIRE(r.differences.size() == 1);
  const Difference& d = r.differences[0];
  CHECK(d.name == "top.blk.data");
  CHECK(d.cycle == 1);
  CHECK(d.time_a == 10);
  CHECK(d.expected == "0x5");
  CHECK(d.got == "0x4");
  CHECK(d.cycles_differ == 1);  // cycle 2 has bx1 in both
  CHECK_FALSE(r.same());
}

TEST_CASE("compare by period, and its errors") {
  const Waveform a = parsed(kSmall);
  CompareOptions o;
  o.period = "10";
  CompareResult r = compare(a, a, o);
  CHECK(r.same());
  CHECK(r.cycles == 3);
  o.period = "10ps";
  CHECK(compare(a, a, o).cycles == 3);
  o.period = "5ps";
  CHECK(compare(a, a, o).cycles == 6);
  o.period = "1500fs";
  r = compare(a, a, o);
  CHECK(r.error == "--period 1500fs: not a whole number of the file's time units (1 ps)");
  CHECK(r.error_file == 1);
  o.period = "1";
  const Waveform far = parsed(
      "$timescale 1ps $end $var wire 1 a clk $end $enddefinitions $end\n#0\n1a\n"
      "#9999999999999\n0a\n");
  r = compare(far, far, o);
  CHECK(r.error == "--period 1 gives more than 2^30 cycles");
}

TEST_CASE("compare reports signals in one file only, unless told to ignore them") {
  const Waveform a = parsed(kSmall);
  std::string renamed = kSmall;
  renamed.replace(renamed.find("flag"), 4, "flog");
  const Waveform b = parsed(renamed);
  CompareResult r = compare(a, b, {});
  REQUIRE(r.differences.size() == 2);
  CHECK(r.differences[0].name == "top.blk.flag");
  CHECK(r.differences[0].note == "only in A");
  CHECK(r.differences[1].name == "top.blk.flog");
  CHECK(r.differences[1].note == "only in B");
  CompareOptions o;
  o.ignore_missing = true;
  r = compare(a, b, o);
  CHECK(r.same());
  CHECK(r.compared == 3);
  CHECK(r.only_a.size() == 1);
}

TEST_CASE("compare maps scopes and finds the clock below them") {
  const Waveform a = parsed(kSmall);
  std::string moved = kSmall;
  moved.replace(moved.find("module top"), 10, "module sys");
  CompareOptions o;
  o.scope_a = "top.blk";
  o.scope_b = "sys.blk";
  const CompareResult r = compare(a, parsed(moved), o);
  CHECK(r.same());
  CHECK(r.compared == 3);
  CHECK(r.sampling == "at the rising edges of clk_i");
  o.scope_b = "nowhere";
  const CompareResult bad = compare(a, a, o);
  CHECK(bad.error == "no signals under scope 'nowhere'");
  CHECK(bad.error_file == 2);
}

TEST_CASE("compare reads the RTL's generate blocks under the SystemC model's names") {
  // kSmall's blk as the second stage of a loop g_st, flag in a conditional
  // block inside it: st2.data and st2.flag, as in a file that names them so.
  std::string rtl = kSmall;
  rtl.replace(rtl.find("module blk"), 10, "module g_st[2]");
  rtl.replace(rtl.find("$var reg 1 # flag $end"), 22,
              "$scope module g_first $end\n$var reg 1 # flag $end\n$upscope $end");
  std::string sc = kSmall;
  sc.replace(sc.find("module blk"), 10, "module st2");
  const CompareResult r = compare(parsed(rtl), parsed(sc), {});
  CHECK(r.same());
  CHECK(r.compared == 4);
  // Names are reported in that form; a signal's own name, a block without
  // the g_ prefix or with a non-numeric index keep theirs.
  std::string other = kSmall;
  other.replace(other.find("module blk"), 10, "module g_st[x]");
  other.replace(other.find("flag"), 4, "g_flag");
  const CompareResult d = compare(parsed(rtl), parsed(other), {});
  REQUIRE(d.differences.size() == 6);
  CHECK(d.only_a == std::vector<std::string>{"top.st2.clk_i", "top.st2.data", "top.st2.flag"});
  CHECK(d.only_b ==
        std::vector<std::string>{"top.g_st[x].clk_i", "top.g_st[x].data", "top.g_st[x].g_flag"});
}

TEST_CASE("compare keeps the names of signals that the generate blocks would merge") {
  // blk.flag beside a block g_pipe holding a flag of its own (both read as
  // blk.flag, one always 1): each is matched by the name it has, whichever
  // is declared first.
  auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  const std::string block = "$scope module g_pipe $end\n$var reg 1 $ flag $end\n$upscope $end\n";
  const std::string flag = "$var reg 1 # flag $end\n";
  std::string rtl = replaced(kSmall, "0#\n$end", "0#\n1$\n$end");
  const std::string after = replaced(rtl, "$upscope $end\n$upscope", block + "$upscope $end\n$upscope");
  const std::string before = replaced(rtl, flag, block + flag);
  const CompareResult r = compare(parsed(after), parsed(before), {});
  CHECK(r.same());
  CHECK(r.compared == 5);
  // Against a file without the block, the block's flag alone is missing.
  const CompareResult d = compare(parsed(after), parsed(kSmall), {});
  CHECK(d.only_a == std::vector<std::string>{"top.blk.g_pipe.flag"});
  CHECK(d.differences.size() == 1);
}

TEST_CASE("compare refuses files without a clock, and differing widths differ") {
  const Waveform a = parsed("$var wire 1 a v $end $enddefinitions $end\n#0\n1a\n");
  const CompareResult r = compare(a, a, {});
  CHECK(r.error == "no 1-bit signal named clk or clk_i; give --clock or --period");
  const Waveform x =
      parsed("$var wire 1 ! clk $end $var wire 3 a v $end $enddefinitions $end\n#0\n1!\nb1 a\n");
  const Waveform y =
      parsed("$var wire 1 ! clk $end $var wire 4 a v $end $enddefinitions $end\n#0\n1!\nb1 a\n");
  const CompareResult w = compare(x, y, {});
  REQUIRE(w.differences.size() == 1);
  CHECK(w.differences[0].note == "width 3 in A, 4 in B");
}

TEST_CASE("values print as bits, hex or in full") {
  const std::string one = "1", xs = "x1", r = "r2.5", wide = "1";
  CHECK(display_value(nullptr, 4) == "none");
  CHECK(display_value(&one, 1) == "1");
  CHECK(display_value(&one, 17) == "0x00001");
  CHECK(display_value(&xs, 4) == "bxxx1");
  CHECK(display_value(&r, 64) == "2.5");
  CHECK(display_value(&wide, 70) == "b" + std::string(69, '0') + "1");
}

TEST_CASE("FST block structure is checked before fst2vcd sees it") {
  CHECK(check_fst_blocks(std::string("\x00\x00\x00\x00\x00\x00\x00\x00\x09Z", 10)) == "");
  CHECK(check_fst_blocks("hello") == "not an FST file (block type 104 at byte 0)");
  CHECK(check_fst_blocks(std::string("\x00\x00\x00\x00\x00\x00\x00\x00\x10Z", 10)) ==
        "truncated FST file (block at byte 0 claims 16 bytes, 9 left)");
  CHECK(check_fst_blocks(std::string("\x00\x00\x00", 3)) ==
        "truncated FST file (block header at byte 0 is cut short)");
}

TEST_CASE("the format of a waveform comes from the flag or the name") {
  std::string why;
  CHECK(format_for("a.vcd", "", why) == Format::kVcd);
  CHECK(format_for("a.fst", "", why) == Format::kFst);
  CHECK(format_for("a.fst", "vcd", why) == Format::kVcd);
  CHECK_FALSE(format_for("a.wave", "", why));
  CHECK(why ==
        "a.wave: unknown waveform type; expected a name ending in .vcd or .fst, or "
        "--trace-format");
}

// A writer cut short by a full disk closes its file without a word: finish()
// reads each file back and refuses a cut one, leaving the old file as it was.
TEST_CASE("a waveform cut short is not put in place") {
  char dir_template[] = "/tmp/brdf-wave-test.XXXXXX";
  REQUIRE(mkdtemp(dir_template) != nullptr);
  const std::string dir = dir_template;
  auto write = [](const std::string& path, const std::string& bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    REQUIRE(f != nullptr);
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  };
  auto read = [](const std::string& path) {
    std::string text;
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
      for (int c; (c = std::fgetc(f)) != EOF;) text += static_cast<char>(c);
      std::fclose(f);
    }
    return text;
  };
  const std::string whole = "$date x $end\n$enddefinitions $end\n#0\n";
  const std::string fst_block("\x00\x00\x00\x00\x00\x00\x00\x00\x09Z", 10);
  struct Case {
    Format native;
    std::string written;
    bool accepted;
  };
  for (const Case& c :
       {Case{Format::kVcd, whole, true}, Case{Format::kVcd, "$", false},
        Case{Format::kVcd, whole.substr(0, 20), false}, Case{Format::kVcd, "", false},
        Case{Format::kFst, fst_block, true}, Case{Format::kFst, fst_block.substr(0, 5), false}}) {
    const std::string path = dir + "/w" + extension(c.native);
    write(path, "old");
    std::string error;
    {
      TraceOutput out(path, c.native, c.native);
      write(out.writer_path(), c.written);
      error = out.finish();
    }
    INFO(error);
    CHECK(error.empty() == c.accepted);
    CHECK(read(path) == (c.accepted ? c.written : "old"));
    if (!c.accepted) CHECK(error.find("failed (disk full?)") != std::string::npos);
    std::remove(path.c_str());
  }
  CHECK(rmdir(dir.c_str()) == 0);  // no temporary left
}
