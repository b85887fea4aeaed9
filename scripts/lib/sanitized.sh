# Sourced by scripts/test-sanitized and scripts/fuzz: the one sanitized build
# tree, build-fuzz/. clang with AddressSanitizer and UndefinedBehaviorSanitizer
# everywhere, and the libFuzzer targets of tb/fuzz, whose readers' libraries
# carry libFuzzer's coverage (tb/fuzz/CMakeLists.txt). The same binaries
# serve the sanitized test run and the fuzzing, so CI compiles the project
# twice, not three times.
#
# It holds the project's own C++: the block, both models, every harness and
# tool but the cost sweep. Left out are the optional parts whose checks run
# other programs (Icarus, Yosys, nextpnr) or only time things (benchmarks,
# the cost sweep): the plain build runs them, and sanitizing them would
# double CI's compile time for little of our code (docs/robustness.md).
BRDF_SANITIZED_BUILD=${BRDF_ROOT:?}/build-fuzz

brdf_configure_sanitized() {
  [ -f "${BRDF_SANITIZED_BUILD}/build.ninja" ] && return 0
  cmake -S "${BRDF_ROOT}" -B "${BRDF_SANITIZED_BUILD}" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DBRDF_SANITIZE=ON -DBRDF_FUZZ=ON -DBRDF_RENDER=ON -DBRDF_MUTATION_TESTS=OFF >/dev/null
}

# Any sanitizer report ends the process with a failure.
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1
export UBSAN_OPTIONS=abort_on_error=1:halt_on_error=1:print_stacktrace=1
