// The parts of the segmented quadratic (rtl/brdf_seg.v and its modules) in
// the style of parts.h: SystemC datatypes of the RTL's widths, no
// part-selects, each eval() the part's combinational function written from
// its RTL file, each register loading every cycle. RG (brdf_seg_rg) holds n
// mapped to 1..1000 and 1 - c, with the block's saturation (Rg2::eval), 1 - c
// (brdf_one_minus: OneMinus::eval) and range flag (Rg1::range_error).
//
// A second implementation: the widths and the boundaries come from
// brdf/seg_unit.h's formats (its constants only), the words from the image
// (brdf/seg_image.h's loader); none of seg_unit.h's functions is called
// (ctest sc_model.independent_of_golden_arithmetic).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "brdf/format.h"
#include "brdf/seg_unit.h"
#include "brdf_sc/parts.h"
#include "brdf_sc/pipe_parts.h"

namespace brdf::sc {

namespace segf = brdf::seg;  // the formats

inline constexpr int kSegTopBits = segf::kXBits - segf::kBoundaryShift;  // x's top: 1/8 of u
// v's bits above x's low kBoundaryShift bits (every segment at most 2.0 wide).
inline constexpr int kSegVHighBits = segf::kVBits + segf::kVShift - segf::kBoundaryShift;
inline constexpr int kSegYBits = segf::kPBits - segf::kOutShift;  // P >> 30, signed

using SegS = sc_dt::sc_uint<segf::kSBits>;           // s mod 2^16, the multiplier's
using SegX = sc_dt::sc_uint<segf::kXBits>;           // x = n' s: UQ10.16
using SegTop = sc_dt::sc_uint<kSegTopBits>;          // x >> 13
using SegIndex = sc_dt::sc_uint<segf::kSegBits>;     // the segment, 0 .. 7
using SegSet = sc_dt::sc_uint<segf::kSetBits>;       // the set of n, 0 .. 95
using SegAddress = sc_dt::sc_uint<segf::kAddrBits>;  // set * 8 + segment
using SegV = sc_dt::sc_uint<segf::kVBits>;           // v = u - U_seg: UQ1.15
using SegVHigh = sc_dt::sc_uint<kSegVHighBits>;
using SegWord = sc_dt::sc_uint<segf::kWordBits>;            // A, Bm, C
using SegC = sc_dt::sc_uint<segf::kCBits>;                  // C: UQ1.18
using SegB = sc_dt::sc_uint<segf::kBBits>;                  // Bm: UQ1.18
using SegA = sc_dt::sc_uint<segf::kABits>;                  // A: UQ0.16
using SegQ = sc_dt::sc_uint<segf::kQBits>;                  // qm: UQ1.31
using SegQv = sc_dt::sc_uint<segf::kQBits + segf::kVBits>;  // qm v, exact
using SegP = sc_dt::sc_int<segf::kPBits>;                   // P: SQ3.46
using SegY = sc_dt::sc_int<kSegYBits>;                      // P >> 30

// RG's n' (brdf_seg_rg's n_d): n limited to 1 .. 1000.
struct SegMapN {
  static NCode eval(NCode n) {
    if (n < fmt::kNMin) return NCode(fmt::kNMin);
    if (n > fmt::kNMax) return NCode(fmt::kNMax);
    return n;
  }
};

// ADDR's multiplier: x = n' (s mod 2^16), exact in 26 bits.
struct SegMultiplier {
  static SegX eval(NCode n_map, C s) { return SegX(uint64_t{n_map} * uint64_t{SegS(s)}); }
};

// ADDR's segment compare: the count of boundaries 1 .. 7 that x's top bits
// reach, and that boundary (0 for segment 0), as the RTL's sum of compares
// and its case.
struct SegCompare {
  static SegTop boundary(int i) { return SegTop(segf::kBoundaries[static_cast<size_t>(i)]); }
  static SegIndex segment(SegTop top) {
    unsigned count = 0;
    for (int i = 1; i < segf::kSegments; ++i) count += top >= boundary(i) ? 1u : 0u;
    return SegIndex(count);
  }
  static SegTop start(SegIndex seg) {
    return seg == 0 ? SegTop(0) : boundary(static_cast<int>(seg));
  }
  static bool tail(SegTop top) { return top >= boundary(segf::kSegments); }
};

// ADDR's set map: n' below 64 itself, else 64 + 8 (e - 6) + the three bits
// below n's leading one e (6 .. 9), as the RTL's priority chain.
struct SegSetMap {
  static SegSet eval(NCode n_map) {
    const uint64_t n = n_map;
    for (int e = fmt::kNBits - 1; e >= 6; --e) {
      if (!bit_of(n, e)) continue;
      const uint64_t group = (n >> (e - segf::kGroupBits)) & ((1u << segf::kGroupBits) - 1);
      return SegSet(uint64_t{segf::kExactSets} + uint64_t(e - 6) * (1u << segf::kGroupBits) +
                    group);
    }
    return SegSet(n);
  }
};

// RG (brdf_seg_rg.v) and its registers n_q, s_q, range_err_q.
class SegRg : public sc_core::sc_module {
 public:
  explicit SegRg(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {}
  void comb(NCode n_in, CosCode cos) {
    n_d_ = SegMapN::eval(n_in);
    s_d_ = OneMinus::eval(Rg2::eval(cos));
    range_d_ = Rg1::range_error(n_in);
  }
  void tick() {
    n_q_ = n_d_;
    s_q_ = s_d_;
    range_q_ = range_d_;
  }
  void reset() {
    n_d_ = n_q_ = 0;
    s_d_ = s_q_ = C(fmt::kCosOne);  // 1 - c for c = 0, as the RTL's s_q resets
    range_d_ = range_q_ = false;
  }
  NCode n_q() const { return n_q_; }
  C s_q() const { return s_q_; }
  bool range_q() const { return range_q_; }

 private:
  NCode n_d_ = 0, n_q_ = 0;
  C s_d_ = 0, s_q_ = 0;
  bool range_d_ = false, range_q_ = false;
};

// What ADDR gives the PROM and the next stage, and its inner wires (traced).
struct SegAddressed {
  SegX x = 0;
  SegTop top = 0, start = 0, top_rel = 0;
  SegIndex seg = 0;
  SegSet set = 0;
  SegAddress address = 0;
  SegV v = 0;
  bool zero = false, one = false;
};

// ADDR (brdf_seg_addr.v): from RG's n' and s = 1 - c, combinational.
struct SegAddr {
  static SegAddressed eval(NCode n_map, C s) {
    SegAddressed a;
    a.x = SegMultiplier::eval(n_map, s);
    a.top = SegTop(a.x >> segf::kBoundaryShift);
    a.seg = SegCompare::segment(a.top);
    a.start = SegCompare::start(a.seg);
    a.top_rel = SegTop(a.top - a.start);
    a.set = SegSetMap::eval(n_map);
    a.address = SegAddress((uint64_t{a.set} << segf::kSegBits) | uint64_t{a.seg});
    // v = {top_rel's low bits, x's bits kBoundaryShift - 1 .. kVShift}.
    const uint64_t low = uint64_t{a.x} & ((uint64_t{1} << segf::kBoundaryShift) - 1);
    a.v = SegV((uint64_t{SegVHigh(a.top_rel)} << (segf::kBoundaryShift - segf::kVShift)) |
               (low >> segf::kVShift));
    a.zero = bit_of(s, fmt::kCosFrac) || SegCompare::tail(a.top);
    a.one = s == 0;
    return a;
  }
};

// The PROM with its read register (brdf_prom, AddrW 10, DataW 54): word <=
// PROM[address]. Takes the words of a checked image (load_checked_seg_table)
// and refuses a count other than kPromDepth or a word wider than kWordBits.
class SegProm : public RegisterPart<SegWord> {
 public:
  SegProm(const sc_core::sc_module_name& name, const std::vector<uint64_t>& words);
  SegWord eval(SegAddress address) const { return words_[address]; }
  void comb(SegAddress address) { set_next(eval(address)); }
  // The word's fields, C low, Bm above it, A on top.
  static SegC c_field(SegWord w) { return SegC(w); }
  static SegB bm_field(SegWord w) { return SegB(w >> segf::kCBits); }
  static SegA a_field(SegWord w) { return SegA(w >> (segf::kCBits + segf::kBBits)); }

 private:
  std::array<SegWord, segf::kPromDepth> words_{};
};

// MUL1 and its register qm_q3: (Bm << 13) - A v, modulo 2^32 as the RTL's.
class SegMul1 : public RegisterPart<SegQ> {
 public:
  using RegisterPart::RegisterPart;
  static SegQ eval(SegA a, SegB bm, SegV v) {
    const SegQ shifted = SegQ(uint64_t{bm} << segf::kBShift);
    const SegQ product = SegQ(uint64_t{a} * uint64_t{v});
    return SegQ(shifted - product);
  }
  void comb(SegA a, SegB bm, SegV v) { set_next(eval(a, bm, v)); }
};

// MUL2's wires (brdf_seg_mul2.v), traced.
struct SegMul2Wires {
  SegQv qv = 0;
  SegY y = 0;
  Spec spec = 0;
};

// MUL2 with the rounding and the clamp, and the output register spec_q:
// P = (C << 28) - qm v + 2^29, exact in 50 bits signed; y = P >> 30; one
// gives 1.0, zero or y < 0 gives 0, y above 1.0 gives 1.0.
class SegMul2 : public RegisterPart<Spec> {
 public:
  using RegisterPart::RegisterPart;
  static SegMul2Wires wires(SegQ qm, SegV v, SegC c0, bool zero, bool one) {
    SegMul2Wires w;
    w.qv = SegQv(uint64_t{qm} * uint64_t{v});
    const SegP base = SegP(int64_t(uint64_t{c0} << segf::kCShift));
    const SegP p =
        SegP(base - SegP(int64_t(uint64_t{w.qv})) + SegP(int64_t{1} << (segf::kOutShift - 1)));
    w.y = SegY(p >> segf::kOutShift);
    const Spec one_out = Spec(fmt::kOutOne);
    if (one)
      w.spec = one_out;
    else if (zero || w.y < 0)
      w.spec = 0;
    else if (w.y > static_cast<int64_t>(fmt::kOutOne))
      w.spec = one_out;
    else
      w.spec = Spec(w.y);
    return w;
  }
  static Spec eval(SegQ qm, SegV v, SegC c0, bool zero, bool one) {
    return wires(qm, v, c0, zero, one).spec;
  }
  void comb(SegQ qm, SegV v, SegC c0, bool zero, bool one) { set_next(eval(qm, v, c0, zero, one)); }
};

}  // namespace brdf::sc
