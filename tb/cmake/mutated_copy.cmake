# brdf_mutated_copy(<source> <text> <replacement> <copy>)
#
# Writes <copy>: the file <source> with <text>, which must occur in it
# exactly once, replaced (a planted fault for a test that must catch it).
# Configure stops when the text is not there once, so that a fault whose
# text has left its file cannot pass unnoticed. The copy is rewritten only
# when its contents change, and an edit of <source> reconfigures.
function(brdf_mutated_copy source text replacement copy)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
  file(READ ${source} code)
  string(FIND "${code}" "${text}" at)
  string(FIND "${code}" "${text}" last REVERSE)
  if(at EQUAL -1 OR NOT at EQUAL last)
    message(FATAL_ERROR "'${text}' must occur exactly once in ${source}")
  endif()
  string(REPLACE "${text}" "${replacement}" code "${code}")
  file(WRITE ${copy}.new "${code}")
  configure_file(${copy}.new ${copy} COPYONLY)
endfunction()
