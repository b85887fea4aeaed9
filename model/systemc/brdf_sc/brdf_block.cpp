#include "brdf_sc/brdf_block.h"

#include <stdexcept>
#include <vector>

#include "brdf_sc/traced_pipe.h"
#include "brdf_sc/tracer.h"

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

BrdfBlock::BrdfBlock(const sc_core::sc_module_name& name, const LoadedProm& image, int pipeline)
    : sc_core::sc_module(name),
      rg1_("rg1"),
      rg2_("rg2"),
      prom_("prom", image),
      mul1_("mul1"),
      add1_("add1"),
      mul2_("mul2"),
      add2_("add2"),
      clamp_("clamp"),
      one_minus_("one_minus"),
      mul1_split_("mul1_split"),
      mul1_join_("mul1_join"),
      mul2_split_("mul2_split"),
      add2_csa_("add2_csa"),
      add2_chunks_("add2_chunks"),
      add2_resolve_("add2_resolve"),
      spec_select_("spec_select"),
      squarings_(image.squarings),
      pipeline_(pipeline),
      valid_("valid"),
      range_("range"),
      rg2_copy_("rg2_copy"),
      j_("j"),
      n_loaded_("n_loaded"),
      c_line_("c_line"),
      a_line_("a_line") {
  if (pipeline_ < 0 || pipeline_ > fmt::kMaxPipeline)
    throw std::invalid_argument("pipeline " + std::to_string(pipeline_) + "; expected 0.." +
                                std::to_string(fmt::kMaxPipeline));
  for (int i = 1; i <= squarings_; ++i) {
    const std::string name = "sq" + std::to_string(i);
    if (pipeline_ == 0)
      sq_.push_back(std::make_unique<Squarer>(name.c_str(), i));
    else
      split_sq_.push_back(std::make_unique<SplitSquarer>(name.c_str(), i));
  }
  SC_METHOD(step);
  sensitive << clk.pos() << rst_n.neg();
  dont_initialize();
}

BrdfBlock::BrdfBlock(const sc_core::sc_module_name& name, const std::string& hex_path,
                     const std::string& manifest_path, int pipeline)
    : BrdfBlock(name, load_checked_prom(hex_path, manifest_path), pipeline) {}

BrdfBlock::~BrdfBlock() = default;

void BrdfBlock::step() {
  if (!rst_n.read()) {
    reset();
    write_outputs();
    if (traced_) update_traced();
    return;
  }
  // Every comb() reads only register outputs (the _q of its sources), so the
  // order of the calls within a stage does not matter; tick_all() then loads all.
  // Stage 1, and the PROM read of stage 2: both blocks'.
  rg1_.comb(n.read());
  rg2_.comb(CosCode(cos.read()));
  valid_.comb(in_valid.read());
  prom_.comb(rg1_.n_q());
  // The other path's registers keep their reset value, 0, as the RTL's.
  if (pipeline_ == 0)
    comb_paper();
  else
    comb_pipelined();
  tick_all();
  write_outputs();
  if (traced_) update_traced();
}

void BrdfBlock::comb_paper() {
  // Stage 2.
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
}

// The other path's registers hold 0 and load 0: left as they are.
void BrdfBlock::tick_all() {
  rg1_.tick();
  rg2_.tick();
  valid_.tick();
  prom_.tick();
  range_.tick();
  j_.tick();
  if (pipeline_ == 0) {
    mul1_.tick();
    rg2_copy_.tick();
    mul2_.tick();
    clamp_.tick();
    for (auto& sq : sq_) sq->tick();
    return;
  }
  one_minus_.tick();
  mul1_split_.tick();
  mul1_join_.tick();
  mul2_split_.tick();
  add2_csa_.tick();
  add2_chunks_.tick();
  add2_resolve_.tick();
  spec_select_.tick();
  n_loaded_.tick();
  c_line_.tick();
  a_line_.tick();
  for (auto& sq : split_sq_) sq->tick();
}

BrdfBlock::Result BrdfBlock::evaluate(uint32_t n_code, uint32_t cos_bits) const {
  const NCode n_in = n_code;
  const C c = Rg2::eval(CosCode(cos_bits));
  const PromWord word = prom_.eval(n_in);
  const AWord a = Prom::a_field(word);
  const JField j = Prom::j_field(word);
  Spec y;
  if (pipeline_ == 0) {
    y = Clamp::eval(Add2::eval(Mul2::eval(a, Add1::eval(Mul1::eval(c), c)), c));
    for (const auto& sq : sq_) y = sq->eval(y, j);
  } else {
    using Factor = MulSplit<fmt::kCosFrac>::Factor;
    const M m = JoinSelect::eval(
        Mul1Join::eval(MulSplit<fmt::kCosFrac>::eval(Factor(c), Factor(OneMinus::eval(c)))));
    y = SpecSelect::eval(Add2Resolve::eval(Add2Chunks::eval(Add2Csa::eval(Mul2Split::eval(a, m), c))));
    for (const auto& sq : split_sq_) y = sq->eval(y, j);
  }
  // The pipelined block flags n a stage later, by the same comparison.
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
  one_minus_.reset();
  mul1_split_.reset();
  mul1_join_.reset();
  mul2_split_.reset();
  add2_csa_.reset();
  add2_chunks_.reset();
  add2_resolve_.reset();
  spec_select_.reset();
  n_loaded_.reset();
  c_line_.reset();
  a_line_.reset();
  for (auto& sq : split_sq_) sq->reset();
}

Spec BrdfBlock::output_spec() const {
  if (squarings_ == 0) return pipeline_ == 0 ? clamp_.q() : spec_select_.q();
  return pipeline_ == 0 ? sq_[squarings_ - 1]->q() : split_sq_[squarings_ - 1]->q();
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
  for (int i = 0; i < squarings_; ++i)
    s.sq[i] = static_cast<uint32_t>(pipeline_ == 0 ? sq_[i]->q() : split_sq_[i]->q());
  if (pipeline_ == 0 && squarings_ > 0)
    for (int i = 0; i <= squarings_; ++i) s.j[i] = static_cast<uint32_t>(j_.q(i));
  s.rg2[0] = static_cast<uint32_t>(rg2_.q());
  s.rg2[1] = static_cast<uint32_t>(rg2_copy_.q(0));
  s.rg2[2] = static_cast<uint32_t>(rg2_copy_.q(1));
  s.prom_a = static_cast<uint32_t>(prom_.q());
  s.mul1 = mul1_.q().to_uint64();
  s.add1 = Add1::eval(mul1_.q(), rg2_copy_.q(0)).to_int64();
  s.mul2 = mul2_.q().to_int64();
  s.add2 = Add2::eval(mul2_.q(), rg2_copy_.q(1)).to_int64();
  s.spec = static_cast<uint32_t>(pipeline_ == 0 ? clamp_.q() : spec_select_.q());
  if (pipeline_ == 1) s.pipe = pipe_stages();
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
  // The flags under the paper's names: valid_q1 .. valid_q4, then each
  // squaring stage's. With Pipeline = 1 those of stages 2 and 3 hold 0,
  // valid_q4 is stage 9's, and each squaring stage's is two stages on.
  for (int i = 0; i < 4 + squarings_; ++i) {
    const int after = pipeline_ == 0 ? i : i == 0 ? 0 : i < 3 ? -1 : fmt::kLatencyPipelined - 1 + 2 * (i - 3);
    t.valid[i] = after >= 0 && v.valid[after];
    t.range_err[i] = after >= 0 && v.range[after];
  }
  t.a_field = static_cast<uint32_t>(Prom::a_field(prom_.q()));
  // j beside each stage's input, and sq1.j_q3 before the first.
  for (int i = 0; i <= squarings_; ++i)
    t.j[i] = pipeline_ == 0 ? v.j[i] : v.pipe.j[i == 0 ? 3 : 2 + 2 * i];
  // The paper's squarers; with Pipeline = 1 they see 0 and are unused.
  for (int i = 0; i < squarings_; ++i) {
    const Spec y = pipeline_ == 1 ? Spec(0) : i == 0 ? clamp_.q() : sq_[i - 1]->q();
    const Square square = Squarer::squared(y);
    t.sq_y_in[i] = static_cast<uint32_t>(y);
    t.sq_y_d[i] = pipeline_ == 1 ? 0 : static_cast<uint32_t>(sq_[i]->eval(y, j_.q(i + 1)));
    t.sq_y_q[i] = v.sq[i];
    t.sq_square[i] = square.to_uint64();
    t.sq_half[i] = Squarer::plus_half(square).to_uint64();
    t.sq_rnd[i] = static_cast<uint32_t>(Squarer::rounded(Squarer::plus_half(square)));
  }
  if (traced_pipe_) update_traced_pipe(v);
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

  const Tracer tr(tf, s);
  // Stage 1.
  tr.u32(t.n_q, fmt::kNBits, {"n_q", "rg1.n_o", "rg1.n_q", "prom_a.addr_i"});
  tr.flag(t.range_err[0], {"range_err_q1", "rg1.range_err_o", "rg1.range_err_q"});
  tr.u32(t.c_q, fmt::kRg2Bits, {"c_q", "rg2.c_o", "rg2.c_q", "mul1.c_i"});
  tr.flag(t.valid[0], {"valid_q1"});
  // Stage 2.
  if (squarings_ == 0) {
    tr.u32(t.a_q, a_bits, {"a_q", "prom_a.data_o", "prom_a.data_q", "mul2.a_i"});
  } else {
    // The word holds j above a; MUL2 sees a only.
    tr.u32(t.a_q, word_bits, {"a_q", "prom_a.data_o", "prom_a.data_q"});
    tr.u32(t.a_field, a_bits, {"mul2.a_i"});
  }
  tr.u32(t.data_d, word_bits, {"prom_a.data_d"});
  tr.u64(t.sq_d, fmt::kSqBits, {"sq_d", "mul1.sq_o"});
  tr.u64(t.sq_q, fmt::kSqBits, {"sq_q", "add1.sq_i"});
  tr.u32(t.c_q2, fmt::kRg2Bits, {"c_q2", "add1.c_i"});
  tr.flag(t.valid[1], {"valid_q2"});
  tr.flag(t.range_err[1], {"range_err_q2"});
  // Stage 3.
  tr.i64(t.diff, fmt::kDiffBits, {"diff", "add1.diff_o", "mul2.diff_i"});
  tr.i64(t.prod_d, prod_bits, {"prod_d", "mul2.prod_o"});
  tr.i64(t.prod_q, prod_bits, {"prod_q", "add2.prod_i"});
  tr.u32(t.c_q3, fmt::kRg2Bits, {"c_q3", "add2.c_i"});
  tr.flag(t.valid[2], {"valid_q3"});
  tr.flag(t.range_err[2], {"range_err_q3"});
  // Stage 4.
  tr.i64(t.sum, prod_bits, {"sum", "add2.sum_o", "spec.sum_i"});
  tr.u32(t.spec_d, fmt::kOutBits, {"spec_d", "spec.spec_o"});
  tr.u32(t.spec_q, fmt::kOutBits, {"spec_q"});
  tr.flag(t.valid[3], {"valid_q4"});
  tr.flag(t.range_err[3], {"range_err_q4"});
  // Pipeline = 1: its path; the paper's registers of stages 2 and 3 above hold 0.
  if (pipeline_ == 1) trace_pipe(tf, s);
  // Stages 5 .. 4 + squarings: the blocks sq1 .. sq<k> of brdf_block.v.
  if (squarings_ == 0) return;
  const int j_bits = fmt::squarings_j_bits(squarings_);
  tr.u32(t.j[0], j_bits, {"sq1.j_q3"});
  for (int i = 0; i < squarings_; ++i) {
    const std::string b = "sq" + std::to_string(i + 1) + ".";
    tr.u32(t.j[i + 1], j_bits, {b + "j_q", b + "square.j_i"});
    tr.u32(t.sq_y_in[i], fmt::kOutBits, {b + "square.y_i", b + "square.mul.c_i"});
    tr.u32(t.sq_y_d[i], fmt::kOutBits, {b + "y_d", b + "square.y_o"});
    tr.u32(t.sq_y_q[i], fmt::kOutBits, {b + "y_q"});
    tr.u64(t.sq_square[i], 2 * fmt::kOutBits, {b + "square.sq", b + "square.mul.sq_o"});
    tr.u64(t.sq_half[i], 2 * fmt::kOutBits, {b + "square.sq_half"});
    tr.u32(t.sq_rnd[i], fmt::kOutBits, {b + "square.rnd"});
    tr.flag(t.valid[4 + i], {b + "valid_q"});
    tr.flag(t.range_err[4 + i], {b + "range_err_q"});
  }
}

}  // namespace brdf::sc
