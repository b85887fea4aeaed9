# What accuracy costs in time: the configuration sweep (scripts/cost).
#   brdf-cost            configurations, golden accuracy, place and route, report
#                        (its main in tools/)
#   brdf-cost-rtl-<id>   one Verilated build per block, pow or seg line of configs.txt: latency,
#                        accuracy from the RTL's output, Verilator cycles/s
#   brdf-cost-bench      software ns per evaluation of every method (Google Benchmark)
if(NOT BRDF_COST)
  return()
endif()
find_package(benchmark REQUIRED)
find_program(BRDF_COST_GNUPLOT gnuplot)
if(NOT BRDF_COST_GNUPLOT)
  set(BRDF_COST_GNUPLOT gnuplot)  # the report then fails saying so
endif()

set(configs ${CMAKE_CURRENT_SOURCE_DIR}/configs.txt)
# The timing harness of every design, and its shell beside it.
set(harness ${CMAKE_CURRENT_SOURCE_DIR}/brdf_timing_harness.v)
set(harness_shell ${CMAKE_CURRENT_SOURCE_DIR}/brdf_timing_shell.v)
# A new configuration re-runs CMake.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${configs})

add_library(brdf_cost STATIC
  config.cpp code_accuracy.cpp flow.cpp precision.cpp report.cpp results.cpp software.cpp)
target_include_directories(brdf_cost PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/model/figures)
target_link_libraries(brdf_cost PUBLIC brdf_golden brdf_methods brdf_io brdf_plot brdf_common nlohmann_json::nlohmann_json
                      Threads::Threads)

add_executable(brdf-cost-bench cost_bench.cpp)
target_link_libraries(brdf-cost-bench PRIVATE brdf_cost benchmark::benchmark)

# One Verilated block per configuration. ctest needs only the first; the
# others exist with BRDF_COST_ALL_CONFIGS, which scripts/cost turns on for a
# full sweep (brdf-cost-rtl-all builds them). Off, their verilations, which
# CMake runs even for targets excluded from the build, are not run at all.
option(BRDF_COST_ALL_CONFIGS "A Verilated block for every cost configuration, not only the first" OFF)
file(STRINGS ${configs} config_lines REGEX "^[ \t]*[A-Za-z0-9_]+[ \t]")
add_custom_target(brdf-cost-rtl-all)
set(first_config "")
foreach(line IN LISTS config_lines)
  string(REGEX REPLACE "#.*" "" line "${line}")
  string(REGEX MATCHALL "[^ \t]+" f "${line}")
  # The keys (pipeline=P, outreg=0|1; brdf-cost checks them) apart from the
  # columns; the last pipeline= (".*" first).
  set(pipeline 0)
  if(line MATCHES ".*[ \t]pipeline=([^ \t]*)")
    set(pipeline ${CMAKE_MATCH_1})
  endif()
  list(FILTER f EXCLUDE REGEX "=")
  list(LENGTH f nf)
  # A rival's row: "id pow POW_ID", the Verilated brdf_pow of that
  # configuration (rtl_pow_cost.cpp), or "id seg", the Verilated brdf_seg
  # (rtl_seg_cost.cpp).
  if(nf EQUAL 2 OR nf EQUAL 3)
    list(GET f 0 id)
    list(GET f 1 design)
    if(nf EQUAL 3 AND design STREQUAL "pow")
      list(GET f 2 pow_id)
    elseif(NOT (nf EQUAL 2 AND design STREQUAL "seg"))
      message(FATAL_ERROR "${configs}: expected 'id pow POW_ID' or 'id seg', got '${line}'")
    endif()
    if(NOT BRDF_COST_ALL_CONFIGS)
      continue()
    endif()
    set(target brdf-cost-rtl-${id})
    add_executable(${target} EXCLUDE_FROM_ALL rtl_${design}_cost.cpp)
    add_dependencies(brdf-cost-rtl-all ${target})
    target_link_libraries(${target} PRIVATE brdf_cost brdf_common brdf_io)
    target_compile_definitions(${target} PRIVATE BRDF_COST_ID="${id}")
    if(design STREQUAL "pow")
      target_compile_definitions(${target} PRIVATE BRDF_COST_POW_ID="${pow_id}")
      brdf_verilate_pow(${target} CONFIG ${pow_id} PREFIX Vbrdf_pow)
    else()
      brdf_verilate_seg(${target} PREFIX Vbrdf_seg)
    endif()
    continue()
  endif()
  if(NOT nf EQUAL 5 AND NOT nf EQUAL 6)
    message(FATAL_ERROR "${configs}: expected 'id squarings cos_frac a_word a_frac [design] [pipeline=P] [outreg=0|1]', got '${line}'")
  endif()
  # A stream row places and routes brdf_stream; its figures of accuracy
  # are its block's (config.h), so it has no Verilated build.
  if(nf EQUAL 6)
    list(GET f 5 design)
    if(NOT design STREQUAL "block")
      continue()
    endif()
  endif()
  list(GET f 0 id)
  list(GET f 1 k)
  list(GET f 2 cos_frac)
  list(GET f 3 a_word)
  list(GET f 4 a_frac)
  if(first_config STREQUAL "")
    set(first_config ${id})
  endif()
  math(EXPR cos_w "${cos_frac} + 2")
  math(EXPR out_w "${cos_frac} + 1")
  set(target brdf-cost-rtl-${id})
  if(id STREQUAL first_config)
    add_executable(${target} rtl_cost.cpp)
  elseif(BRDF_COST_ALL_CONFIGS)
    add_executable(${target} EXCLUDE_FROM_ALL rtl_cost.cpp)
  else()
    continue()
  endif()
  add_dependencies(brdf-cost-rtl-all ${target})
  target_link_libraries(${target} PRIVATE brdf_cost brdf_common)
  target_compile_definitions(${target} PRIVATE
    BRDF_COST_ID="${id}" BRDF_COST_K=${k} BRDF_COST_COS_FRAC=${cos_frac}
    BRDF_COST_A_WORD=${a_word} BRDF_COST_A_FRAC=${a_frac} BRDF_COST_PIPELINE=${pipeline})
  # Pipeline only when set, as the timing harness passes it: an RTL without
  # the parameter builds as before.
  set(pipeline_arg "")
  if(NOT pipeline STREQUAL "0")
    set(pipeline_arg -GPipeline=${pipeline})
  endif()
  # The driver loads the PROM at run time: every configuration its own image.
  brdf_verilate_block(${target}
    VERILATOR_ARGS -GCosW=${cos_w} -GAW=${a_word} -GAFrac=${a_frac} -GOutW=${out_w}
                   -GSquarings=${k} ${pipeline_arg})
endforeach()


# For the tests (tb/cost) and the tool (tools/).
set(BRDF_COST_CONFIGS ${configs} CACHE INTERNAL "")
set(BRDF_COST_HARNESS ${harness} CACHE INTERNAL "")
set(BRDF_COST_HARNESS_SHELL ${harness_shell} CACHE INTERNAL "")
set(BRDF_COST_FIRST_CONFIG ${first_config} CACHE INTERNAL "")
set(BRDF_COST_PLOT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/plots CACHE INTERNAL "")
