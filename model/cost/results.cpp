#include "results.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "brdf/prom_image.h"

namespace brdf::cost {

namespace {

void create_parent(const std::string& path) {
  std::error_code ec;  // a failure shows in the write that follows
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
}

}  // namespace

std::string check_json_output(const std::string& path) {
  if (path.empty()) return {};
  create_parent(path);
  return check_writable({path});
}

std::string write_json(const std::string& path, const nlohmann::json& j) {
  create_parent(path);
  return write_files_atomically({{path, j.dump(1) + "\n"}});
}

using nlohmann::json;

namespace {

const json& field(const json& j, const std::string& key, const std::string& where,
                  const char* expected) {
  if (!j.is_object() || !j.contains(key))
    throw InputError(where + "." + key + ": expected " + expected + ", missing");
  return j[key];
}

// j[key] when it is of the type is_type() checks for; else an InputError
// that names what was expected and what stands there.
const json& typed_field(const json& j, const std::string& key, const std::string& where,
                        const char* expected, bool (json::*is_type)() const noexcept) {
  const json& v = field(j, key, where, expected);
  if (!(v.*is_type)())
    throw InputError(where + "." + key + ": expected " + expected + ", got " + v.dump());
  return v;
}

json worst_json(const Worst& w) { return {{"value", w.value}, {"n", w.n}}; }

Worst worst_from(const json& j, const std::string& key, const std::string& where) {
  const json& o = object_at(j, key, where);
  Worst w;
  w.value = number_at(o, "value", where + "." + key);
  w.n = integer_at(o, "n", where + "." + key);
  if (!(w.value >= 0)) throw InputError(where + "." + key + ".value: expected a figure >= 0");
  return w;
}

}  // namespace

double number_at(const json& j, const std::string& key, const std::string& where) {
  return typed_field(j, key, where, "a number", &json::is_number).get<double>();
}

int integer_at(const json& j, const std::string& key, const std::string& where) {
  return typed_field(j, key, where, "an integer", &json::is_number_integer).get<int>();
}

std::string string_at(const json& j, const std::string& key, const std::string& where) {
  return typed_field(j, key, where, "a string", &json::is_string).get<std::string>();
}

bool bool_at(const json& j, const std::string& key, const std::string& where) {
  return typed_field(j, key, where, "true or false", &json::is_boolean).get<bool>();
}

const json& object_at(const json& j, const std::string& key, const std::string& where) {
  const json& v = field(j, key, where, "an object");
  if (!v.is_object()) throw InputError(where + "." + key + ": expected an object");
  return v;
}

const json& array_at(const json& j, const std::string& key, const std::string& where) {
  const json& v = field(j, key, where, "an array");
  if (!v.is_array()) throw InputError(where + "." + key + ": expected an array");
  return v;
}

json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  json j = json::parse(s.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw InputError(path + ": expected a JSON object, got no valid JSON");
  return j;
}

json to_json(const HwConfig& c) {
  return {{"id", c.id},         {"k", c.k},           {"cos_frac", c.cos_frac},
          {"a_word", c.a_word}, {"a_frac", c.a_frac}, {"out_bits", c.out_bits()},
          {"design", design_name(c.design)}, {"pow_id", c.pow_id},
          {"pipeline", c.pipeline},   {"out_reg", c.out_reg}};
}

HwConfig config_from_json(const json& j, const std::string& where) {
  // HwConfig's members in order, read in that order.
  HwConfig c{string_at(j, "id", where), integer_at(j, "k", where),
             integer_at(j, "cos_frac", where), integer_at(j, "a_word", where),
             integer_at(j, "a_frac", where), Design::kBlock, {}};
  const std::string design = string_at(j, "design", where);
  if (design == "stream")
    c.design = Design::kStream;
  else if (design == "pow")
    c.design = Design::kPow, c.pow_id = string_at(j, "pow_id", where);
  else if (design == "seg")
    c.design = Design::kSeg;
  else if (design != "block")
    throw InputError(where + ".design: expected block, stream, pow or seg, got '" + design + "'");
  c.pipeline = integer_at(j, "pipeline", where);
  c.out_reg = bool_at(j, "out_reg", where);
  if (const std::string why = check_config(c); !why.empty()) throw InputError(where + ": " + why);
  return c;
}

json to_json(const RangeAccuracy& r) {
  json steps = json::object();
  for (const auto& [n, s] : r.max_step) steps[std::to_string(n)] = s;
  return {{"ns", r.ns},
          {"rel_512", worst_json(r.rel_512)},
          {"rel_1000", worst_json(r.rel_1000)},
          {"abs", worst_json(r.abs)},
          {"rel_rounded_512", worst_json(r.rel_rounded_512)},
          {"rel_rounded_1000", worst_json(r.rel_rounded_1000)},
          {"monotonic", r.monotonic},
          {"first_drop_n", r.first_drop_n},
          {"first_drop_code", r.first_drop_code},
          {"max_step", steps}};
}

RangeAccuracy range_from_json(const json& j, const std::string& where) {
  RangeAccuracy r;
  for (const json& n : array_at(j, "ns", where)) {
    if (!n.is_number_integer() || n.get<int>() < fmt::kNMin || n.get<int>() > fmt::kNMax ||
        (!r.ns.empty() && n.get<int>() <= r.ns.back()))
      throw InputError(where + ".ns: expected increasing n in 1..1000, got " + n.dump());
    r.ns.push_back(n.get<int>());
  }
  if (r.ns.empty()) throw InputError(where + ".ns: expected at least one n");
  r.rel_512 = worst_from(j, "rel_512", where);
  r.rel_1000 = worst_from(j, "rel_1000", where);
  r.abs = worst_from(j, "abs", where);
  r.rel_rounded_512 = worst_from(j, "rel_rounded_512", where);
  r.rel_rounded_1000 = worst_from(j, "rel_rounded_1000", where);
  r.monotonic = bool_at(j, "monotonic", where);
  r.first_drop_n = integer_at(j, "first_drop_n", where);
  r.first_drop_code = integer_at(j, "first_drop_code", where);
  for (const auto& [n, s] : object_at(j, "max_step", where).items()) {
    if (!s.is_number() || n.empty() || n.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(where + ".max_step." + n + ": expected n: a number");
    r.max_step[std::stoi(n)] = s.get<double>();
  }
  return r;
}

json to_json(const PnrFigures& f) {
  return {{"clock", f.clock}, {"fmax_mhz", f.fmax_mhz},         {"lc", f.lc},
          {"dsp", f.dsp},     {"lc_available", f.lc_available}, {"ram", f.ram}};
}

PnrFigures pnr_from_json(const json& j, const std::string& where) {
  // PnrFigures's members in order, read in that order.
  const PnrFigures f{string_at(j, "clock", where), number_at(j, "fmax_mhz", where),
                     integer_at(j, "lc", where),   integer_at(j, "lc_available", where),
                     integer_at(j, "dsp", where),  integer_at(j, "ram", where)};
  if (!(f.fmax_mhz > 0)) throw InputError(where + ".fmax_mhz: expected a frequency above 0");
  if (f.lc <= 0) throw InputError(where + ".lc: expected a count above 0");
  return f;
}

PnrRecord pnr_record(const HwConfig& c, const Device& d, const FlowOptions& o,
                     const FlowResult& r) {
  const bool fits = r.does_not_fit.empty();
  // PnrRecord's members in order.
  return {c,
          d.id,
          o.freq_mhz,
          o.seeds,
          fits ? r.runs : std::vector<SeedRun>{},
          fits ? r.best_seed : 0,
          r.pnr,
          r.does_not_fit,
          r.synth_seconds,
          r.pnr_seconds};
}

json to_json(const PnrRecord& r) {
  json runs = json::array();
  for (const SeedRun& s : r.runs)
    runs.push_back({{"seed", s.seed}, {"fmax_mhz", s.fmax_mhz}, {"seconds", s.seconds}});
  return {{"tool", "brdf-cost pnr"},
          {"config", to_json(r.config)},
          {"device", r.device},
          {"freq_target_mhz", r.freq_target_mhz},
          {"seeds", r.seeds},
          {"runs", runs},
          {"best_seed", r.best_seed},
          {"figures", r.figures ? to_json(*r.figures) : json()},
          {"does_not_fit", r.does_not_fit},
          {"synth_seconds", r.synth_seconds},
          {"pnr_seconds", r.pnr_seconds}};
}

namespace {

std::vector<SeedRun> runs_from(const json& j, const std::string& file) {
  std::vector<SeedRun> runs;
  for (const json& s : array_at(j, "runs", file)) {
    const std::string where = file + ": runs[" + std::to_string(runs.size()) + "]";
    runs.push_back({integer_at(s, "seed", where), number_at(s, "fmax_mhz", where),
                    number_at(s, "seconds", where)});
    if (!(runs.back().fmax_mhz > 0))
      throw InputError(where + ".fmax_mhz: expected a frequency above 0");
  }
  return runs;
}

}  // namespace

PnrRecord pnr_record_from_json(const json& j, const std::string& file) {
  PnrRecord r;
  r.config = config_from_json(object_at(j, "config", file), file + ": config");
  r.device = string_at(j, "device", file);
  r.freq_target_mhz = number_at(j, "freq_target_mhz", file);
  for (const json& s : array_at(j, "seeds", file)) {
    if (!s.is_number_integer() || s.get<int>() < 1 || (!r.seeds.empty() && s.get<int>() <= r.seeds.back()))
      throw InputError(file + ": seeds: expected increasing seeds above 0, got " + s.dump());
    r.seeds.push_back(s.get<int>());
  }
  if (r.seeds.empty()) throw InputError(file + ": seeds: expected at least one seed");
  r.runs = runs_from(j, file);
  r.best_seed = integer_at(j, "best_seed", file);
  r.does_not_fit = string_at(j, "does_not_fit", file);
  r.synth_seconds = number_at(j, "synth_seconds", file);
  r.pnr_seconds = number_at(j, "pnr_seconds", file);
  if (!r.does_not_fit.empty()) return r;
  r.figures = pnr_from_json(object_at(j, "figures", file), file + ": figures");
  std::vector<int> ran;
  for (const SeedRun& s : r.runs) ran.push_back(s.seed);
  if (ran != r.seeds)
    throw InputError(file + ": runs: expected one run per seed of seeds, in their order");
  const SeedRun& best = r.runs[best_run(r.runs)];
  if (r.best_seed != best.seed || r.figures->fmax_mhz != best.fmax_mhz)
    throw InputError(file + ": best_seed: expected the seed of the highest Fmax, " +
                     std::to_string(best.seed) + ", with figures.fmax_mhz its Fmax");
  return r;
}

}  // namespace brdf::cost
