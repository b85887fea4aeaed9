# cmake -DRENDER=<brdf-render> -DSCENE=<json> -DDIR=<dir> -DSIZE=<WxH> [-DPLANT=<args>]
#       [-DEXPECT_DIFFERENT=ON] [-DCONFIG=<args>] [-DEXPECT_REGEX=<regex>]
#       [-DMAKE_PROM=<hex>] -P cull_identity.cmake
# Renders the scene through --engine all with and without culling and fails
# unless the two PNG files are identical byte for byte, the spec digests
# (every fragment's specular code as shading used it) are equal, and culling
# simulated fewer fragments. PLANT adds arguments to the culled run only;
# with EXPECT_DIFFERENT the digests must differ instead (a planted fault).
# CONFIG (--squarings K, --pow ID, --prom FILE) goes to both runs, and each
# report must match EXPECT_REGEX. MAKE_PROM: a user's image, DIR/user.hex,
# made from that committed image with the a field of n = 10 one LSB higher,
# its manifest DIR/user.json the committed one with the hex file's SHA-256
# replaced; CONFIG then names it, and its digest must differ from the
# committed image's.
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
if(MAKE_PROM)
  file(STRINGS ${MAKE_PROM} words)
  list(GET words 10 word)
  math(EXPR word "0x${word} + 1" OUTPUT_FORMAT HEXADECIMAL)
  string(REGEX REPLACE "^0x" "" word "${word}")
  string(LENGTH "${word}" len)
  list(GET words 0 first)
  string(LENGTH "${first}" want)
  while(len LESS want)
    string(PREPEND word "0")
    math(EXPR len "${len} + 1")
  endwhile()
  list(REMOVE_AT words 10)
  list(INSERT words 10 ${word})
  list(JOIN words "\n" text)
  file(WRITE ${DIR}/user.hex "${text}\n")
  file(SHA256 ${MAKE_PROM} old_sha)
  file(SHA256 ${DIR}/user.hex new_sha)
  string(REGEX REPLACE "\\.hex$" ".json" manifest ${MAKE_PROM})
  file(READ ${manifest} json)
  string(REPLACE "${old_sha}" "${new_sha}" json "${json}")
  file(WRITE ${DIR}/user.json "${json}")
endif()
# report_field(REGEX WHAT VAR): VAR = the first group of REGEX in the
# report `out` of the run `mode`, or a fatal error naming WHAT.
function(report_field regex what var)
  if(NOT out MATCHES "${regex}")
    message(FATAL_ERROR "${mode}: no ${what} in the report")
  endif()
  set(${var} ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()

foreach(mode cull nocull)
  set(args)
  if(mode STREQUAL "nocull")
    set(args --no-cull)
  else()
    set(args ${PLANT})
  endif()
  execute_process(COMMAND ${RENDER} ${SCENE} --engine all --size ${SIZE} -o ${DIR}/${mode}.png
                          ${CONFIG} ${args}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${mode}: expected exit code 0, got ${rc}")
  endif()
  report_field("spec digest: ([0-9a-f]+)" "spec digest" digest_${mode})
  if(DEFINED EXPECT_REGEX AND NOT out MATCHES "${EXPECT_REGEX}")
    message(FATAL_ERROR "${mode}: the report does not match '${EXPECT_REGEX}'")
  endif()
  report_field("fragments [0-9]+: simulated ([0-9]+)," "simulated count" simulated_${mode})
endforeach()
if(MAKE_PROM)
  # The changed word reaches the image: the committed image gives another digest.
  execute_process(COMMAND ${RENDER} ${SCENE} --engine all --size ${SIZE} -o ${DIR}/committed.png
                          --prom ${MAKE_PROM}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "spec digest: ([0-9a-f]+)")
    message(FATAL_ERROR "the committed image: exit code ${rc}, no spec digest: ${err}")
  endif()
  if(CMAKE_MATCH_1 STREQUAL digest_cull)
    message(FATAL_ERROR "the changed image gives the committed image's digest ${digest_cull}")
  endif()
endif()
if(EXPECT_DIFFERENT)
  if(digest_cull STREQUAL digest_nocull)
    message(FATAL_ERROR "expected the planted fault to change the spec digest")
  endif()
  return()
endif()
if(NOT digest_cull STREQUAL digest_nocull)
  message(FATAL_ERROR "spec digests differ: ${digest_cull} with culling, ${digest_nocull} without")
endif()
file(SHA256 ${DIR}/cull.png png_cull)
file(SHA256 ${DIR}/nocull.png png_nocull)
if(NOT png_cull STREQUAL png_nocull)
  message(FATAL_ERROR "the PNG images differ")
endif()
if(NOT simulated_cull LESS simulated_nocull)
  message(FATAL_ERROR "culling simulated ${simulated_cull} of ${simulated_nocull} fragments: nothing culled")
endif()
message("identical: ${simulated_cull} fragments simulated with culling, ${simulated_nocull} without")
