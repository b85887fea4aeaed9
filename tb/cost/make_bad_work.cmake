# cmake -DSRC=<quick work> -DOUT=<dir> -DFIRST=<config id> -P make_bad_work.cmake
# Copies the quick sweep's work folder three times, each with one stage file
# doctored, for the report's tests:
#   differs/    rtl/<id>.json's rel_1000 changed: the RTL and golden disagree
#   stale/      pnr/<id>-up5k.json of another cos width than configs.txt's
#   malformed/  rtl/<id>.json without accuracy.rel_1000
# OUT is emptied first: the tests' output folders start absent.
file(REMOVE_RECURSE ${OUT})
foreach(case differs stale malformed)
  file(MAKE_DIRECTORY ${OUT}/${case})
  foreach(item software.json bench.json rtl pnr)
    if(EXISTS ${SRC}/${item})
      file(COPY ${SRC}/${item} DESTINATION ${OUT}/${case})
    endif()
  endforeach()
endforeach()
set(rtl_json ${SRC}/rtl/${FIRST}.json)
set(pnr_json ${SRC}/pnr/${FIRST}-up5k.json)
if(NOT EXISTS ${rtl_json} OR NOT EXISTS ${pnr_json})
  message(FATAL_ERROR "make_bad_work.cmake: expected ${rtl_json} and ${pnr_json} from cost.sweep_quick")
endif()
file(READ ${rtl_json} doc)
string(JSON doc SET "${doc}" accuracy rel_1000 value "0.5")
file(WRITE ${OUT}/differs/rtl/${FIRST}.json "${doc}")
file(READ ${rtl_json} doc)
string(JSON doc REMOVE "${doc}" accuracy rel_1000)
file(WRITE ${OUT}/malformed/rtl/${FIRST}.json "${doc}")
file(READ ${pnr_json} doc)
string(JSON doc SET "${doc}" config cos_frac "14")
file(WRITE ${OUT}/stale/pnr/${FIRST}-up5k.json "${doc}")
