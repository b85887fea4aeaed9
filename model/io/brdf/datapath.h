#pragma once
// The datapaths with RTL, described once: what each bench needs to know of
// a datapath to build, drive and check it. brdf-promgen --datapaths writes
// the same table for CMake (rtl/datapaths.cmake, committed, checked fresh by
// ctest), so the build and the C++ benches read one description.
//
// Adding a datapath: its entry in datapaths() (datapath.cpp), its RTL with
// its file list, and its golden model behind golden_of(); then
// scripts/update-generated, and the benches that take an id pick it up.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace brdf {

struct DatapathResult {
  uint32_t spec = 0;
  bool range_err = false;
};

// One configuration's golden model: the outputs of the raw n_i and cos_i bits.
using DatapathGolden = std::function<DatapathResult(uint32_t n_bits, uint32_t cos_bits)>;

struct Datapath {
  std::string id;         // "block", "stream", "pow", "seg"
  std::string top;        // the RTL's top module
  std::string file_list;  // its RTL, paths from the repository root
  std::string parameter;  // the RTL parameter that picks a configuration
  // Each configuration: the parameter's value, the latency (clock edges from
  // an accepted sample to its result, the pipeline empty before) and the
  // images or tables its RTL reads (paths from the repository root).
  struct Configuration {
    std::string value;
    int latency = 0;
    std::vector<std::string> images;
  };
  std::vector<Configuration> configurations;

  const Configuration& configuration(const std::string& value) const;  // throws if none
};

const std::vector<Datapath>& datapaths();
// A block configuration's value: "<k>" (Squarings = k), "<k>p" (and
// Pipeline = 1).
std::string block_configuration(int squarings, int pipeline);
// Throws std::invalid_argument naming the ids there are.
const Datapath& find_datapath(const std::string& id);

// The golden model of one configuration of a datapath (the stream wrapper's
// results are its block's).
DatapathGolden golden_of(const Datapath& d, const std::string& configuration);

// rtl/datapaths.cmake: the table as CMake variables, BRDF_DATAPATHS and
// BRDF_DATAPATH_<id>_{TOP,FILE_LIST,PARAMETER,CONFIGURATIONS,LATENCIES}.
std::string datapaths_cmake();

}  // namespace brdf
