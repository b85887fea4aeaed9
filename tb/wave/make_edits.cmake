# cmake -DGOLDEN=<golden rtl.vcd> -DVCDEDIT=<brdf-vcdedit> -DVCD2FST=<vcd2fst>
#       -DOUT_DIR=<dir> -P make_edits.cmake
# Writes the inputs of the waveform regression's own tests into OUT_DIR:
# deliberate changes of the golden that must fail (latency, one LSB, a
# renamed or missing signal), changes that must not (date, declaration
# order, identifier codes, FST), and bad files (empty, truncated, malformed,
# of unknown type).
foreach(v GOLDEN VCDEDIT VCD2FST OUT_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "make_edits.cmake: -D${v}=... expected")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}")

function(edit name)
  execute_process(COMMAND "${VCDEDIT}" "${GOLDEN}" "${OUT_DIR}/${name}.vcd" ${ARGN}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "brdf-vcdedit ${name}: ${err}")
  endif()
endfunction()

set(top TOP.brdf_block)
# One cycle more latency: every output 10 ns (one period) later.
edit(latency --delay ${top}.out_valid_o@10000 --delay ${top}.spec_o@10000
     --delay ${top}.range_err_o@10000)
# One LSB of one value: spec_o where it changes at cycle 25.
edit(lsb --flip ${top}.spec_o@250000)
edit(renamed --rename ${top}.mul1.sq_o=${top}.mul1.square_o)
edit(missing --drop ${top}.valid_q3)
edit(reordered --reverse)
edit(recoded --code-offset 5000 --minimal-values)

file(READ "${GOLDEN}" text)
# Another $date, nothing else touched.
string(REGEX REPLACE "\\$date[^$]*\\$end" "$date\n  Mon Jan  1 00:00:00 2024\n$end" dated "${text}")
if(dated STREQUAL text)
  message(FATAL_ERROR "${GOLDEN}: no $date section to replace")
endif()
file(WRITE "${OUT_DIR}/dated.vcd" "${dated}")

execute_process(COMMAND "${VCD2FST}" -v "${GOLDEN}" -f "${OUT_DIR}/golden.fst"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vcd2fst ${GOLDEN}: exit ${rc}")
endif()

# Bad input.
file(WRITE "${OUT_DIR}/empty.vcd" "")
string(FIND "${text}" "$enddefinitions" header_end)
math(EXPR cut "${header_end} / 2")
string(SUBSTRING "${text}" 0 ${cut} head)
file(WRITE "${OUT_DIR}/truncated_header.vcd" "${head}")
# Cut in the middle of a vector value: "b0101..." without its code.
string(LENGTH "${text}" length)
math(EXPR from "${length} / 2")
string(SUBSTRING "${text}" ${from} -1 rest)
string(FIND "${rest}" "\nb" value_start)
math(EXPR cut "${from} + ${value_start} + 5")
string(SUBSTRING "${text}" 0 ${cut} body)
file(WRITE "${OUT_DIR}/truncated.vcd" "${body}")
# A width that is not a number, on every 1-bit wire.
string(REGEX REPLACE "\\$var wire 1 " "$var wire one " malformed "${text}")
file(WRITE "${OUT_DIR}/malformed.vcd" "${malformed}")
file(WRITE "${OUT_DIR}/golden.txt" "${text}")
file(WRITE "${OUT_DIR}/garbage.fst" "not an FST file\n")
# An FST without its last byte (head: CMake writes no raw bytes).
file(SIZE "${OUT_DIR}/golden.fst" fst_size)
math(EXPR cut "${fst_size} - 1")
execute_process(COMMAND head -c ${cut} "${OUT_DIR}/golden.fst"
                OUTPUT_FILE "${OUT_DIR}/truncated.fst" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "head -c ${cut}: exit ${rc}")
endif()
