# cmake -DSRC_DIR=<rom/pow> -DOUT_DIR=<dir> -DCONFIG=<id> -P make_bad_pow_tables.cmake
# Writes three copies of the pow unit's tables (docs/pow.md) under OUT_DIR
# that must be refused, each with the manifest's SHA-256 of the bad table
# made to match, so that only the intended check fails:
#   missing/  no <id>_log2.hex
#   short/    <id>_log2.hex without its last word
#   wrong/    a word of <id>_log2.hex (segment 3) changed in its lowest digit:
#             well-formed, but not pow_tables()
file(GLOB files ${SRC_DIR}/*)
foreach(kind missing short wrong)
  file(REMOVE_RECURSE ${OUT_DIR}/${kind})
  file(MAKE_DIRECTORY ${OUT_DIR}/${kind})
  file(COPY ${files} DESTINATION ${OUT_DIR}/${kind})
endforeach()
file(REMOVE ${OUT_DIR}/missing/${CONFIG}_log2.hex)
file(READ ${SRC_DIR}/${CONFIG}_log2.hex hex)
file(READ ${SRC_DIR}/${CONFIG}.json manifest)

function(write_table kind contents)
  file(SHA256 ${SRC_DIR}/${CONFIG}_log2.hex old_sha)
  string(SHA256 sha "${contents}")
  string(REPLACE "${old_sha}" "${sha}" m "${manifest}")
  if(m STREQUAL manifest)
    message(FATAL_ERROR "${SRC_DIR}/${CONFIG}.json: no log2.sha256 field to replace")
  endif()
  file(WRITE ${OUT_DIR}/${kind}/${CONFIG}_log2.hex "${contents}")
  file(WRITE ${OUT_DIR}/${kind}/${CONFIG}.json "${m}")
endfunction()

string(REGEX REPLACE "[0-9a-f]+\n$" "" short "${hex}")
write_table(short "${short}")

string(REGEX MATCHALL "[^\n]+\n" lines "${hex}")
list(GET lines 3 word)
string(REGEX REPLACE "[0-9a-f]\n$" "" head "${word}")
string(REGEX MATCH "[0-9a-f]\n$" tail "${word}")
if(tail STREQUAL "1\n")
  set(tail "0\n")
else()
  set(tail "1\n")
endif()
list(REMOVE_AT lines 3)
list(INSERT lines 3 "${head}${tail}")
string(REPLACE ";" "" wrong "${lines}")
write_table(wrong "${wrong}")
