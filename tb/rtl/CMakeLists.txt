# The RTL alone: lint and generic synthesis, for every Squarings.
get_property(BRDF_RTL_SOURCES GLOBAL PROPERTY BRDF_RTL_SOURCES)
set(BRDF_PROM_HEX ${BRDF_ROM_DIR}/a_coeffs.hex)

# Lint: every Verilator -Wall warning is an error; no waivers. rtl_lint is
# the paper's block, rtl_lint_k<K> the block with K squaring stages.
foreach(k 0 1 2 3)
  set(name rtl_lint_k${k})
  set(gen -GSquarings=${k})
  if(k EQUAL 0)
    set(name rtl_lint)
    set(gen)
  endif()
  add_test(NAME ${name}
    COMMAND verilator --lint-only -Wall -I${BRDF_RTL_DIR} --top-module brdf_block ${gen}
            ${BRDF_RTL_SOURCES}
  )
endforeach()

# A Squarings the block does not have leaves the outputs undriven: refused.
add_test(NAME rtl_lint_refuses_k4
  COMMAND verilator --lint-only -Wall -I${BRDF_RTL_DIR} --top-module brdf_block -GSquarings=4
          ${BRDF_RTL_SOURCES}
)
set_tests_properties(rtl_lint_refuses_k4 PROPERTIES WILL_FAIL TRUE)


if(NOT BRDF_SYNTH)
  return()
endif()
# Generic synthesis with the committed image: the RTL must elaborate and
# pass Yosys' design checks (no combinational loops, no multiple drivers,
# no undriven wires), for every Squarings (rtl_synth_yosys_k<K>).
foreach(k 0 1 2 3)
  set(name rtl_synth_yosys_k${k})
  set(image ${BRDF_ROM_DIR}/a_coeffs_k${k}.hex)
  if(k EQUAL 0)
    set(name rtl_synth_yosys)
    set(image ${BRDF_PROM_HEX})
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -E env BRDF_SYNTH=generic BRDF_SQUARINGS=${k} BRDF_PROM_FILE=${image}
            ${BRDF_YOSYS} -q -c ${BRDF_RTL_DIR}/synth.tcl
  )
  set_tests_properties(${name} PROPERTIES COST 4)  # seconds, for the order (tb/CMakeLists.txt)
endforeach()
