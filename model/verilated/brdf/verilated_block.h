// The one driver of a Verilated brdf_block (Verilator --cc), for every bench
// and tool: its own VerilatedContext, the PROM image read at the first
// evaluation, the reset, the clock, the waveform and the planted faults.
//
// The PROM is loaded by the RTL itself: rtl/brdf_prom.v $readmemh's the file
// that the DPI import brdf_prom_image_file() names (verilated_block.cpp), so
// that the image is chosen per run while the Verilated class is built once.
// The netlists of the mutation run (docs/mutation.md) are flattened by Yosys
// with the committed image built in and never ask for a file:
// prom_loaded() then says false.
//
// A template over the Verilated class (one per Squarings, and the cost
// sweep's with other port widths); the ports stay reachable through top(), so
// that a hot loop drives them with no call in between.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "verilated.h"
#include "verilated_fst_c.h"

namespace brdf::verilated {

// A clock period of 10 ns in the waveform's unit, Verilator's default 1 ps.
constexpr uint64_t kPeriodPs = 10000;

struct BlockInputs {
  bool rst_n = true;
  bool in_valid = false;
  uint32_t n = 0;
  uint32_t cos = 0;
};

struct BlockOutputs {
  bool out_valid = false;
  uint32_t spec = 0;
  bool range_err = false;
};

// One flipped bit of the RTL's copy of the image: a planted fault.
struct PromFault {
  int address = 0;
  int bit = 0;
};

// The $readmemh file a block reads when it is built: an image already
// checked (brdf::load_checked_prom; Verilator reads a missing file as zeros
// with only a warning), or words handed over in a pipe, which one block
// reads once.
class PromImage {
 public:
  static PromImage of_file(std::string checked_path);
  // words: the checked image, one word per address; fault: flipped in the copy.
  static PromImage of_words(std::vector<uint32_t> words, std::optional<PromFault> fault = {});
  // A whole $readmemh image as text (words of any width, e.g. the pow
  // unit's tables), in a pipe.
  static PromImage of_text(const std::string& hex_text);
  const std::string& path() const { return path_; }

 private:
  class Pipe;
  std::string path_;
  std::shared_ptr<Pipe> pipe_;
};

namespace detail {

// Names `image` to brdf_prom_image_file() on this thread while it lives: the
// RTL asks during the model's first evaluation, on the thread that runs it.
// A model of several blocks (tb/exhaustive/brdf_lanes.v) gives each PROM its
// own: `choose` maps the asking PROM's DPI scope name to its file.
class ImageOffer {
 public:
  explicit ImageOffer(const std::string& image);
  explicit ImageOffer(std::function<std::string(const char* scope)> choose);
  ~ImageOffer();
  ImageOffer(const ImageOffer&) = delete;
  ImageOffer& operator=(const ImageOffer&) = delete;
  // Whether the RTL asked for the file (false: a netlist with the image built in).
  bool asked() const;
};

}  // namespace detail

// The registers brdf-stability plants out-of-range values into
// (tb/stability/range_plant.vlt makes them public).
enum class RangePlant { kSqAboveOne, kProdPositive, kSpecAboveOne };

// The model's first evaluation (clock low, out of reset, inputs 0), which
// runs its initial blocks: each ROM that reads an image asks
// image_of_scope(its scope) for the file ("" for none). Then one clock of
// reset. The number of ROMs that asked.
template <typename Model, typename ImageOfScope>
int start_model(Model& m, ImageOfScope&& image_of_scope) {
  m.clk_i = 0;
  m.rst_ni = 1;
  int asked = 0;
  {
    const verilated::detail::ImageOffer offer([&](const char* scope) {
      ++asked;
      return image_of_scope(scope);
    });
    m.eval();
  }
  m.rst_ni = 0;
  m.eval();
  m.clk_i = 1;
  m.eval();
  m.clk_i = 0;
  m.eval();
  m.rst_ni = 1;
  m.eval();
  return asked;
}

template <typename Model>
class VerilatedBlock {
 public:
  // name: the model's top scope ("TOP" in waveforms, as Verilator's default).
  // The first evaluation happens here (clock low, out of reset, inputs 0):
  // the RTL's initial blocks run and its PROM reads `image`.
  explicit VerilatedBlock(const PromImage& image, const char* name = "TOP")
      : model_(&context_, name) {
    drive(BlockInputs{}, false);
    const detail::ImageOffer offer(image.path());
    model_.eval();
    prom_loaded_ = offer.asked();
  }
  ~VerilatedBlock() {
    model_.final();
    close_trace();
  }
  VerilatedBlock(const VerilatedBlock&) = delete;
  VerilatedBlock& operator=(const VerilatedBlock&) = delete;

  Model& top() { return model_; }
  VerilatedContext& context() { return context_; }
  // false: the netlist holds its own image and ignored the one given.
  bool prom_loaded() const { return prom_loaded_; }

  // An FST waveform of every signal from now on; false if it cannot be created.
  bool open_trace(const std::string& fst_path) {
    context_.traceEverOn(true);
    fst_ = std::make_unique<VerilatedFstC>();
    model_.trace(fst_.get(), 99);
    fst_->open(fst_path.c_str());
    if (fst_->isOpen()) return true;
    fst_.reset();
    return false;
  }
  bool tracing() const { return fst_ != nullptr; }
  void dump(uint64_t at_ps) {
    if (fst_) fst_->dump(at_ps);
  }
  // Closes the waveform (again: nothing).
  void close_trace() {
    if (!fst_) return;
    fst_->close();
    fst_.reset();
  }

  void drive(const BlockInputs& in, bool clk) {
    model_.clk_i = clk;
    model_.rst_ni = in.rst_n;
    model_.in_valid_i = in.in_valid;
    model_.n_i = in.n;
    model_.cos_i = in.cos;
  }
  void set_clk(bool clk) { model_.clk_i = clk; }
  void eval() { model_.eval(); }
  // Evaluates and, when tracing, dumps the state at at_ps.
  void eval_at(uint64_t at_ps) {
    model_.eval();
    dump(at_ps);
  }
  BlockOutputs outputs() const {
    return {model_.out_valid_o != 0, static_cast<uint32_t>(model_.spec_o), model_.range_err_o != 0};
  }

  // A true falling edge of rst_ni, then one clock in reset (rising at half a
  // period), released at 1.25 periods; the waveform, if any, sees each step.
  void reset() {
    drive(BlockInputs{}, false);
    eval_at(0);
    model_.rst_ni = 0;
    eval_at(kPeriodPs / 4);
    model_.clk_i = 1;
    eval_at(kPeriodPs / 2);
    model_.clk_i = 0;
    eval_at(kPeriodPs);
    model_.rst_ni = 1;
    eval_at(kPeriodPs * 5 / 4);
  }

  // One clock for `in`: the rising edge, then the clock low again (the block
  // has no falling-edge logic). The outputs then show that edge's results.
  void tick(const BlockInputs& in) {
    drive(in, true);
    model_.eval();
    model_.clk_i = 0;
    model_.eval();
  }
  // One clock, the inputs as they are.
  void tick() {
    model_.clk_i = 1;
    model_.eval();
    model_.clk_i = 0;
    model_.eval();
  }

  // An out-of-range value in one register, seen by the RTL's range check on
  // the next rising edge. Needs the Verilated class's root header.
  void plant(RangePlant where) {
    auto* root = model_.rootp;
    switch (where) {
      case RangePlant::kSqAboveOne:
        root->brdf_block__DOT__sq_q = (uint64_t{1} << 33) | 1;
        break;
      case RangePlant::kProdPositive:
        root->brdf_block__DOT__prod_q = 1;
        break;
      case RangePlant::kSpecAboveOne:
        root->brdf_block__DOT__spec_q = 0x1ffff;
        break;
    }
  }

 private:
  VerilatedContext context_;
  Model model_;
  std::unique_ptr<VerilatedFstC> fst_;
  bool prom_loaded_ = false;
};

}  // namespace brdf::verilated
