#include "brdf_sc/brdf_seg.h"

#include <stdexcept>

#include "brdf_sc/tracer.h"

namespace brdf::sc {

// The RTL's registers and the wires of its parts as plain variables that
// sc_trace reads at the end of each time step.
struct BrdfSeg::Traced {
  SegStageValues q{};
  // ADDR (addr.*) and what it drives.
  uint32_t x = 0, top = 0, seg = 0, k_seg = 0, top_rel = 0, v_hi = 0;
  uint32_t set_id = 0, addr_d = 0, v_d = 0;
  bool zero_d = false, one_d = false;
  uint64_t data_d = 0;
  // MUL1.
  uint32_t coef_c = 0, coef_bm = 0, coef_a = 0, qm_d = 0;
  // MUL2 (mul2.*).
  uint64_t qv = 0;
  uint32_t y = 0, spec_d = 0;
};

SegProm::SegProm(const sc_core::sc_module_name& name, const std::vector<uint64_t>& words)
    : RegisterPart(name) {
  if (words.size() != words_.size())
    throw std::invalid_argument("segmented PROM image: expected " + std::to_string(words_.size()) +
                                " words, got " + std::to_string(words.size()));
  for (size_t i = 0; i < words_.size(); ++i) {
    if ((words[i] >> segf::kWordBits) != 0)
      throw std::invalid_argument("segmented PROM image: word " + std::to_string(i) +
                                  " does not fit " + std::to_string(segf::kWordBits) + " bits");
    words_[i] = words[i];
  }
}

namespace {
const std::vector<uint64_t>& checked_words(const seg::LoadedSegTable& image) {
  if (!image.error.empty()) throw std::invalid_argument(image.error);
  return image.words;
}
}  // namespace

BrdfSeg::BrdfSeg(const sc_core::sc_module_name& name, const seg::LoadedSegTable& image)
    : sc_core::sc_module(name),
      rg_("rg"),
      prom_("prom", checked_words(image)),
      mul1_("mul1"),
      mul2_("mul2"),
      valid_("valid"),
      range_("range"),
      v_("v"),
      zero_("zero"),
      one_("one"),
      c0_("c0") {
  SC_METHOD(step);
  sensitive << clk.pos() << rst_n.neg();
  dont_initialize();
}

BrdfSeg::BrdfSeg(const sc_core::sc_module_name& name, const std::string& dir)
    : BrdfSeg(name, seg::load_checked_seg_table(dir)) {}

BrdfSeg::~BrdfSeg() = default;

void BrdfSeg::step() {
  if (!rst_n.read()) {
    reset();
    write_outputs();
    if (traced_) update_traced();
    return;
  }
  // Every comb() reads only register outputs; tick_all() then loads all.
  // Edge 1: RG.
  rg_.comb(n.read(), CosCode(cos.read()));
  valid_.comb(in_valid.read());
  // Edge 2: ADDR and the PROM read.
  const SegAddressed ad = SegAddr::eval(rg_.n_q(), rg_.s_q());
  prom_.comb(ad.address);
  v_.comb(ad.v);
  zero_.comb(ad.zero);
  one_.comb(ad.one);
  range_.comb(rg_.range_q());
  // Edge 3: MUL1; C beside it.
  const SegWord word = prom_.q();
  mul1_.comb(SegProm::a_field(word), SegProm::bm_field(word), v_.q(0));
  c0_.comb(SegProm::c_field(word));
  // Edge 4: MUL2 and the clamp.
  mul2_.comb(mul1_.q(), v_.q(1), c0_.out(), zero_.q(1), one_.q(1));
  tick_all();
  write_outputs();
  if (traced_) update_traced();
}

void BrdfSeg::tick_all() {
  rg_.tick();
  valid_.tick();
  prom_.tick();
  v_.tick();
  zero_.tick();
  one_.tick();
  range_.tick();
  mul1_.tick();
  c0_.tick();
  mul2_.tick();
}

void BrdfSeg::reset() {
  rg_.reset();
  valid_.reset();
  prom_.reset();
  v_.reset();
  zero_.reset();
  one_.reset();
  range_.reset();
  mul1_.reset();
  c0_.reset();
  mul2_.reset();
}

void BrdfSeg::write_outputs() {
  out_valid.write(valid_.out());
  spec.write(mul2_.q());
  range_err.write(range_.out());
}

BrdfSeg::Result BrdfSeg::evaluate(uint32_t n_code, uint32_t cos_bits) const {
  const NCode n_in = n_code;
  const SegAddressed ad =
      SegAddr::eval(SegMapN::eval(n_in), OneMinus::eval(Rg2::eval(CosCode(cos_bits))));
  const SegWord word = prom_.eval(ad.address);
  const SegQ qm = SegMul1::eval(SegProm::a_field(word), SegProm::bm_field(word), ad.v);
  const Spec y = SegMul2::eval(qm, ad.v, SegProm::c_field(word), ad.zero, ad.one);
  return {static_cast<uint32_t>(y), Rg1::range_error(n_in)};
}

SegStageValues BrdfSeg::stages() const {
  SegStageValues s{};
  s.n_q = static_cast<uint32_t>(rg_.n_q());
  s.range_err_q1 = rg_.range_q();
  s.s_q = static_cast<uint32_t>(rg_.s_q());
  s.valid_q1 = valid_.q(0);
  s.data_q = prom_.q().to_uint64();
  s.v_q2 = static_cast<uint32_t>(v_.q(0));
  s.zero_q2 = zero_.q(0);
  s.one_q2 = one_.q(0);
  s.valid_q2 = valid_.q(1);
  s.range_err_q2 = range_.q(0);
  s.qm_q3 = static_cast<uint32_t>(mul1_.q());
  s.v_q3 = static_cast<uint32_t>(v_.q(1));
  s.c0_q3 = static_cast<uint32_t>(c0_.out());
  s.zero_q3 = zero_.q(1);
  s.one_q3 = one_.q(1);
  s.valid_q3 = valid_.q(2);
  s.range_err_q3 = range_.q(1);
  s.spec_q = static_cast<uint32_t>(mul2_.q());
  s.valid_q4 = valid_.q(3);
  s.range_err_q4 = range_.q(2);
  return s;
}

void BrdfSeg::update_traced() {
  Traced& t = *traced_;
  t.q = stages();
  const SegAddressed ad = SegAddr::eval(rg_.n_q(), rg_.s_q());
  t.x = static_cast<uint32_t>(ad.x);
  t.top = static_cast<uint32_t>(ad.top);
  t.seg = static_cast<uint32_t>(ad.seg);
  t.k_seg = static_cast<uint32_t>(ad.start);
  t.top_rel = static_cast<uint32_t>(ad.top_rel);
  t.v_hi = static_cast<uint32_t>(SegVHigh(ad.top_rel));
  t.set_id = static_cast<uint32_t>(ad.set);
  t.addr_d = static_cast<uint32_t>(ad.address);
  t.v_d = static_cast<uint32_t>(ad.v);
  t.zero_d = ad.zero;
  t.one_d = ad.one;
  t.data_d = prom_.eval(ad.address).to_uint64();
  const SegWord word = prom_.q();
  t.coef_c = static_cast<uint32_t>(SegProm::c_field(word));
  t.coef_bm = static_cast<uint32_t>(SegProm::bm_field(word));
  t.coef_a = static_cast<uint32_t>(SegProm::a_field(word));
  t.qm_d = static_cast<uint32_t>(
      SegMul1::eval(SegProm::a_field(word), SegProm::bm_field(word), v_.q(0)));
  const SegMul2Wires w = SegMul2::wires(mul1_.q(), v_.q(1), c0_.out(), zero_.q(1), one_.q(1));
  t.qv = w.qv.to_uint64();
  t.y = static_cast<uint32_t>(static_cast<uint64_t>(w.y.to_int64()) &
                              ((uint64_t{1} << kSegYBits) - 1));
  t.spec_d = static_cast<uint32_t>(w.spec);
}

void BrdfSeg::trace(sc_core::sc_trace_file* tf, const std::string& scope) {
  if (!traced_) traced_ = std::make_unique<Traced>();
  update_traced();
  const Traced& t = *traced_;
  const std::string s = scope + ".";
  for (const std::string& where : {s, s + "rg.", s + "prom."}) {
    sc_core::sc_trace(tf, clk, where + "clk_i");
    sc_core::sc_trace(tf, rst_n, where + "rst_ni");
  }
  sc_core::sc_trace(tf, in_valid, s + "in_valid_i");
  for (const std::string& name : {s + "n_i", s + "rg.n_i"}) sc_core::sc_trace(tf, n, name);
  for (const std::string& name : {s + "cos_i", s + "rg.cos_i"}) sc_core::sc_trace(tf, cos, name);
  sc_core::sc_trace(tf, out_valid, s + "out_valid_o");
  sc_core::sc_trace(tf, spec, s + "spec_o");
  sc_core::sc_trace(tf, range_err, s + "range_err_o");

  const Tracer tr(tf, s);
  const SegStageValues& q = t.q;
  // Edge 1: RG.
  tr.u32(q.n_q, fmt::kNBits, {"n_q", "rg.n_o", "rg.n_q", "addr.n_i"});
  tr.flag(q.range_err_q1, {"range_err_q1", "rg.range_err_o", "rg.range_err_q"});
  tr.u32(q.s_q, fmt::kRg2Bits, {"s_q", "rg.s_o", "rg.s_q", "addr.s_i"});
  tr.flag(q.valid_q1, {"valid_q1"});
  // Edge 2: ADDR and the PROM read.
  tr.u32(t.x, segf::kXBits, {"addr.x"});
  tr.u32(t.top, kSegTopBits, {"addr.top"});
  tr.u32(t.seg, segf::kSegBits, {"addr.seg"});
  tr.u32(t.k_seg, kSegTopBits, {"addr.k_seg"});
  tr.u32(t.top_rel, kSegTopBits, {"addr.top_rel"});
  tr.u32(t.v_hi, kSegVHighBits, {"addr.v_hi"});
  tr.u32(t.set_id, segf::kSetBits, {"addr.set_id"});
  tr.u32(t.addr_d, segf::kAddrBits, {"addr_d", "addr.addr_o", "prom.addr_i"});
  tr.u32(t.v_d, segf::kVBits, {"v_d", "addr.v_o"});
  tr.flag(t.zero_d, {"zero_d", "addr.zero_o"});
  tr.flag(t.one_d, {"one_d", "addr.one_o"});
  tr.u64(t.data_d, segf::kWordBits, {"prom.data_d"});
  tr.u64(q.data_q, segf::kWordBits, {"word_q", "prom.data_q", "prom.data_o"});
  tr.u32(q.v_q2, segf::kVBits, {"v_q2"});
  tr.flag(q.zero_q2, {"zero_q2"});
  tr.flag(q.one_q2, {"one_q2"});
  tr.flag(q.valid_q2, {"valid_q2"});
  tr.flag(q.range_err_q2, {"range_err_q2"});
  // Edge 3: MUL1.
  tr.u32(t.coef_c, segf::kCBits, {"coef_c"});
  tr.u32(t.coef_bm, segf::kBBits, {"coef_bm"});
  tr.u32(t.coef_a, segf::kABits, {"coef_a"});
  tr.u32(t.qm_d, segf::kQBits, {"qm_d"});
  tr.u32(q.qm_q3, segf::kQBits, {"qm_q3", "mul2.qm_i"});
  tr.u32(q.v_q3, segf::kVBits, {"v_q3", "mul2.v_i"});
  tr.u32(q.c0_q3, segf::kCBits, {"c0_q3", "mul2.c0_i"});
  tr.flag(q.zero_q3, {"zero_q3", "mul2.zero_i"});
  tr.flag(q.one_q3, {"one_q3", "mul2.one_i"});
  tr.flag(q.valid_q3, {"valid_q3"});
  tr.flag(q.range_err_q3, {"range_err_q3"});
  // Edge 4: MUL2, the rounding and the clamp.
  tr.u64(t.qv, segf::kQBits + segf::kVBits, {"mul2.qv"});
  tr.u32(t.y, kSegYBits, {"mul2.y"});
  tr.u32(t.spec_d, fmt::kOutBits, {"spec_d", "mul2.spec_o"});
  tr.u32(q.spec_q, fmt::kOutBits, {"spec_q"});
  tr.flag(q.valid_q4, {"valid_q4"});
  tr.flag(q.range_err_q4, {"range_err_q4"});
}

}  // namespace brdf::sc
