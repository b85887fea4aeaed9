// The block as one SystemC module with the ports of rtl/brdf_block.v. Its
// parts (parts.h; with Pipeline = 1, pipe_parts.h) are evaluated in
// pipeline order by one SC_METHOD on the rising clock edge and the falling
// edge of rst_n (asynchronous reset).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/format.h"
#include "brdf/prom_image.h"
#include "brdf_sc/block_ports.h"
#include "brdf_sc/parts.h"
#include "brdf_sc/pipe_parts.h"

namespace brdf::sc {

// j's copies: the paper's after stages 3 .. 3 + k; the pipelined block's
// after stages 5 .. 8 (g_j's line and j_q3), then two per squaring stage
// (g_sq[i].j_q beside its input, g_split.j_in_q beside its pieces).
inline constexpr int kJCopiesPipelined = 4;
inline constexpr int kJCopiesMax = kJCopiesPipelined + 2 * fmt::kMaxSquarings;

// The pipelined block's registers (Pipeline = 1; else 0): g_pipe's and
// each squaring stage's first half, in the RTL's names. chunks_q7 and
// candidates_q8 are packed as the RTL packs them.
struct PipeStageValues {
  bool n_loaded;
  uint32_t c_line[4];  // c after stages 2 .. 5
  uint32_t a_line[2];  // the PROM word after stages 3 and 4
  uint32_t e_q2;       // 1 - c
  uint32_t m_lo_q3, m_hi_q3;
  uint32_t m_low_q4, m_top0_q4, m_top1_q4;  // c (1 - c) in chunks
  uint32_t p00, p01, p10, p11;  // p00_q5 .. p11_q5
  uint64_t sum, carry;          // sum_q6, carry_q6
  uint64_t chunks_q7;
  uint64_t candidates_q8;
  uint32_t j[kJCopiesMax];  // j after stages 5 .. 8 + 2 squarings
  uint32_t sq_lo[fmt::kMaxSquarings], sq_hi[fmt::kMaxSquarings];  // g_sq[i].g_split.lo_q, hi_q
  uint32_t sq_y_in[fmt::kMaxSquarings];                           // and y_in_q
};

// The register outputs of every stage at one moment, and the two adders'
// combinational values they drive: what a waveform of the model would show.
// Entries past the block's latency (or squarings) are 0. With Pipeline = 1
// the paper's stages 2 and 3 hold 0 (as the RTL's), spec is stage 9's and
// the pipelined path's registers are in pipe.
struct StageValues {
  bool valid[fmt::kLatencyMax];  // valid copy after stage 1 .. latency
  uint32_t rg1;
  bool range[fmt::kLatencyMax];        // range flag after stage 1 .. latency
  uint32_t rg2[3];                     // RG2 and its copies after stages 2 and 3
  uint32_t prom_a;                     // the PROM word: a, and j above it
  uint32_t j[fmt::kMaxSquarings + 1];  // j after stages 3 .. 3 + squarings
  uint32_t sq[fmt::kMaxSquarings];     // the squaring stages' registers
  uint64_t mul1;
  int64_t add1;
  int64_t mul2;
  int64_t add2;
  uint32_t spec;
  PipeStageValues pipe;
};

// The pipelined path's traced copies (brdf_block_pipe.cpp).
struct TracedPipe;

class BrdfBlock : public sc_core::sc_module, public BlockPorts {
 public:
  SC_HAS_PROCESS(BrdfBlock);
  // image: as load_checked_prom returns it; its squarings k (0 .. 3, from
  // the manifest) sets the squaring stages the block is built with, as the
  // RTL's Squarings parameter. pipeline: the RTL's Pipeline, 0 (the
  // paper's block) or 1 (registers inside the arithmetic, the same
  // results). The latency is fmt::latency(k, pipeline). Throws
  // std::invalid_argument with its one-line reason when the image or the
  // pipeline is bad.
  BrdfBlock(const sc_core::sc_module_name& name, const LoadedProm& image, int pipeline = 0);
  // Reads the image through load_checked_prom(hex_path, manifest_path).
  BrdfBlock(const sc_core::sc_module_name& name, const std::string& hex_path,
            const std::string& manifest_path = "", int pipeline = 0);
  ~BrdfBlock() override;

  StageValues stages() const;
  int squarings() const { return squarings_; }
  int pipeline() const { return pipeline_; }

  // One sample through the datapath without the kernel or the registers:
  // the parts' eval()s that step() calls, chained in pipeline order. What
  // the block puts out latency() edges after (n, cos) were on its inputs;
  // const and thread-safe, for the exhaustive check (sc_exhaustive).
  struct Result {
    uint32_t spec;
    bool range_err;
  };
  Result evaluate(uint32_t n_code, uint32_t cos_bits) const;
  int latency() const { return fmt::latency(squarings_, pipeline_); }

  // Adds the block to a waveform: its ports and stage values under `scope`,
  // with the names and widths of the RTL (brdf_block.v and its parts), so
  // that both models' waveforms show the same signals in the same place
  // (docs/waveforms.md). With Pipeline = 1 also g_pipe's and each squaring
  // stage's g_split registers and wires; the paper's registers of stages 2
  // and 3 show 0, as the RTL's. Call during elaboration, before sc_start; from then
  // on every clock edge and reset also updates the traced copies. Untraced,
  // the model does no extra work.
  void trace(sc_core::sc_trace_file* tf, const std::string& scope = "brdf_block");
  using sc_core::sc_module::trace;  // sc_object's one-argument form stays visible

 private:
  // The RTL's named wires and registers (and the combinational values of its
  // parts) as plain variables that sc_trace reads at the end of each time step.
  struct Traced {
    uint32_t n_q = 0, c_q = 0, a_q = 0, data_d = 0, c_q2 = 0, c_q3 = 0, spec_d = 0, spec_q = 0;
    uint64_t sq_d = 0, sq_q = 0;
    int64_t diff = 0, prod_d = 0, prod_q = 0, sum = 0;
    bool valid[fmt::kLatencyMax] = {};
    bool range_err[fmt::kLatencyMax] = {};
    uint32_t a_field = 0;
    uint32_t j[fmt::kMaxSquarings + 1] = {};
    uint32_t sq_y_in[fmt::kMaxSquarings] = {}, sq_y_d[fmt::kMaxSquarings] = {};
    uint32_t sq_y_q[fmt::kMaxSquarings] = {};
    uint64_t sq_square[fmt::kMaxSquarings] = {}, sq_half[fmt::kMaxSquarings] = {};
    uint32_t sq_rnd[fmt::kMaxSquarings] = {};
  };

  void step();
  void comb_paper();
  void comb_pipelined();
  void tick_all();
  void reset();
  void write_outputs();
  void update_traced();
  bool range_err_n() const;
  PipeStageValues pipe_stages() const;
  void update_traced_pipe(const StageValues& v);
  void update_traced_squares(const StageValues& v);
  void trace_pipe(sc_core::sc_trace_file* tf, const std::string& s);

  Rg1 rg1_;
  Rg2 rg2_;
  Prom prom_;
  Mul1 mul1_;
  Add1 add1_;
  Mul2 mul2_;
  Add2 add2_;
  Clamp clamp_;
  Spec output_spec() const;

  // The pipelined path (g_pipe): stages 2 .. 9, each part's register.
  OneMinus one_minus_;
  MulSplit<fmt::kCosFrac> mul1_split_;
  Mul1Join mul1_join_;
  Mul2Split mul2_split_;
  Add2Csa add2_csa_;
  Add2Chunks add2_chunks_;
  Add2Resolve add2_resolve_;
  SpecSelect spec_select_;

  int squarings_;
  int pipeline_;
  Delay<bool, fmt::kLatencyMax> valid_;      // the first latency() are the block's
  Delay<bool, fmt::kLatencyMax - 1> range_;  // the flag after stages 2 .. latency()
  Delay<C, 2> rg2_copy_;                     // RG2 after stages 2 and 3
  Delay<JField, kJCopiesMax> j_;             // j's copies (kJCopiesMax)
  Delay<bool, 1> n_loaded_;                  // pipelined: RG1 holds a sample
  Delay<C, 4> c_line_;                       // pipelined: c after stages 2 .. 5
  Delay<PromWord, 2> a_line_;                // pipelined: the word after stages 3, 4
  std::vector<std::unique_ptr<Squarer>> sq_;             // sq1 .. sq<squarings>
  std::vector<std::unique_ptr<SplitSquarer>> split_sq_;  // pipelined: the same
  std::unique_ptr<Traced> traced_;                       // null: not traced
  std::unique_ptr<TracedPipe> traced_pipe_;              // pipelined and traced
};

}  // namespace brdf::sc
