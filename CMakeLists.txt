cmake_minimum_required(VERSION 3.25)
project(brdf_block VERSION 1.0.0 LANGUAGES C CXX)

# Debian's SystemC 2.3.4 is built as C++17: C++20 fails to link.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every executable of the project lands in build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The block, both models and the core checks need only Verilator, SystemC and
# Catch2 (with CLI11 and nlohmann_json, header-only). The parts that need
# other tools are options, off by default; the scripts turn them all on
# (scripts/lib/configure.sh).
option(BRDF_ICARUS "The RTL under Icarus Verilog against Verilator (iverilog)" OFF)
option(BRDF_SYNTH "Yosys synthesis checks and iCE40 resource targets (yosys)" OFF)
option(BRDF_RENDER "The scene renderer (libpng)" OFF)
option(BRDF_BENCH "The benchmarks (Google Benchmark)" OFF)
option(BRDF_COST "The cost sweep: synthesis, place and route, benchmarks (yosys, nextpnr-ice40, Google Benchmark)" OFF)

find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT})
find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
include(Catch)

add_compile_options(-Wall -Wextra)

# scripts/test-sanitized builds a second tree with these on and runs ctest.
option(BRDF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(BRDF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

# libquadmath, for the tests that check against __float128. clang (the
# sanitized build) uses GCC's library but does not search GCC's own include
# directory, where quadmath.h lives: that header alone is copied for it.
add_library(brdf_quadmath INTERFACE)
target_link_libraries(brdf_quadmath INTERFACE quadmath)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  execute_process(COMMAND gcc -print-file-name=include OUTPUT_VARIABLE gcc_include
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT EXISTS "${gcc_include}/quadmath.h")
    message(FATAL_ERROR "quadmath.h: not in GCC's include directory '${gcc_include}' (apt-get install g++)")
  endif()
  file(COPY ${gcc_include}/quadmath.h ${gcc_include}/quadmath_weak.h
       DESTINATION ${CMAKE_BINARY_DIR}/quadmath)
  target_include_directories(brdf_quadmath SYSTEM INTERFACE ${CMAKE_BINARY_DIR}/quadmath)
endif()

# Where the committed PROM images and RTL live, for harnesses and tests.
set(BRDF_ROM_DIR ${CMAKE_SOURCE_DIR}/rom)
set(BRDF_RTL_DIR ${CMAKE_SOURCE_DIR}/rtl)
# The datapaths with RTL (their tops, file lists, configurations and
# latencies), generated from model/io/brdf/datapath.h: the one description
# the build's benches read, as the C++ ones read brdf/datapath.h.
include(${BRDF_RTL_DIR}/datapaths.cmake)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BRDF_RTL_DIR}/datapaths.cmake)

enable_testing()
add_subdirectory(rtl)
add_subdirectory(model)
add_subdirectory(tb)
include(model/install.cmake)  # cmake --install: the models, the RTL, the images
