# cmake -DRENDER=<brdf-render> -DSCENE=<json> -DOTHER=<json> -DDIR=<dir>
#       [-DEXPECT_DIFFERENT=ON] -P same_image.cmake
# Renders both scenes through --engine all and fails unless the PNG files
# are identical byte for byte and the spec digests equal; with
# EXPECT_DIFFERENT the digests must differ instead (a planted difference).
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
set(i 0)
foreach(scene ${SCENE} ${OTHER})
  math(EXPR i "${i} + 1")
  execute_process(COMMAND ${RENDER} ${scene} --engine all -o ${DIR}/${i}.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0 OR NOT out MATCHES "spec digest: ([0-9a-f]+)")
    message(FATAL_ERROR "${scene}: expected exit code 0 and a spec digest, got ${rc}")
  endif()
  set(digest_${i} ${CMAKE_MATCH_1})
  file(SHA256 ${DIR}/${i}.png png_${i})
endforeach()
if(EXPECT_DIFFERENT)
  if(digest_1 STREQUAL digest_2)
    message(FATAL_ERROR "expected the spec digests to differ")
  endif()
elseif(NOT digest_1 STREQUAL digest_2 OR NOT png_1 STREQUAL png_2)
  message(FATAL_ERROR "the images differ: digests ${digest_1} and ${digest_2}")
endif()
