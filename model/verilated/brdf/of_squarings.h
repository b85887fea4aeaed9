#pragma once
// The Verilated class of a run-time Squarings k, for the benches that hold
// one class per k (M0 for k = 0 .. M3 for k = 3): f(std::common_type<Mk>{})
// with the class as the tag's ::type. Another k throws std::invalid_argument.
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "brdf/format.h"

namespace brdf::verilated {

template <typename M0, typename M1, typename M2, typename M3, typename F>
decltype(auto) with_class_of_squarings(int k, F&& f) {
  static_assert(fmt::kMaxSquarings == 3, "one class per k = 0..3");
  switch (k) {
    case 0:
      return f(std::common_type<M0>{});
    case 1:
      return f(std::common_type<M1>{});
    case 2:
      return f(std::common_type<M2>{});
    case 3:
      return f(std::common_type<M3>{});
    default:
      throw std::invalid_argument("RTL: squarings " + std::to_string(k) + "; expected 0.." +
                                  std::to_string(fmt::kMaxSquarings));
  }
}

// A Wrap<Mk> built from args for Squarings k, held as its base class.
template <typename Base, template <typename> class Wrap, typename M0, typename M1, typename M2,
          typename M3, typename... Args>
std::unique_ptr<Base> make_of_squarings(int k, const Args&... args) {
  return with_class_of_squarings<M0, M1, M2, M3>(k, [&](auto tag) -> std::unique_ptr<Base> {
    return std::make_unique<Wrap<typename decltype(tag)::type>>(args...);
  });
}

}  // namespace brdf::verilated
