# Benchmarks (Google Benchmark): not run by ctest; scripts/bench runs them.
if(NOT BRDF_BENCH)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(golden_bench golden_bench.cpp)
target_link_libraries(golden_bench PRIVATE brdf_golden benchmark::benchmark)
target_include_directories(golden_bench PRIVATE ${CMAKE_SOURCE_DIR}/tb/unit)  # plain_squarings.h
target_compile_options(golden_bench PRIVATE -O3)

