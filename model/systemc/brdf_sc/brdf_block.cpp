#include "brdf_sc/brdf_block.h"

#include <stdexcept>

namespace brdf::sc {

Prom::Prom(const sc_core::sc_module_name& name, const LoadedProm& image)
    : sc_core::sc_module(name), format_(image.format) {
  if (!image.error.empty()) throw std::invalid_argument(image.error);
  if (image.words.size() != words_.size())
    throw std::invalid_argument("PROM image: expected " + std::to_string(words_.size()) +
                                " words, got " + std::to_string(image.words.size()));
  for (size_t i = 0; i < words_.size(); ++i) {
    if (wrap_unsigned(image.words[i], format_.word_bits) != image.words[i])
      throw std::invalid_argument("PROM image: word " + std::to_string(i) + " does not fit " +
                                  std::to_string(format_.word_bits) + " bits");
    words_[i] = image.words[i];
  }
}

BrdfBlock::BrdfBlock(const sc_core::sc_module_name& name, const LoadedProm& image)
    : sc_core::sc_module(name),
      clk("clk"),
      rst_n("rst_n"),
      in_valid("in_valid"),
      n("n"),
      cos("cos"),
      out_valid("out_valid"),
      spec("spec"),
      range_err("range_err"),
      rg1_("rg1"),
      rg2_("rg2"),
      prom_("prom", image),
      mul1_("mul1"),
      add1_("add1"),
      mul2_("mul2", prom_.format().word_bits),
      add2_("add2", prom_.format()),
      clamp_("clamp", prom_.format().frac_bits),
      valid_("valid"),
      range_("range"),
      rg2_copy_("rg2_copy") {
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
    return;
  }
  // Every comb() reads only register outputs (the _q of its sources), so the
  // order of the calls within a stage does not matter; tick() then loads all.
  // Stage 1.
  rg1_.comb(static_cast<uint32_t>(n.read()));
  rg2_.comb(static_cast<uint32_t>(cos.read()));
  valid_.comb(in_valid.read());
  // Stage 2.
  prom_.comb(rg1_.n_q());
  mul1_.comb(rg2_.q());
  rg2_copy_.comb(rg2_.q());
  range_.comb(rg1_.range_q());
  // Stage 3.
  mul2_.comb(prom_.q(), Add1::eval(mul1_.q(), rg2_copy_.q(0)));
  // Stage 4.
  clamp_.comb(add2_.eval(mul2_.q(), rg2_copy_.q(1)));

  rg1_.tick();
  rg2_.tick();
  valid_.tick();
  prom_.tick();
  mul1_.tick();
  rg2_copy_.tick();
  range_.tick();
  mul2_.tick();
  clamp_.tick();
  write_outputs();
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
}

void BrdfBlock::write_outputs() {
  out_valid.write(valid_.out());
  spec.write(clamp_.q());
  range_err.write(range_.out());
}

StageValues BrdfBlock::stages() const {
  StageValues s{};
  for (int i = 0; i < fmt::kLatency; ++i) s.valid[i] = valid_.q(i);
  s.rg1 = rg1_.n_q();
  s.range[0] = rg1_.range_q();
  for (int i = 1; i < fmt::kLatency; ++i) s.range[i] = range_.q(i - 1);
  s.rg2[0] = rg2_.q();
  s.rg2[1] = rg2_copy_.q(0);
  s.rg2[2] = rg2_copy_.q(1);
  s.prom_a = prom_.q();
  s.mul1 = mul1_.q();
  s.add1 = Add1::eval(mul1_.q(), rg2_copy_.q(0));
  s.mul2 = mul2_.q();
  s.add2 = add2_.eval(mul2_.q(), rg2_copy_.q(1));
  s.spec = clamp_.q();
  return s;
}

}  // namespace brdf::sc
