# Fuzz targets for every reader of outside input, and the CLI robustness
# tests (docs/robustness.md).
#
# With BRDF_FUZZ (clang; scripts/fuzz sets it) each target links libFuzzer;
# without it, the same source links replay_main.cpp, and ctest replays the
# committed corpus and every regression input through it with any compiler.
option(BRDF_FUZZ "Build the fuzz targets with libFuzzer (clang only; see scripts/fuzz)" OFF)
if(BRDF_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BRDF_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang")
endif()
# libFuzzer's coverage in the libraries that the in-process targets read
# with, so that it sees their branches, not only the targets' own. Nowhere
# else: a command-line target runs its tool as a child process, whose
# coverage libFuzzer cannot see, and the instrumentation made every compile
# a third slower and every sanitized test slower still.
set(fuzzed_libraries brdf_golden brdf_io brdf_wave)
if(TARGET brdf_render)
  list(APPEND fuzzed_libraries brdf_render)
endif()
if(BRDF_FUZZ)
  foreach(lib IN LISTS fuzzed_libraries)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()

add_library(brdf_cli_run STATIC cli_run.cpp)
target_include_directories(brdf_cli_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brdf_cli_run PUBLIC brdf_io PRIVATE brdf_common)

# Compiled once, linked into every target: the replay main (without
# BRDF_FUZZ) and the command-line target's body (cli_fuzz.cpp, whose tool a
# generated source of each target names).
if(NOT BRDF_FUZZ)
  add_library(brdf_fuzz_replay_main OBJECT replay_main.cpp)
endif()
add_library(brdf_cli_fuzz OBJECT cli_fuzz.cpp)
target_link_libraries(brdf_cli_fuzz PRIVATE brdf_cli_run)
if(BRDF_FUZZ)
  target_compile_options(brdf_cli_fuzz PRIVATE -fsanitize=fuzzer)
endif()

set(fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(fuzz_regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set(fuzz_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set(fuzz_open ${CMAKE_CURRENT_SOURCE_DIR}/open)

# brdf_fuzz_target(NAME SOURCES ... [LIBS ...] [DEPENDS ...]
#                   [SEEDS dir...] [TIME_SHARE K]):
# the executable fuzz_NAME, fed from corpus/NAME and the SEEDS folders (inputs
# the project keeps elsewhere, not copied here), the ctest fuzz.NAME.replay
# over those and regressions/NAME, and fuzz.NAME.open over open/NAME.
# scripts/fuzz reads the seed folders from fuzz_seeds/NAME in the build tree,
# and from fuzz_share/NAME the K of a target that fuzzes for 1/K of the time
# given (targets that split one target's budget).
function(brdf_fuzz_target name)
  cmake_parse_arguments(F "" "TIME_SHARE" "SOURCES;LIBS;DEPENDS;SEEDS" ${ARGN})
  if(F_TIME_SHARE)
    file(WRITE ${CMAKE_BINARY_DIR}/fuzz_share/${name} "${F_TIME_SHARE}\n")
  else()
    file(REMOVE ${CMAKE_BINARY_DIR}/fuzz_share/${name})
  endif()
  set(target fuzz_${name})
  if(BRDF_FUZZ)
    add_executable(${target} ${F_SOURCES})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${F_SOURCES})
    target_link_libraries(${target} PRIVATE brdf_fuzz_replay_main)
  endif()
  target_link_libraries(${target} PRIVATE brdf_cli_run ${F_LIBS})
  if(F_DEPENDS)
    add_dependencies(${target} ${F_DEPENDS})
  endif()
  set(inputs ${fuzz_corpus}/${name} ${F_SEEDS})
  list(JOIN F_SEEDS "\n" seeds)
  file(WRITE ${CMAKE_BINARY_DIR}/fuzz_seeds/${name} "${seeds}")
  if(EXISTS ${fuzz_regressions}/${name})
    list(APPEND inputs ${fuzz_regressions}/${name})
  endif()
  if(BRDF_FUZZ)
    # -runs=0: execute the given corpora once, fuzz nothing, write nothing.
    add_test(NAME fuzz.${name}.replay COMMAND ${target} -runs=0 ${inputs})
  else()
    add_test(NAME fuzz.${name}.replay COMMAND ${target} ${inputs})
  endif()
  set_tests_properties(fuzz.${name}.replay PROPERTIES LABELS fuzz)
  if(name MATCHES "^cli_")
    # A tool run per input: 2 to 9 s, sanitized (the order, tb/CMakeLists.txt).
    set_tests_properties(fuzz.${name}.replay PROPERTIES COST 5)
  endif()
  # Open findings (docs/robustness.md): passes while each input still fails.
  if(EXISTS ${fuzz_open}/${name} AND NOT BRDF_FUZZ)
    add_test(NAME fuzz.${name}.open COMMAND ${target} --open ${fuzz_open}/${name})
    set_tests_properties(fuzz.${name}.open PROPERTIES LABELS fuzz)
  endif()
  set_property(GLOBAL APPEND PROPERTY BRDF_FUZZ_TARGETS ${name})
endfunction()

# ---------------------------------------------------------------- readers
brdf_fuzz_target(prom SOURCES fuzz_prom.cpp LIBS nlohmann_json::nlohmann_json)
if(TARGET brdf_render)
  set(render_tests ${CMAKE_SOURCE_DIR}/tb/render/tests)
  # The two readers of scenes share one reader's fuzzing time (TIME_SHARE).
  brdf_fuzz_target(scene SOURCES fuzz_scene.cpp LIBS brdf_render TIME_SHARE 2
    SEEDS ${CMAKE_SOURCE_DIR}/model/render/scenes ${render_tests} ${render_tests}/bad)
  brdf_fuzz_target(mesh SOURCES fuzz_mesh.cpp LIBS brdf_render TIME_SHARE 2
    SEEDS ${CMAKE_SOURCE_DIR}/model/render/scenes/meshes ${render_tests}/meshes
          ${render_tests}/bad/meshes)
endif()
brdf_fuzz_target(wave SOURCES fuzz_wave.cpp LIBS brdf_wave)

# ---------------------------------------------------------------- command lines
# One target per tool, each running the real binary (cli_fuzz.cpp says why
# and what it checks); FIXTURES are copied into every run's directory.
set(rom_set ${BRDF_ROM_DIR}/a_coeffs.hex ${BRDF_ROM_DIR}/a_coeffs.json)
function(brdf_cli_fuzz tool)
  cmake_parse_arguments(F "" "" "FIXTURES" ${ARGN})
  if(NOT TARGET ${tool})
    message(STATUS "tb/fuzz: no target ${tool} (an option is off): its fuzz target is left out")
    return()
  endif()
  string(REPLACE "brdf-" "" short ${tool})
  list(JOIN F_FIXTURES "|" fixtures)
  set(named ${CMAKE_CURRENT_BINARY_DIR}/cli_target_${short}.cpp)
  file(GENERATE OUTPUT ${named} CONTENT
"// Generated by tb/fuzz/CMakeLists.txt: the tool fuzz_cli_${short} runs.
#include \"cli_fuzz_target.h\"
const brdf::fuzz::CliTarget brdf::fuzz::kCliTarget{\"$<TARGET_FILE:${tool}>\", \"${fixtures}\", $<IF:$<BOOL:${BRDF_SANITIZE}>,true,false>};
")
  brdf_fuzz_target(cli_${short} SOURCES ${named} DEPENDS ${tool} LIBS brdf_cli_fuzz)
  target_include_directories(fuzz_cli_${short} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()
brdf_cli_fuzz(brdf-promgen)
brdf_cli_fuzz(brdf-accuracy)
brdf_cli_fuzz(brdf-lockstep FIXTURES ${rom_set})
brdf_cli_fuzz(brdf-exhaustive FIXTURES ${rom_set})
brdf_cli_fuzz(brdf-vectors FIXTURES ${fuzz_fixtures}/stim.txt)
brdf_cli_fuzz(brdf-render FIXTURES ${CMAKE_SOURCE_DIR}/tb/render/tests/tiny.json)
brdf_cli_fuzz(brdf-figures FIXTURES ${rom_set} ${fuzz_fixtures}/fig3.csv)
brdf_cli_fuzz(brdf-methods)
brdf_cli_fuzz(brdf-vcddiff FIXTURES ${fuzz_fixtures}/a.vcd ${fuzz_fixtures}/b.vcd)

# The list scripts/fuzz runs.
get_property(all_fuzz GLOBAL PROPERTY BRDF_FUZZ_TARGETS)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/fuzz_targets.txt CONTENT "$<JOIN:${all_fuzz},\n>\n")

# ---------------------------------------------------------------- robustness
# Every tool against nonsense arguments, bad inputs, unwritable and full
# outputs, a second run and an interrupt (cli_robust_test.cpp). Not in a
# BRDF_FUZZ build: its tools carry the sanitizers and run slowly.
set(robust_tools promgen accuracy lockstep exhaustive vectors render figures methods vcddiff)
set(robust_ok ON)
foreach(t IN LISTS robust_tools)
  if(NOT TARGET brdf-${t})
    set(robust_ok OFF)
  endif()
endforeach()
if(robust_ok AND NOT BRDF_FUZZ)
  add_executable(cli_robust_tests cli_robust_test.cpp)
  target_link_libraries(cli_robust_tests PRIVATE brdf_cli_run Catch2::Catch2WithMain)
  set(defs BRDF_ROBUST_WORK="${CMAKE_CURRENT_BINARY_DIR}/robust"
           BRDF_FUZZ_FIXTURES="${fuzz_fixtures}" BRDF_SCENES="${CMAKE_SOURCE_DIR}/model/render/scenes"
           BRDF_RENDER_TESTS="${CMAKE_SOURCE_DIR}/tb/render/tests" BRDF_FST2VCD="${BRDF_FST2VCD}")
  foreach(t IN LISTS robust_tools)
    string(TOUPPER ${t} T)
    list(APPEND defs BRDF_TOOL_${T}="$<TARGET_FILE:brdf-${t}>")
    add_dependencies(cli_robust_tests brdf-${t})
  endforeach()
  # Tools of optional parts: their cases where they are built.
  foreach(t IN ITEMS vcdedit sc-exhaustive pow-exhaustive stability cost cost-rtl-paper meshgen
                     castbench)
    if(TARGET brdf-${t})
      string(TOUPPER ${t} T)
      string(REPLACE "-" "_" T ${T})
      list(APPEND defs BRDF_TOOL_${T}="$<TARGET_FILE:brdf-${t}>")
      add_dependencies(cli_robust_tests brdf-${t})
    endif()
  endforeach()
  target_compile_definitions(cli_robust_tests PRIVATE ${defs})
  catch_discover_tests(cli_robust_tests TEST_PREFIX "robust.")
endif()
