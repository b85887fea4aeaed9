// The DPI function the RTL mutant wrappers (tb/mutation/rtl_mutants.sh,
// brdf_block_kK.v) call once at time 0: the mutant to activate, from the
// environment variable BRDF_MUTANT, 0 (the unmutated design) when unset.
// A bad value stops the run rather than silently testing mutant 0.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "svdpi.h"

extern "C" int brdf_mutant_select() {
  const char* s = std::getenv("BRDF_MUTANT");
  if (s == nullptr) return 0;
  const size_t len = std::strlen(s);
  bool ok = len >= 1 && len <= 3;
  for (size_t i = 0; ok && i < len; ++i) ok = s[i] >= '0' && s[i] <= '9';
  const int value = ok ? std::atoi(s) : -1;
  if (value < 0 || value > 255) {
    std::fprintf(stderr, "BRDF_MUTANT='%s': expected an integer 0..255\n", s);
    std::exit(2);
  }
  return value;
}
