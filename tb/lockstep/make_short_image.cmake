# cmake -DSRC=<good .hex> -DOUT=<short .hex> -P make_short_image.cmake
# Writes the good image without its last word, with a copy of its manifest
# whose SHA-256 is that of the short file, so that the length check fires.
get_filename_component(src_dir "${SRC}" DIRECTORY)
get_filename_component(src_name "${SRC}" NAME_WE)
get_filename_component(out_dir "${OUT}" DIRECTORY)
get_filename_component(out_name "${OUT}" NAME_WE)
file(READ "${SRC}" hex)
file(READ "${src_dir}/${src_name}.json" manifest)
string(REGEX REPLACE "[0-9a-fA-F]+\n$" "" short "${hex}")
string(SHA256 sha "${short}")
string(REGEX REPLACE "(\"hex\"[^}]*\"sha256\": *\")[0-9a-f]+" "\\1${sha}" m "${manifest}")
if(m STREQUAL manifest)
  message(FATAL_ERROR "${src_dir}/${src_name}.json: no files.hex.sha256 field to replace")
endif()
file(MAKE_DIRECTORY "${out_dir}")
file(WRITE "${OUT}" "${short}")
file(WRITE "${out_dir}/${out_name}.json" "${m}")
