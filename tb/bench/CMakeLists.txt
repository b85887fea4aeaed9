# Benchmarks (Google Benchmark): not run by ctest; scripts/bench runs them.
find_package(benchmark REQUIRED)
add_executable(golden_bench golden_bench.cpp)
target_link_libraries(golden_bench PRIVATE brdf_golden benchmark::benchmark)
target_compile_options(golden_bench PRIVATE -O3)

# Software ns per evaluation of every method, for the cost report (scripts/cost).
add_executable(brdf-cost-bench cost_bench.cpp)
target_link_libraries(brdf-cost-bench PRIVATE brdf_cost benchmark::benchmark)
