# cmake -DSRC=<good .hex> [-DMANIFEST=<its .json>] -DOUT_DIR=<dir> -DDIGIT=<hex digit>
#       [-DLAYOUT=files|dirs] -P make_bad_images.cmake
# Writes, from a good image (the block's PROM image, a table of the pow
# unit), images that must be refused, each with a manifest whose SHA-256 of
# the image is that of the bad one (the rest of the manifest copied), so
# that only the intended check fails:
#   short   the last word missing
#   wrong   word 3 with its lowest hex digit DIGIT (0 where it is DIGIT
#           already): well-formed, but not the table its tool computes
#   missing no image at all
# MANIFEST defaults to SRC with .json for .hex. LAYOUT files (the default)
# writes OUT_DIR/short.hex, short.json, wrong.hex and wrong.json (and no
# missing.hex); LAYOUT dirs writes OUT_DIR/short/, wrong/ and missing/, each
# a copy of SRC's directory with the bad image (none in missing/) and its
# manifest, under their own names.
foreach(v SRC OUT_DIR DIGIT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "make_bad_images.cmake: -D${v}=... expected")
  endif()
endforeach()
get_filename_component(src_dir "${SRC}" DIRECTORY)
get_filename_component(src_file "${SRC}" NAME)
if(NOT DEFINED MANIFEST)
  string(REGEX REPLACE "\\.hex$" ".json" MANIFEST "${SRC}")
endif()
get_filename_component(manifest_file "${MANIFEST}" NAME)
if(NOT DEFINED LAYOUT)
  set(LAYOUT files)
endif()
file(READ "${SRC}" hex)
file(READ "${MANIFEST}" manifest)
file(SHA256 "${SRC}" old_sha)

if(LAYOUT STREQUAL "files")
  file(MAKE_DIRECTORY "${OUT_DIR}")
  file(REMOVE "${OUT_DIR}/missing.hex" "${OUT_DIR}/missing.json")
elseif(LAYOUT STREQUAL "dirs")
  file(GLOB src_files "${src_dir}/*")
  foreach(kind missing short wrong)
    file(REMOVE_RECURSE "${OUT_DIR}/${kind}")
    file(MAKE_DIRECTORY "${OUT_DIR}/${kind}")
    file(COPY ${src_files} DESTINATION "${OUT_DIR}/${kind}")
  endforeach()
  file(REMOVE "${OUT_DIR}/missing/${src_file}")
else()
  message(FATAL_ERROR "make_bad_images.cmake: LAYOUT: expected files or dirs, got '${LAYOUT}'")
endif()

function(write_image kind contents)
  string(SHA256 sha "${contents}")
  string(REPLACE "${old_sha}" "${sha}" m "${manifest}")
  if(m STREQUAL manifest)
    message(FATAL_ERROR "${MANIFEST}: no SHA-256 of ${src_file} to replace")
  endif()
  if(LAYOUT STREQUAL "files")
    file(WRITE "${OUT_DIR}/${kind}.hex" "${contents}")
    file(WRITE "${OUT_DIR}/${kind}.json" "${m}")
  else()
    file(WRITE "${OUT_DIR}/${kind}/${src_file}" "${contents}")
    file(WRITE "${OUT_DIR}/${kind}/${manifest_file}" "${m}")
  endif()
endfunction()

string(REGEX REPLACE "[0-9a-fA-F]+\n$" "" short "${hex}")
write_image(short "${short}")

string(REGEX MATCHALL "[^\n]+\n" lines "${hex}")
list(GET lines 3 word)
string(REGEX REPLACE "[0-9a-f]\n$" "" head "${word}")
string(REGEX MATCH "[0-9a-f]\n$" tail "${word}")
if(tail STREQUAL "${DIGIT}\n")
  set(tail "0\n")
else()
  set(tail "${DIGIT}\n")
endif()
list(REMOVE_AT lines 3)
list(INSERT lines 3 "${head}${tail}")
string(REPLACE ";" "" wrong "${lines}")
write_image(wrong "${wrong}")
