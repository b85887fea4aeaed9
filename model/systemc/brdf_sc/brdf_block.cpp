#include "brdf_sc/brdf_block.h"

#include <stdexcept>
#include <vector>

namespace brdf::sc {

Prom::Prom(const sc_core::sc_module_name& name, const LoadedProm& image)
    : RegisterPart(name), squarings_(image.squarings) {
  if (!image.error.empty()) throw std::invalid_argument(image.error);
  if (image.format.word_bits != kAWordBits || image.format.frac_bits != kAFracBits)
    throw std::invalid_argument(
        "PROM image: a in " + std::to_string(image.format.word_bits) + " bits with " +
        std::to_string(image.format.frac_bits) + " fraction bits; expected " +
        std::to_string(kAWordBits) + " with " + std::to_string(kAFracBits) +
        " (the SystemC model's widths)");
  if (image.words.size() != words_.size())
    throw std::invalid_argument("PROM image: expected " + std::to_string(words_.size()) +
                                " words, got " + std::to_string(image.words.size()));
  if (image.squarings < 0 || image.squarings > fmt::kMaxSquarings)
    throw std::invalid_argument("PROM image: squarings " + std::to_string(image.squarings) +
                                "; expected 0.." + std::to_string(fmt::kMaxSquarings));
  // The whole word: a, and j above it for a block with squarings.
  const int bits = kAWordBits + fmt::squarings_j_bits(image.squarings);
  for (size_t i = 0; i < words_.size(); ++i) {
    if ((uint64_t{image.words[i]} >> bits) != 0)
      throw std::invalid_argument("PROM image: word " + std::to_string(i) + " does not fit " +
                                  std::to_string(bits) + " bits");
    words_[i] = image.words[i];
  }
}

BrdfBlock::BrdfBlock(const sc_core::sc_module_name& name, const LoadedProm& image)
    : sc_core::sc_module(name),
      rg1_("rg1"),
      rg2_("rg2"),
      prom_("prom", image),
      mul1_("mul1"),
      add1_("add1"),
      mul2_("mul2"),
      add2_("add2"),
      clamp_("clamp"),
      squarings_(image.squarings),
      valid_("valid"),
      range_("range"),
      rg2_copy_("rg2_copy"),
      j_("j") {
  for (int i = 1; i <= squarings_; ++i)
    sq_.push_back(std::make_unique<Squarer>(("sq" + std::to_string(i)).c_str(), i));
  SC_METHOD(step);
  sensitive << clk.pos() << rst_n.neg();
  dont_initialize();
}

BrdfBlock::BrdfBlock(const sc_core::sc_module_name& name, const std::string& hex_path,
                     const std::string& manifest_path)
    : BrdfBlock(name, load_checked_prom(hex_path, manifest_path)) {}

void BrdfBlock::step() {
  if (!rst_n.read()) {
    reset();
    write_outputs();
    if (traced_) update_traced();
    return;
  }
  // Every comb() reads only register outputs (the _q of its sources), so the
  // order of the calls within a stage does not matter; tick() then loads all.
  // Stage 1.
  rg1_.comb(n.read());
  rg2_.comb(CosCode(cos.read()));
  valid_.comb(in_valid.read());
  // Stage 2.
  prom_.comb(rg1_.n_q());
  mul1_.comb(rg2_.q());
  rg2_copy_.comb(rg2_.q());
  range_.comb(rg1_.range_q());
  // Stage 3.
  mul2_.comb(Prom::a_field(prom_.q()), Add1::eval(mul1_.q(), rg2_copy_.q(0)));
  // Stage 4.
  clamp_.comb(Add2::eval(mul2_.q(), rg2_copy_.q(1)));
  // Stages 5 .. 4 + squarings, j beside them from stage 3 on.
  if (squarings_ > 0) {
    j_.comb(Prom::j_field(prom_.q()));
    for (int i = 0; i < squarings_; ++i)
      sq_[i]->comb(i == 0 ? clamp_.q() : sq_[i - 1]->q(), j_.q(i + 1));
  }

  rg1_.tick();
  rg2_.tick();
  valid_.tick();
  prom_.tick();
  mul1_.tick();
  rg2_copy_.tick();
  range_.tick();
  mul2_.tick();
  clamp_.tick();
  j_.tick();
  for (auto& sq : sq_) sq->tick();
  write_outputs();
  if (traced_) update_traced();
}

BrdfBlock::Result BrdfBlock::evaluate(uint32_t n_code, uint32_t cos_bits) const {
  const NCode n_in = n_code;
  const C c = Rg2::eval(CosCode(cos_bits));
  const PromWord word = prom_.eval(n_in);
  const Prod prod = Mul2::eval(Prom::a_field(word), Add1::eval(Mul1::eval(c), c));
  Spec y = Clamp::eval(Add2::eval(prod, c));
  const JField j = Prom::j_field(word);
  for (const auto& sq : sq_) y = sq->eval(y, j);
  return {static_cast<uint32_t>(y), Rg1::range_error(n_in)};
}

void BrdfBlock::reset() {
  rg1_.reset();
  rg2_.reset();
  valid_.reset();
  prom_.reset();
  mul1_.reset();
  rg2_copy_.reset();
  range_.reset();
  mul2_.reset();
  clamp_.reset();
  j_.reset();
  for (auto& sq : sq_) sq->reset();
}

Spec BrdfBlock::output_spec() const {
  return squarings_ == 0 ? clamp_.q() : sq_[squarings_ - 1]->q();
}

void BrdfBlock::write_outputs() {
  out_valid.write(valid_.q(latency() - 1));
  spec.write(output_spec());
  range_err.write(range_.q(latency() - 2));
}

StageValues BrdfBlock::stages() const {
  StageValues s{};
  for (int i = 0; i < latency(); ++i) s.valid[i] = valid_.q(i);
  s.rg1 = static_cast<uint32_t>(rg1_.n_q());
  s.range[0] = rg1_.range_q();
  for (int i = 1; i < latency(); ++i) s.range[i] = range_.q(i - 1);
  for (int i = 0; i < squarings_; ++i) {
    s.sq[i] = static_cast<uint32_t>(sq_[i]->q());
    s.j[i] = static_cast<uint32_t>(j_.q(i));
  }
  if (squarings_ > 0) s.j[squarings_] = static_cast<uint32_t>(j_.q(squarings_));
  s.rg2[0] = static_cast<uint32_t>(rg2_.q());
  s.rg2[1] = static_cast<uint32_t>(rg2_copy_.q(0));
  s.rg2[2] = static_cast<uint32_t>(rg2_copy_.q(1));
  s.prom_a = static_cast<uint32_t>(prom_.q());
  s.mul1 = mul1_.q().to_uint64();
  s.add1 = Add1::eval(mul1_.q(), rg2_copy_.q(0)).to_int64();
  s.mul2 = mul2_.q().to_int64();
  s.add2 = Add2::eval(mul2_.q(), rg2_copy_.q(1)).to_int64();
  s.spec = static_cast<uint32_t>(clamp_.q());
  return s;
}

void BrdfBlock::update_traced() {
  const StageValues v = stages();
  Traced& t = *traced_;
  t.n_q = v.rg1;
  t.c_q = v.rg2[0];
  t.a_q = v.prom_a;
  t.data_d = static_cast<uint32_t>(prom_.eval(rg1_.n_q()));
  t.sq_q = v.mul1;
  t.sq_d = Mul1::eval(rg2_.q()).to_uint64();
  t.c_q2 = v.rg2[1];
  t.diff = v.add1;
  t.prod_q = v.mul2;
  t.prod_d = Mul2::eval(Prom::a_field(prom_.q()), Add1::eval(mul1_.q(), rg2_copy_.q(0))).to_int64();
  t.c_q3 = v.rg2[2];
  t.sum = v.add2;
  t.spec_q = v.spec;
  t.spec_d = static_cast<uint32_t>(Clamp::eval(Add2::eval(mul2_.q(), rg2_copy_.q(1))));
  for (int i = 0; i < latency(); ++i) {
    t.valid[i] = v.valid[i];
    t.range_err[i] = v.range[i];
  }
  t.a_field = static_cast<uint32_t>(Prom::a_field(prom_.q()));
  for (int i = 0; i <= squarings_; ++i) t.j[i] = v.j[i];
  for (int i = 0; i < squarings_; ++i) {
    const Spec y = i == 0 ? clamp_.q() : sq_[i - 1]->q();
    const Square square = Squarer::squared(y);
    t.sq_y_in[i] = static_cast<uint32_t>(y);
    t.sq_y_d[i] = static_cast<uint32_t>(sq_[i]->eval(y, j_.q(i + 1)));
    t.sq_y_q[i] = v.sq[i];
    t.sq_square[i] = square.to_uint64();
    t.sq_half[i] = Squarer::plus_half(square).to_uint64();
    t.sq_rnd[i] = static_cast<uint32_t>(Squarer::rounded(Squarer::plus_half(square)));
  }
}

void BrdfBlock::trace(sc_core::sc_trace_file* tf, const std::string& scope) {
  if (!traced_) traced_ = std::make_unique<Traced>();
  update_traced();
  const Traced& t = *traced_;
  const int a_bits = kAWordBits;
  const int word_bits = kAWordBits + fmt::squarings_j_bits(squarings_);
  const int prod_bits = kProdBits;
  const std::string s = scope + ".";

  // Ports, under the RTL's port names, in the block and in the parts that
  // see them.
  for (const std::string& where : {s, s + "rg1.", s + "rg2.", s + "prom_a."}) {
    sc_core::sc_trace(tf, clk, where + "clk_i");
    sc_core::sc_trace(tf, rst_n, where + "rst_ni");
  }
  sc_core::sc_trace(tf, in_valid, s + "in_valid_i");
  for (const std::string& name : {s + "n_i", s + "rg1.n_i"}) sc_core::sc_trace(tf, n, name);
  for (const std::string& name : {s + "cos_i", s + "rg2.cos_i"}) sc_core::sc_trace(tf, cos, name);
  sc_core::sc_trace(tf, out_valid, s + "out_valid_o");
  sc_core::sc_trace(tf, spec, s + "spec_o");
  sc_core::sc_trace(tf, range_err, s + "range_err_o");

  // A value under each of its names: the wire in the block and the ports of
  // the parts it connects.
  auto u32 = [&](const uint32_t& v, int bits, const std::vector<std::string>& names) {
    for (const std::string& name : names) sc_core::sc_trace(tf, v, s + name, bits);
  };
  auto u64 = [&](const uint64_t& v, int bits, const std::vector<std::string>& names) {
    for (const std::string& name : names) sc_core::sc_trace(tf, v, s + name, bits);
  };
  auto i64 = [&](const int64_t& v, int bits, const std::vector<std::string>& names) {
    for (const std::string& name : names) sc_core::sc_trace(tf, v, s + name, bits);
  };
  auto flag = [&](const bool& v, const std::vector<std::string>& names) {
    for (const std::string& name : names) sc_core::sc_trace(tf, v, s + name);
  };
  // Stage 1.
  u32(t.n_q, fmt::kNBits, {"n_q", "rg1.n_o", "rg1.n_q", "prom_a.addr_i"});
  flag(t.range_err[0], {"range_err_q1", "rg1.range_err_o", "rg1.range_err_q"});
  u32(t.c_q, fmt::kRg2Bits, {"c_q", "rg2.c_o", "rg2.c_q", "mul1.c_i"});
  flag(t.valid[0], {"valid_q1"});
  // Stage 2.
  if (squarings_ == 0) {
    u32(t.a_q, a_bits, {"a_q", "prom_a.data_o", "prom_a.data_q", "mul2.a_i"});
  } else {
    // The word holds j above a; MUL2 sees a only.
    u32(t.a_q, word_bits, {"a_q", "prom_a.data_o", "prom_a.data_q"});
    u32(t.a_field, a_bits, {"mul2.a_i"});
  }
  u32(t.data_d, word_bits, {"prom_a.data_d"});
  u64(t.sq_d, fmt::kSqBits, {"sq_d", "mul1.sq_o"});
  u64(t.sq_q, fmt::kSqBits, {"sq_q", "add1.sq_i"});
  u32(t.c_q2, fmt::kRg2Bits, {"c_q2", "add1.c_i"});
  flag(t.valid[1], {"valid_q2"});
  flag(t.range_err[1], {"range_err_q2"});
  // Stage 3.
  i64(t.diff, fmt::kDiffBits, {"diff", "add1.diff_o", "mul2.diff_i"});
  i64(t.prod_d, prod_bits, {"prod_d", "mul2.prod_o"});
  i64(t.prod_q, prod_bits, {"prod_q", "add2.prod_i"});
  u32(t.c_q3, fmt::kRg2Bits, {"c_q3", "add2.c_i"});
  flag(t.valid[2], {"valid_q3"});
  flag(t.range_err[2], {"range_err_q3"});
  // Stage 4.
  i64(t.sum, prod_bits, {"sum", "add2.sum_o", "spec.sum_i"});
  u32(t.spec_d, fmt::kOutBits, {"spec_d", "spec.spec_o"});
  u32(t.spec_q, fmt::kOutBits, {"spec_q"});
  flag(t.valid[3], {"valid_q4"});
  flag(t.range_err[3], {"range_err_q4"});
  // Stages 5 .. 4 + squarings: the blocks sq1 .. sq<k> of brdf_block.v.
  if (squarings_ == 0) return;
  const int j_bits = fmt::squarings_j_bits(squarings_);
  u32(t.j[0], j_bits, {"sq1.j_q3"});
  for (int i = 0; i < squarings_; ++i) {
    const std::string b = "sq" + std::to_string(i + 1) + ".";
    u32(t.j[i + 1], j_bits, {b + "j_q", b + "square.j_i"});
    u32(t.sq_y_in[i], fmt::kOutBits, {b + "square.y_i", b + "square.mul.c_i"});
    u32(t.sq_y_d[i], fmt::kOutBits, {b + "y_d", b + "square.y_o"});
    u32(t.sq_y_q[i], fmt::kOutBits, {b + "y_q"});
    u64(t.sq_square[i], 2 * fmt::kOutBits, {b + "square.sq", b + "square.mul.sq_o"});
    u64(t.sq_half[i], 2 * fmt::kOutBits, {b + "square.sq_half"});
    u32(t.sq_rnd[i], fmt::kOutBits, {b + "square.rnd"});
    flag(t.valid[4 + i], {b + "valid_q"});
    flag(t.range_err[4 + i], {b + "range_err_q"});
  }
}

}  // namespace brdf::sc
