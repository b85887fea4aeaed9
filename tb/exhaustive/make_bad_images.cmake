# cmake -DSRC=<good .hex> -DOUT_DIR=<dir> -P make_bad_images.cmake
# Writes to OUT_DIR, from a good image, images that must be refused, each
# with a manifest whose SHA-256 is that of the bad image (the rest of the
# manifest copied), so that only the intended check fails:
#   short.hex   the last word missing
#   wrong.hex   word 3 changed by a few LSBs: well-formed, but not prom_table()
# and no missing.hex at all.
get_filename_component(src_dir "${SRC}" DIRECTORY)
get_filename_component(src_name "${SRC}" NAME_WE)
file(READ "${SRC}" hex)
file(READ "${src_dir}/${src_name}.json" manifest)
file(MAKE_DIRECTORY "${OUT_DIR}")
file(REMOVE "${OUT_DIR}/missing.hex" "${OUT_DIR}/missing.json")

function(write_image name contents)
  string(SHA256 sha "${contents}")
  string(REGEX REPLACE "(\"hex\"[^}]*\"sha256\": *\")[0-9a-f]+" "\\1${sha}" m "${manifest}")
  if(m STREQUAL manifest)
    message(FATAL_ERROR "${src_dir}/${src_name}.json: no files.hex.sha256 field to replace")
  endif()
  file(WRITE "${OUT_DIR}/${name}.hex" "${contents}")
  file(WRITE "${OUT_DIR}/${name}.json" "${m}")
endfunction()

string(REGEX REPLACE "[0-9a-fA-F]+\n$" "" short "${hex}")
write_image(short "${short}")

string(REGEX MATCHALL "[^\n]+\n" lines "${hex}")
list(GET lines 3 word)
string(REGEX REPLACE "[0-9a-f]\n$" "" head "${word}")
string(REGEX MATCH "[0-9a-f]\n$" tail "${word}")
if(tail STREQUAL "8\n")
  set(tail "0\n")
else()
  set(tail "8\n")
endif()
list(REMOVE_AT lines 3)
list(INSERT lines 3 "${head}${tail}")
string(REPLACE ";" "" wrong "${lines}")
write_image(wrong "${wrong}")
