// The PROM backdoor of the Verilator benches: they write the checked image
// (and, for a planted fault, a corrupted word) straight into the RTL's PROM
// memory (model/verilated/prom_backdoor.vlt), since $readmemh's PromFile is fixed
// when Verilating while the image is chosen per run.
//
// The netlists of the mutation run (docs/mutation.md) are flattened by
// Yosys, with the committed image built in: they have no such memory, and
// only a build made for them (BRDF_RTL_MUTANTS) may lack the backdoor.
#pragma once

#include <type_traits>
#include <utility>
#include <vector>

namespace brdf::harness {

template <typename Root, typename = void>
struct HasPromBackdoor : std::false_type {};
template <typename Root>
struct HasPromBackdoor<
    Root, std::void_t<decltype(std::declval<Root&>().brdf_block__DOT__prom_a__DOT__mem)>>
    : std::true_type {};

// Writes words[0 .. depth) into the PROM of the Verilated model m. Returns
// false, writing nothing, for a netlist without the backdoor.
template <typename Model>
bool write_prom(Model& m, const std::vector<uint32_t>& words, int depth) {
  using Root = std::remove_pointer_t<decltype(m.rootp)>;
  if constexpr (HasPromBackdoor<Root>::value) {
    auto& mem = m.rootp->brdf_block__DOT__prom_a__DOT__mem;
    for (int a = 0; a < depth; ++a) mem[a] = words[a];
    return true;
  } else {
#ifndef BRDF_RTL_MUTANTS
    static_assert(HasPromBackdoor<Root>::value, "the Verilated brdf_block has no PROM backdoor");
#endif
    return false;
  }
}

}  // namespace brdf::harness
