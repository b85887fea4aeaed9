// The JSON files the stages of the sweep hand to the report (brdf-cost
// report): one per Verilated configuration (brdf-cost-rtl-<id>), one per
// place-and-route run (brdf-cost pnr), one of the golden methods (brdf-cost
// software). Reading one that is malformed throws InputError with one line:
// "<file>: <field>: expected ...".
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "code_accuracy.h"
#include "config.h"
#include "flow.h"

namespace brdf::cost {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes j to path atomically, creating its folder: empty, or why not.
std::string write_json(const std::string& path, const nlohmann::json& j);
// Before the work: creates path's folder and checks that write_json can
// write there (brdf::check_writable); empty, or why not. "" passes.
std::string check_json_output(const std::string& path);

nlohmann::json to_json(const HwConfig& c);
nlohmann::json to_json(const RangeAccuracy& r);
nlohmann::json to_json(const PnrFigures& f);

// where: "<file>: <path of the object>" for the messages.
HwConfig config_from_json(const nlohmann::json& j, const std::string& where);
RangeAccuracy range_from_json(const nlohmann::json& j, const std::string& where);
PnrFigures pnr_from_json(const nlohmann::json& j, const std::string& where);

// One place-and-route run as brdf-cost pnr writes it (JSON): the
// configuration, the device, the seeds asked for and each one's Fmax, the
// best seed and its figures, or why the design does not fit.
struct PnrRecord {
  HwConfig config;
  std::string device;
  double freq_target_mhz = 0.0;
  std::vector<int> seeds;    // asked for, increasing
  std::vector<SeedRun> runs;  // every seed placed: all of them, or none when it does not fit
  int best_seed = 0;          // 0 when it does not fit
  std::optional<PnrFigures> figures;
  std::string does_not_fit;
  double synth_seconds = 0.0, pnr_seconds = 0.0;
};
// The record of run_flow's result for c on d: no runs and best seed 0
// when it does not fit.
PnrRecord pnr_record(const HwConfig& c, const Device& d, const FlowOptions& o, const FlowResult& r);
nlohmann::json to_json(const PnrRecord& r);
// Checks what a run implies: the runs' seeds are those asked for, the best
// seed is the run of the highest Fmax (best_run) and its Fmax the figures'.
PnrRecord pnr_record_from_json(const nlohmann::json& j, const std::string& file);

// The parsed contents of a file; throws InputError when it cannot be read
// or is not JSON.
nlohmann::json read_json_file(const std::string& path);

// Typed fields; each throws InputError naming where.key.
double number_at(const nlohmann::json& j, const std::string& key, const std::string& where);
int integer_at(const nlohmann::json& j, const std::string& key, const std::string& where);
std::string string_at(const nlohmann::json& j, const std::string& key, const std::string& where);
bool bool_at(const nlohmann::json& j, const std::string& key, const std::string& where);
const nlohmann::json& object_at(const nlohmann::json& j, const std::string& key,
                                const std::string& where);
const nlohmann::json& array_at(const nlohmann::json& j, const std::string& key,
                               const std::string& where);

}  // namespace brdf::cost
