# The specification and what is built on it. Each folder one library; the
# user-facing programs are thin mains in tools/.

# The specification: the formats, a(n), the double model, the bit-exact
# fixed-point datapath and the squarings, with their error metrics. Pure
# arithmetic: no I/O, no third-party library.
add_library(brdf_golden
  golden/coeff.cpp
  golden/shading.cpp
  golden/prom.cpp
  golden/accuracy.cpp
  golden/error_sweep.cpp
  golden/squarings.cpp
  golden/pow_unit.cpp
  golden/seg_unit.cpp
)
target_include_directories(brdf_golden PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/golden>
                                                $<INSTALL_INTERFACE:include>)
if(BRDF_SANITIZE)
  # The squarings fit: double loops over fixed grids whose only inputs are
  # n <= 1000 and j <= 3, run at start-up by every check of a k > 0 model.
  # Instrumented, it took 6 of every such process's 7 s. Uninstrumented, with
  # libstdc++'s bounds checks; the plain build checks its results bit for bit.
  set_source_files_properties(golden/squarings.cpp golden/error_sweep.cpp PROPERTIES
    COMPILE_OPTIONS "-O3;-fno-sanitize=all;-D_GLIBCXX_ASSERTIONS")
endif()

# Other approximations of cos^n, for the comparisons of docs/accuracy.md.
add_library(brdf_methods methods/methods.cpp)
target_include_directories(brdf_methods PUBLIC methods)
target_link_libraries(brdf_methods PUBLIC brdf_golden)

# PROM image files: the image set in five formats, its JSON manifest with
# SHA-256, the checked loader, and atomic writes of output files.
add_library(brdf_io io/prom_image.cpp io/pow_image.cpp io/seg_image.cpp io/datapath.cpp io/sha256.cpp io/temp_files.cpp)
target_include_directories(brdf_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/io>
                                            $<INSTALL_INTERFACE:include>)
target_link_libraries(brdf_io PUBLIC brdf_golden PRIVATE nlohmann_json::nlohmann_json)
if(BRDF_SANITIZE)
  # The fuzzed tools hash every output they write: instrumented, SHA-256 of a
  # long waveform outlasts the fuzzer's timeout. Its vectors are tested in
  # the plain build.
  set_source_files_properties(io/sha256.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-sanitize=all")
endif()

# What every tool shares: the command-line helper, parallel_for and the
# running of other programs.
add_library(brdf_common common/cli.cpp common/process.cpp)
target_include_directories(brdf_common PUBLIC common)
target_link_libraries(brdf_common PUBLIC brdf_golden CLI11::CLI11 Threads::Threads)

add_subdirectory(systemc)
add_subdirectory(verilated)
add_subdirectory(wave)
add_subdirectory(render)
add_subdirectory(figures)
add_subdirectory(cost)
add_subdirectory(tools)
