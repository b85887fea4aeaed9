# The checks of brdf-figures and brdf-methods (model/figures, tools/): the
# figures through the RTL, the committed fig3.csv, planted faults, bad CSV
# files and usage errors.
set(BRDF_FIGURES_DIR ${CMAKE_SOURCE_DIR}/docs/figures)
add_executable(figures_tests figures_test.cpp)
target_link_libraries(figures_tests PRIVATE brdf_methods brdf_golden Catch2::Catch2WithMain)
catch_discover_tests(figures_tests TEST_PREFIX "figures.")

set(expect ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake)
set(work ${CMAKE_CURRENT_BINARY_DIR}/out)

# Fig. 3 through the RTL (511 n at every cos code) is a minute a run under
# the sanitizers: that tree checks the committed figure and Fig. 2 instead,
# through the same code.
if(NOT BRDF_SANITIZE)
  # Fig. 3 through the RTL into the build tree, then the CSV checked.
  add_test(NAME figures.fig3_from_rtl
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
            "-DEXPECT_REGEX=fig3: 511 n, the RTL equals the golden model at every one;wrote .*fig3\\.png"
            -P ${expect} -- $<TARGET_FILE:brdf-figures> --only fig3 --out ${work})
  set_tests_properties(figures.fig3_from_rtl PROPERTIES FIXTURES_SETUP brdf_figures_fig3 COST 4)
  add_test(NAME figures.fig3_csv_checked
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
            "-DEXPECT_REGEX=n 2\\.\\.512, columns n,max_rel_err_double,max_rel_err_rtl;claim .* holds: worst 3\\.151 % \\(double, n = 512\\), 3\\.151 % \\(RTL, n = 511\\)"
            -P ${expect} -- $<TARGET_FILE:brdf-figures> --check-fig3 ${work}/fig3.csv)
  set_tests_properties(figures.fig3_csv_checked PROPERTIES FIXTURES_REQUIRED brdf_figures_fig3)
endif()

# The committed figure is the one the models give today.
add_test(NAME figures.committed_fig3_fresh
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=the RTL column equal to the golden datapath"
          -P ${expect} -- $<TARGET_FILE:brdf-figures> --check-fig3 ${BRDF_FIGURES_DIR}/fig3.csv)

# Planted faults: one PROM bit of the RTL's copy (the LSB, which leaves the
# figure as it is but not every output; bit 12, which moves the figure),
# and doctored CSV files.
function(fig3_fault_test name bit regex)
  add_test(NAME figures.fig3_catches_prom_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=fig3: at n=300 the RTL's worst relative error is ${regex}"
            -DEXPECT_STDERR_LINES=1
            -P ${expect} -- $<TARGET_FILE:brdf-figures> --only fig3 --no-png --fault-prom 300:${bit}
            --out ${work}/${name})
endfunction()
if(NOT BRDF_SANITIZE)
  fig3_fault_test(lsb_fault 0 ".*; at cos code [0-9]+ the RTL gives")
  fig3_fault_test(fault 12 "0\\.0311[0-9]+, the golden datapath's 0\\.0314")
endif()
add_test(NAME figures.fig3_bad_csv_setup
  COMMAND ${CMAKE_COMMAND} -DSRC=${BRDF_FIGURES_DIR}/fig3.csv -DOUT_DIR=${work}/bad
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_bad_csv.cmake)
set_tests_properties(figures.fig3_bad_csv_setup PROPERTIES FIXTURES_SETUP brdf_figures_bad_csv)
add_test(NAME figures.fig3_check_catches_wrong_value
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
          "-DEXPECT_REGEX=wrong_value\\.csv: line 101: max_rel_err_rtl is .*, the golden datapath gives"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- $<TARGET_FILE:brdf-figures> --check-fig3 ${work}/bad/wrong_value.csv)
add_test(NAME figures.fig3_check_refuses_wrong_header
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2
          "-DEXPECT_REGEX=wrong_header\\.csv: header: expected 'n,max_rel_err_double,max_rel_err_rtl'"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- $<TARGET_FILE:brdf-figures> --check-fig3 ${work}/bad/wrong_header.csv)
add_test(NAME figures.fig3_check_refuses_short_file
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=short\\.csv: rows: expected n 2\\.\\.512"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- $<TARGET_FILE:brdf-figures> --check-fig3 ${work}/bad/short.csv)
set_tests_properties(figures.fig3_check_catches_wrong_value figures.fig3_check_refuses_wrong_header
                     figures.fig3_check_refuses_short_file PROPERTIES FIXTURES_REQUIRED brdf_figures_bad_csv)

# Fig. 2a and 2b through the RTL, CSV only.
add_test(NAME figures.fig2_from_rtl
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=fig2: n=1000, [0-9]+ cos codes through the RTL;wrote .*fig2b\\.csv"
          -P ${expect} -- $<TARGET_FILE:brdf-figures> --only fig2 --no-png --out ${work}/fig2)

# Usage errors: one line, exit 2.
add_test(NAME figures.figures_help
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=--check-fig3"
          -P ${expect} -- $<TARGET_FILE:brdf-figures> --help)
add_test(NAME figures.figures_refuses_bad_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--fault-prom: expected ADDR:BIT" -DEXPECT_STDERR_LINES=1
          -P ${expect} -- $<TARGET_FILE:brdf-figures> --out ${work}/x --fault-prom 1024:0)
add_test(NAME figures.methods_refuses_bad_n
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--n-list: expected increasing n in 1\\.\\.1000" -DEXPECT_STDERR_LINES=1
          -P ${expect} -- $<TARGET_FILE:brdf-methods> --n-list 1,1001)

# The method table on a few n (every cos code each): every fixed-point
# version within its bound and monotonic, else exit 1.
add_test(NAME figures.methods_some_n
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=\\| quadratic \\+ 3 squarings \\| [0-9.]+ % \\([0-9]+\\) .* yes \\|;\\| 256-entry table"
          -P ${expect} -- $<TARGET_FILE:brdf-methods> --n-list 1,2,3,7,16,100,333,512,777,1000
          --out ${work}/methods)

# The timing diagram of brdf_stream's backpressure episode
# (docs/figures/stream_backpressure.svg, scripts/stream-figure): the
# committed figure is a fresh drawing of a fresh Icarus run, byte for byte,
# and the check bites on a figure with one value changed. The drawing
# refuses, in one line and exit 2, a VCD that is cut short, one with a
# change of an undeclared signal and one without the wrapper's signals.
find_program(BRDF_PYTHON3 python3)
if(BRDF_PYTHON3)
  set(stream_svg ${BRDF_FIGURES_DIR}/stream_backpressure.svg)
  set(draw ${BRDF_PYTHON3} ${CMAKE_SOURCE_DIR}/scripts/lib/stream_figure.py)
  if(BRDF_ICARUS)
    find_program(BRDF_IVERILOG iverilog REQUIRED)
    find_program(BRDF_VVP vvp REQUIRED)
    set(check_stream ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_SOURCE_DIR}/scripts/stream-figure
        -DIVERILOG=${BRDF_IVERILOG} -DVVP=${BRDF_VVP} -DPYTHON3=${BRDF_PYTHON3})
    add_test(NAME figures.committed_stream_backpressure_fresh
      COMMAND ${check_stream} -DFRESH=${work}/stream/stream_backpressure.svg -DCOMMITTED=${stream_svg}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_stream_figure.cmake)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${stream_svg})
    file(READ ${stream_svg} svg_text)
    string(REPLACE ">08b50<" ">08b51<" bad_svg "${svg_text}")
    if(bad_svg STREQUAL svg_text)
      message(FATAL_ERROR "${stream_svg}: no box '08b50' to plant a fault in")
    endif()
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/stream_backpressure_bad.svg "${bad_svg}")
    add_test(NAME figures.committed_stream_backpressure_check_bites
      COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
              "-DEXPECT_REGEX=stream_backpressure_bad\\.svg differs from a fresh drawing"
              -P ${expect} -- ${check_stream} -DFRESH=${work}/stream_bites/stream_backpressure.svg
              -DCOMMITTED=${CMAKE_CURRENT_BINARY_DIR}/stream_backpressure_bad.svg
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_stream_figure.cmake)
  endif()
  set(vcd_head "$timescale 1s $end\n$scope module stream_episode_tb $end\n$scope module dut $end\n")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_cut.vcd "${vcd_head}$var wire 1 ! clk_i\n")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_undeclared.vcd
       "${vcd_head}$var wire 1 ! clk_i $end\n$upscope $end\n$upscope $end\n$enddefinitions $end\n#0\n0!\n1%\n")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_signals.vcd
       "${vcd_head}$var wire 1 ! clk_i $end\n$upscope $end\n$upscope $end\n$enddefinitions $end\n#0\n0!\n#5\n1!\n")
  add_test(NAME figures.stream_figure_refuses_cut_vcd
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=^stream_figure: .*bad_cut\\.vcd: line 4: \\$var without its \\$end"
            -DEXPECT_STDERR_LINES=1
            -P ${expect} -- ${draw} ${CMAKE_CURRENT_BINARY_DIR}/bad_cut.vcd ${work}/bad_cut.svg)
  add_test(NAME figures.stream_figure_refuses_undeclared_signal
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2
            "-DEXPECT_REGEX=^stream_figure: .*bad_undeclared\\.vcd: line 10: value change for undeclared id code '%'"
            -DEXPECT_STDERR_LINES=1
            -P ${expect} -- ${draw} ${CMAKE_CURRENT_BINARY_DIR}/bad_undeclared.vcd ${work}/bad_undeclared.svg)
  add_test(NAME figures.stream_figure_refuses_missing_signals
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2
            "-DEXPECT_REGEX=^stream_figure: .*bad_signals\\.vcd: scope 'stream_episode_tb\\.dut' lacks rst_ni, s_valid_i"
            -DEXPECT_STDERR_LINES=1
            -P ${expect} -- ${draw} ${CMAKE_CURRENT_BINARY_DIR}/bad_signals.vcd ${work}/bad_signals.svg)
endif()
