// Verilator's headers before SystemC's (as rtl_block.cpp).
// clang-format off
#include "Vbrdf_stream.h"
#include "Vbrdf_stream_k1.h"
#include "Vbrdf_stream_k2.h"
#include "Vbrdf_stream_k3.h"
#include "Vbrdf_stream_out_reg.h"
#include "Vbrdf_stream_out_reg_k1.h"
#include "Vbrdf_stream_out_reg_k2.h"
#include "Vbrdf_stream_out_reg_k3.h"
#include "brdf/of_squarings.h"
#include "brdf/verilated_block.h"

#include "rtl_stream.h"
// clang-format on

#include <stdexcept>
#include <string>

namespace brdf::lockstep {
namespace {

template <typename V>
class Verilated final : public VerilatedStream {
 public:
  // The first evaluation here, clock low and in reset: the RTL's initial
  // blocks run and its PROM reads `image` (through the DPI import that
  // brdf_verilated_block answers).
  explicit Verilated(const verilated::PromImage& image) : model_(&context_, "TOP") {
    set_inputs(In{false, false, false, 0, 0, false});
    const verilated::detail::ImageOffer offer(image.path());
    model_.eval();
    if (!offer.asked()) throw std::runtime_error("RTL stream: the PROM did not ask for its image");
  }
  ~Verilated() override { model_.final(); }
  void set_inputs(const In& in) override {
    model_.clk_i = in.clk;
    model_.rst_ni = in.rst_n;
    model_.s_valid_i = in.s_valid;
    model_.s_n_i = in.s_n;
    model_.s_cos_i = in.s_cos;
    model_.m_ready_i = in.m_ready;
  }
  void set_clk(bool clk) override { model_.clk_i = clk; }
  void eval() override { model_.eval(); }
  Out outputs() const override {
    return {model_.s_ready_o != 0, model_.m_valid_o != 0, static_cast<uint32_t>(model_.m_spec_o),
            model_.m_range_err_o != 0};
  }

 private:
  VerilatedContext context_;
  V model_;
};

std::unique_ptr<VerilatedStream> make_stream(const verilated::PromImage& image, int squarings,
                                             bool out_reg) {
  if (out_reg)
    return verilated::make_of_squarings<VerilatedStream, Verilated, Vbrdf_stream_out_reg,
                                        Vbrdf_stream_out_reg_k1, Vbrdf_stream_out_reg_k2,
                                        Vbrdf_stream_out_reg_k3>(squarings, image);
  return verilated::make_of_squarings<VerilatedStream, Verilated, Vbrdf_stream, Vbrdf_stream_k1,
                                      Vbrdf_stream_k2, Vbrdf_stream_k3>(squarings, image);
}

}  // namespace

RtlStream::RtlStream(const sc_core::sc_module_name& name, const std::vector<uint32_t>& prom_words,
                     int squarings, bool out_reg)
    : sc_core::sc_module(name) {
  if (prom_words.size() != static_cast<size_t>(fmt::kPromDepth))
    throw std::invalid_argument("RTL PROM: expected " + std::to_string(fmt::kPromDepth) +
                                " words, got " + std::to_string(prom_words.size()));
  top_ = make_stream(verilated::PromImage::of_words(prom_words), squarings, out_reg);
  SC_METHOD(step);
  sensitive << clk.pos() << rst_n.neg();
  dont_initialize();
}

RtlStream::~RtlStream() = default;

void RtlStream::step() {
  top_->set_inputs({clk.read(), rst_n.read(), s_valid.read(), static_cast<uint32_t>(s_n.read()),
                    static_cast<uint32_t>(s_cos.read()), m_ready.read()});
  top_->eval();
  if (clk.read()) {
    // Lower the clock at once so that the next call is a rising edge again;
    // nothing in brdf_stream acts on the falling edge.
    top_->set_clk(false);
    top_->eval();
  }
  const VerilatedStream::Out o = top_->outputs();
  s_ready.write(o.s_ready);
  m_valid.write(o.m_valid);
  m_spec.write(o.m_spec);
  m_range_err.write(o.m_range_err);
}

}  // namespace brdf::lockstep
