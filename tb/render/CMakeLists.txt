# The renderer's checks: unit tests of its parts, its command line, the
# engines against each other, culling, and bad scenes.
# Unit tests of the parts without a simulator.
if(NOT BRDF_RENDER)
  return()
endif()
add_executable(brdf_render_tests test/render_test.cpp test/metrics_test.cpp test/mesh_test.cpp)
target_link_libraries(brdf_render_tests PRIVATE brdf_render Catch2::Catch2WithMain)
target_compile_definitions(brdf_render_tests PRIVATE
  BRDF_RENDER_TEST_MESHES="${CMAKE_CURRENT_SOURCE_DIR}/tests/meshes")
catch_discover_tests(brdf_render_tests TEST_PREFIX "render.")

# Command-line tests. Each runs brdf-render in a fresh directory of its own,
# @DIR@ in ARGS, and checks the exit code, the report, the stderr line count
# and exactly which files were written (FILES; none for bad input).
set(render_case ${CMAKE_CURRENT_SOURCE_DIR}/render_case.cmake)
set(render_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(render_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set(render_scenes ${CMAKE_SOURCE_DIR}/model/render/scenes)
function(render_test name)
  cmake_parse_arguments(T "" "RC;STDERR_LINES" "REGEX;FILES;ARGS" ${ARGN})
  set(dir ${render_work}/${name})
  string(REPLACE "@DIR@" "${dir}" args "${T_ARGS}")
  add_test(NAME render.${name}
    COMMAND ${CMAKE_COMMAND} -DDIR=${dir} -DEXPECT_RC=${T_RC} "-DEXPECT_REGEX=${T_REGEX}"
            "-DEXPECT_STDERR_LINES=${T_STDERR_LINES}" "-DEXPECT_FILES=${T_FILES}"
            -P ${render_case} -- $<TARGET_FILE:brdf-render> ${args})
endfunction()

render_test(cli_help RC 0 REGEX "Usage: .*--engine" ARGS --help)

# The hand-checked 2x2 scene (tests/tiny.json, test/render_test.cpp): two
# pixels hit the floor; of the 8 fragments light 0 lights 2 (the only ones
# simulated), light 1 is below the floor, the sphere out of view shadows
# light 2, and light 3 gives a negative cos. 2 samples + kLatency = 6 cycles.
render_test(tiny_counts RC 0 FILES tiny.png
  REGEX "pixels 4: hit 2, missed 2\n"
        "fragments 8: simulated 2, skipped 6 \\(back-facing 2, shadowed 2, below threshold 2, no specular term 0\\)"
        "cos evaluations: phong 4, blinn 0\n" "cycles: systemc 6, rtl 6\n"
        "agree on all 2 simulated fragments"
  ARGS ${render_tests}/tiny.json --engine all -o @DIR@/tiny.png)

# Every lit fragment lies below c0(1000): no engine runs, no cycle is simulated.
# The tiny scene with its floor a mesh (tests/meshes/quad.obj, one quad):
# the same hand-checked counts, and the same image as the plane gives.
render_test(tiny_mesh_counts RC 0 FILES tiny_mesh.png
  REGEX "meshes 1: triangles 2\n" "pixels 4: hit 2, missed 2\n"
        "fragments 8: simulated 2, skipped 6 \\(back-facing 2, shadowed 2, below threshold 2, no specular term 0\\)"
        "cycles: systemc 6, rtl 6\n"
  ARGS ${render_tests}/tiny_mesh.json --engine all -o @DIR@/tiny_mesh.png)
# Its MTL material (illum 1) has no specular term: the 4 lit fragments (the 2
# of light 0 and the 2 below threshold of light 3) never reach the block.
render_test(tiny_mesh_no_specular RC 0 FILES tiny.png
  REGEX "fragments 8: simulated 0, skipped 8 \\(back-facing 2, shadowed 2, below threshold 0, no specular term 4\\)"
        "cos evaluations: phong 0, blinn 0\n" "cycles: 0 \\(no fragment needs the block"
  ARGS ${render_tests}/tiny_mesh_no_specular.json --engine all -o @DIR@/tiny.png)
# Without culling, too.
render_test(tiny_mesh_no_specular_no_cull RC 0 FILES tiny.png
  REGEX "fragments 8: simulated 0, skipped 8 \\(no culling; back-facing 2, shadowed 2, no specular term 8\\)"
  ARGS ${render_tests}/tiny_mesh_no_specular.json --engine all --no-cull -o @DIR@/tiny.png)
add_test(NAME render.mesh_floor_same_image
  COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:brdf-render> -DSCENE=${render_tests}/tiny.json
          -DOTHER=${render_tests}/tiny_mesh.json -DDIR=${render_work}/mesh_floor_same_image
          -P ${CMAKE_CURRENT_SOURCE_DIR}/same_image.cmake)
# ... and the comparison bites: without the specular term the image differs.
add_test(NAME render.mesh_floor_same_image_catches_difference
  COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:brdf-render> -DSCENE=${render_tests}/tiny.json
          -DOTHER=${render_tests}/tiny_mesh_no_specular.json -DEXPECT_DIFFERENT=ON
          -DDIR=${render_work}/mesh_floor_same_image_bad -P ${CMAKE_CURRENT_SOURCE_DIR}/same_image.cmake)
# A lone OBJ file renders under the framing camera and two lights.
render_test(obj_alone RC 0 FILES sphere.png
  REGEX "scene [^ ]*sphere\\.obj, 64x64, lights 2, materials 1, objects 1" "meshes 1: triangles 320\n"
        "engines: golden, systemc and rtl agree on all [1-9][0-9]* simulated fragments"
  ARGS ${render_scenes}/meshes/sphere.obj --size 64x64 --engine all -o @DIR@/sphere.png)
# Bad input stays one line, without the warning that good input would get.
render_test(bad.ns_clamped_size RC 2 STDERR_LINES 1 REGEX "--size 5000x64: expected a width"
  ARGS ${render_tests}/meshes/clamp.obj --size 5000x64 -o @DIR@/clamp.png)
# Ns 5000 is clamped to 1000 with one warning line naming file, material and value.
render_test(ns_clamped RC 0 STDERR_LINES 1 FILES clamp.png
  REGEX "brdf-render: warning: [^ ]*tests/meshes/clamp\\.obj: material hot: Ns 5000 outside 1\\.\\.1000, clamped to 1000\n"
        "zero thresholds c0 [^\n]*: hot n 1000 c0 65452 "
  ARGS ${render_tests}/meshes/clamp.obj --size 32x32 -o @DIR@/clamp.png)

render_test(no_lit_specular_no_simulation RC 0 FILES dark.png
  REGEX "fragments 4096: simulated 0, skipped 4096 \\(back-facing 0, shadowed 0, below threshold 4096, no specular term 0\\)"
        "cycles: 0 \\(no fragment needs the block: nothing simulated\\)" "engines \\(not run\\)"
  ARGS ${render_tests}/dark.json --engine all -o @DIR@/dark.png)

render_test(all_agree_default RC 0 FILES default.png heat.png
  REGEX "engines: golden, systemc and rtl agree on all [1-9][0-9]* simulated fragments"
        "cycles: systemc [1-9][0-9]*, rtl [1-9][0-9]*\n" "heat map: "
  ARGS ${render_scenes}/default.json --size 128x128 --engine all -o @DIR@/default.png
       --heatmap @DIR@/heat.png)
render_test(exact_engine RC 0 FILES default.png
  REGEX "engine exact" "fragments [0-9]+: evaluated [1-9]"
  ARGS ${render_scenes}/default.json --size 64x64 --engine exact -o @DIR@/default.png)
# A waveform only when asked: the VCD beside the image here, none elsewhere.
render_test(systemc_wave RC 0 FILES tiny.png tiny.vcd REGEX "cycles: systemc 6\n"
  ARGS ${render_tests}/tiny.json --engine systemc -o @DIR@/tiny.png --wave @DIR@/tiny.vcd)

# `all` bites: a result flipped in one engine's adapter at one fragment stops
# the run there, names the odd engine and writes no image.
render_test(all_catches_rtl_fault RC 1 STDERR_LINES 1
  REGEX "engines differ at pixel \\(19, 52\\) light 0 \\(rtl differs; simulated fragment 80 \\(from 0\\) of 291, material red, n 10, cos code 65497 = 0\\.999405\\): golden 65210, systemc 65210, rtl 65211\n"
  ARGS ${render_scenes}/default.json --size 128x128 --engine all -o @DIR@/default.png
       --fault rtl:19:52:0)
render_test(all_catches_systemc_fault RC 1 STDERR_LINES 1
  REGEX "at pixel \\(20, 50\\) light 0 \\(systemc differs; .*golden 48062, systemc 48063, rtl 48062\n"
  ARGS ${render_scenes}/default.json --size 128x128 --engine all -o @DIR@/default.png
       --fault systemc:20:50:0)
render_test(all_catches_golden_fault RC 1 STDERR_LINES 1
  REGEX "at pixel \\(20, 50\\) light 0 \\(golden differs; .*golden 48063, systemc 48062, rtl 48062\n"
  ARGS ${render_scenes}/default.json --size 128x128 --engine all -o @DIR@/default.png
       --fault golden:20:50:0)

# The generated meshes of the shipped scenes are committed; each must be
# what brdf-meshgen writes now with the arguments that made it
# (scenes/meshes/generated.txt).
file(STRINGS ${render_scenes}/meshes/generated.txt generated_meshes REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${render_scenes}/meshes/generated.txt)
function(mesh_generated_test name obj args)
  add_test(NAME render.${name}
    COMMAND ${CMAKE_COMMAND} -DMESHGEN=$<TARGET_FILE:brdf-meshgen> "-DARGS=${args}"
            -DCOMMITTED=${render_scenes}/meshes/${obj}.obj -DDIR=${render_work}/${name} ${ARGN}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/mesh_generated.cmake)
endfunction()
foreach(entry IN LISTS generated_meshes)
  string(FIND "${entry}" " " blank)
  string(SUBSTRING "${entry}" 0 ${blank} obj)
  string(SUBSTRING "${entry}" ${blank} -1 args)
  string(STRIP "${args}" args)
  mesh_generated_test(mesh_generated.${obj} ${obj} "${args}")
endforeach()
# ... and the comparison bites: one side fewer around the knot's tube.
mesh_generated_test(mesh_generated_catches_change knot
  "torus-knot --segments 128 --sides 11 --mtllib knot.mtl --materials rough,satin,glossy,mirror,chalk"
  -DEXPECT_DIFFERENT=ON)

# Culling changes nothing: every shipped scene, through all three engines,
# with and without it, gives the same PNG bytes and the same specular code
# at every fragment.
# cull_identity_test(NAME SCENE SIZE [-DVAR=VALUE ...]): render.NAME runs
# cull_identity.cmake on SCENE at SIZE in its own folder, with those options.
# (An option's value may be a list: each is taken whole from ARGV<i>.)
function(cull_identity_test name scene size)
  set(options)
  foreach(i RANGE 3 ${ARGC})
    if(i LESS ARGC)
      string(REPLACE ";" "\\;" option "${ARGV${i}}")
      list(APPEND options "${option}")
    endif()
  endforeach()
  add_test(NAME render.${name}
    COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:brdf-render> -DSCENE=${scene}
            -DDIR=${render_work}/${name} -DSIZE=${size} ${options}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cull_identity.cmake)
endfunction()
file(GLOB shipped_scenes CONFIGURE_DEPENDS ${render_scenes}/*.json)
foreach(scene IN LISTS shipped_scenes)
  get_filename_component(name ${scene} NAME_WE)
  cull_identity_test(cull_identity.${name} ${scene} 128x128)
endforeach()
# ... and the check bites: thresholds 300 codes too high cull fragments the
# block does not map to 0.
cull_identity_test(cull_identity_catches_bad_threshold ${render_scenes}/default.json 128x128
  "-DPLANT=--test-cull-offset;300" -DEXPECT_DIFFERENT=ON)

# Every configuration (docs/render.md): the block with k squaring stages
# and the pow units, culled with the thresholds of their own golden
# function, give the same image and spec digest as without culling, with
# every engine agreeing (64x64).
set(render_configs "k1|--squarings|1" "k2|--squarings|2" "k3|--squarings|3"
                   "prom_k2|--prom|${BRDF_ROM_DIR}/a_coeffs_k2.hex")
get_property(render_pow_ids GLOBAL PROPERTY BRDF_POW_CONFIGS)
foreach(id IN LISTS render_pow_ids)
  list(APPEND render_configs "${id}|--pow|${id}")
endforeach()
list(APPEND render_configs "seg8|--seg")
foreach(entry IN LISTS render_configs)
  string(REPLACE "|" ";" entry "${entry}")
  list(POP_FRONT entry name)
  cull_identity_test(cull_identity.config_${name} ${render_scenes}/default.json 64x64
    "-DCONFIG=${entry}" "-DEXPECT_REGEX=zero thresholds c0 .*agree on all")
endforeach()
# A user's image that is not a committed one: spec is not proven monotonic
# for it, so no lit fragment is culled (and golden, SystemC and the RTL read
# the same changed word).
cull_identity_test(cull_identity.config_user_prom_unproven ${render_scenes}/default.json 64x64
  -DMAKE_PROM=${BRDF_ROM_DIR}/a_coeffs_k2.hex
  "-DCONFIG=--prom;${render_work}/cull_identity.config_user_prom_unproven/user.hex"
  "-DEXPECT_REGEX=squarings 2.*zero thresholds: none")
# ... and the identity check bites there too: thresholds 300 codes too high
# under squarings 2 and the pow unit lin5.
foreach(entry "k2|--squarings|2" "lin5|--pow|lin5")
  string(REPLACE "|" ";" entry "${entry}")
  list(POP_FRONT entry name)
  cull_identity_test(cull_identity_catches_bad_threshold_${name} ${render_scenes}/default.json
    64x64 "-DCONFIG=${entry}" "-DPLANT=--test-cull-offset;300" -DEXPECT_DIFFERENT=ON)
endforeach()

# `all` bites in other configurations: squarings 2 and 3 (golden, SystemC
# and RTL of that k) and a pow unit (golden and RTL, no SystemC model).
render_test(all_catches_rtl_fault_k2 RC 1 STDERR_LINES 1
  REGEX "engines differ at pixel \\(10, 26\\) light 0 \\(rtl differs; simulated fragment 100 \\(from 0\\) of 2684, material red, n 10, cos code 64700 = 0\\.987244\\): golden 57681, systemc 57681, rtl 57680\n"
  ARGS ${render_scenes}/default.json --size 64x64 --engine all --squarings 2 -o @DIR@/default.png
       --fault rtl:10:26:0)
render_test(all_catches_systemc_fault_k3 RC 1 STDERR_LINES 1
  REGEX "at pixel \\(10, 26\\) light 0 \\(systemc differs; .*golden 57623, systemc 57622, rtl 57623\n"
  ARGS ${render_scenes}/default.json --size 64x64 --engine all --squarings 3 -o @DIR@/default.png
       --fault systemc:10:26:0)
render_test(all_catches_rtl_fault_seg8 RC 1 STDERR_LINES 1
  REGEX "at pixel \\(10, 26\\) light 0 \\(golden and rtl differ; simulated fragment 461 \\(from 0\\) of 3436, .*\\): golden 57651, rtl 57650\n"
  ARGS ${render_scenes}/default.json --size 64x64 --engine all --seg -o @DIR@/default.png
       --fault rtl:10:26:0)
render_test(all_catches_golden_fault_quad4 RC 1 STDERR_LINES 1
  REGEX "at pixel \\(10, 26\\) light 0 \\(golden and rtl differ; simulated fragment 726 \\(from 0\\) of 3922, .*\\): golden 57641, rtl 57640\n"
  ARGS ${render_scenes}/default.json --size 64x64 --engine all --pow quad4 -o @DIR@/default.png
       --fault golden:10:26:0)

# The sheet's SSIM and PSNR (model/render/metrics.h) against scikit-image's
# structural_similarity and peak_signal_noise_ratio (Debian's
# python3-skimage, seen by /usr/bin/python3) to 1e-4 on a rendered 64x64
# fixture; and the check bites: an SSIM 0.001 off is caught.
set(ssim_check_args -DRENDER=$<TARGET_FILE:brdf-render> -DMETRICS=$<TARGET_FILE:brdf-image-metrics>
    -DPYTHON=/usr/bin/python3 -DSCENE=${render_scenes}/default.json
    -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/ssim_check.py)
add_test(NAME render.ssim_agrees_with_skimage
  COMMAND ${CMAKE_COMMAND} ${ssim_check_args} -DDIR=${render_work}/ssim_agrees
          -P ${CMAKE_CURRENT_SOURCE_DIR}/ssim_check.cmake)
add_test(NAME render.ssim_check_catches_wrong_ssim
  COMMAND ${CMAKE_COMMAND} ${ssim_check_args} -DDIR=${render_work}/ssim_wrong
          "-DPLANT=--test-ssim-offset;0.001" -DEXPECT_RC=1
          -P ${CMAKE_CURRENT_SOURCE_DIR}/ssim_check.cmake)

# The contact sheet: each row's figures are those of its configuration's
# single run (PSNR and SSIM by brdf-image-metrics, the errors and the
# fragments simulated from the report, the latencies from the datapath
# description and the cost sweep); and that check catches a row whose
# figures are another configuration's.
set(sheet_check_args -DRENDER=$<TARGET_FILE:brdf-render> -DMETRICS=$<TARGET_FILE:brdf-image-metrics>
    -DPYTHON=/usr/bin/python3 -DSCENE=${render_scenes}/default.json -DROOT=${CMAKE_SOURCE_DIR}
    -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/sheet_check.py -DLIST=paper,k2,lin5)
add_test(NAME render.sheet_matches_single_runs
  COMMAND ${CMAKE_COMMAND} ${sheet_check_args} -DDIR=${render_work}/sheet_matches
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sheet_check.cmake)
add_test(NAME render.sheet_check_catches_wrong_row
  COMMAND ${CMAKE_COMMAND} ${sheet_check_args} -DDIR=${render_work}/sheet_wrong_row -DPLANT=k2=k1
          -DEXPECT_RC=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/sheet_check.cmake)
render_test(sheet_report RC 0 FILES sheet.png
  REGEX "sheet of scene [^\n]*, 64x64, 6528 fragments, engine rtl, against exact\n"
        "k3 \\(block, squarings 3\\); image: +psnr [0-9.]+ db, ssim 0\\.[0-9]+; specular: .*; simulated [0-9]+ of 6528 fragments; latency 7 cycles: [0-9.]+ ns hx8k"
        "quad6 \\(pow unit\\);.*latency 10 cycles"
  ARGS ${render_scenes}/default.json --size 64x64 --compare k3,quad6 --engine rtl -o @DIR@/sheet.png)

# The README's sheet (docs/figures/sheet.png, sheet.csv; scripts/sheet) is
# a fresh render of its sheet.args, byte for byte; and the check bites on a
# copy whose CSV has one figure changed.
set(sheet_dir ${CMAKE_SOURCE_DIR}/docs/figures)
set(sheet_script ${CMAKE_COMMAND} -E env BRDF_RENDER_BIN=$<TARGET_FILE:brdf-render>
    ${CMAKE_SOURCE_DIR}/scripts/sheet --check)
add_test(NAME render.committed_sheet_fresh
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=sheet\\.png and sheet\\.csv are a fresh render"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake -- ${sheet_script})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${sheet_dir}/sheet.csv)
file(READ ${sheet_dir}/sheet.csv sheet_csv_text)
string(REGEX REPLACE "\n(paper,block,0,paper,[0-9]+)\\." "\n\\1.9" bad_sheet_csv "${sheet_csv_text}")
if(bad_sheet_csv STREQUAL sheet_csv_text)
  message(FATAL_ERROR "${sheet_dir}/sheet.csv: no paper row to plant a fault in")
endif()
set(bad_sheet_dir ${CMAKE_CURRENT_BINARY_DIR}/sheet_bad)
file(WRITE ${bad_sheet_dir}/sheet.csv "${bad_sheet_csv}")
file(COPY ${sheet_dir}/sheet.args ${sheet_dir}/sheet.png DESTINATION ${bad_sheet_dir})
add_test(NAME render.committed_sheet_check_bites
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 -DEXPECT_STDERR_LINES=1
          "-DEXPECT_REGEX=sheet_bad/sheet\\.csv differs from a fresh render"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake -- ${sheet_script} ${bad_sheet_dir})

# Bad input: exit 2, one line naming the file and the field, nothing written.
set(bad_cases
  "malformed|malformed\\.json: malformed JSON: parse error at line 4, column 10: syntax error while parsing object - unexpected string literal"
  "empty|empty\\.json: line 1: malformed JSON: unexpected end of input \\(an empty file\\)"
  "cut_short|cut_short\\.json: line 17: malformed JSON: unexpected end of input \\(cut short"
  "not_object|not_object\\.json: expected an object, got an array"
  "missing_key|missing_key\\.json: camera\\.fov_deg: missing \\(required\\)"
  "unknown_key|unknown_key\\.json: materials\\.matte\\.shininess: unknown key"
  "unknown_top_key|unknown_top_key\\.json: scale: unknown key"
  "duplicate_key|duplicate_key\\.json: materials\\.matte\\.n: duplicate key"
  "wrong_type|wrong_type\\.json: objects\\[1\\]\\.radius: expected a number, got a string"
  "n_zero|n_zero\\.json: materials\\.matte\\.n: expected an integer 1\\.\\.1000, got 0"
  "n_1001|n_1001\\.json: materials\\.matte\\.n: expected an integer 1\\.\\.1000, got 1001"
  "n_fraction|n_fraction\\.json: materials\\.matte\\.n: expected an integer, got a number 2\\.5"
  "unknown_material|unknown_material\\.json: objects\\[1\\]\\.material: unknown material \"glass\""
  "unknown_model|unknown_model\\.json: materials\\.matte\\.model: expected \"phong\" or \"blinn\", got \"ward\""
  "unknown_light_type|unknown_light_type\\.json: lights\\[2\\]\\.type: expected \"directional\" or \"point\""
  "zero_width|zero_width\\.json: image\\.width: expected a width of 1\\.\\.4096 pixels, got 0"
  "huge_height|huge_height\\.json: image\\.height: expected a height of 1\\.\\.4096 pixels, got 100000"
  "negative_radius|negative_radius\\.json: objects\\[1\\]\\.radius: expected a length in \\(0, 1e6., got -0\\.8"
  "zero_normal|zero_normal\\.json: objects\\[0\\]\\.normal: expected a non-zero vector"
  "zero_direction|zero_direction\\.json: lights\\[1\\]\\.direction: expected a non-zero vector"
  "up_parallel|up_parallel\\.json: camera\\.up: expected a vector not parallel"
  "nan|nan\\.json: lights\\[2\\]\\.position\\[1\\]: malformed JSON: .*invalid literal"
  "inf|inf\\.json: camera\\.position\\[1\\]: malformed JSON: number overflow parsing '1e400'"
  "negative_inf|negative_inf\\.json: lights\\[0\\]\\.color\\[1\\]: malformed JSON: number overflow parsing '-1e999'"
  "mesh_in_scene|mesh_in_scene\\.json: objects\\[0\\]\\.file: [^ ]*tests/bad/meshes/bad_index\\.obj: line 6: bad vertex index 5: 4 vertices defined so far\n"
  "mesh_missing_file|mesh_missing_file\\.json: objects\\[0\\]\\.file: [^ ]*tests/bad/meshes/no_such\\.obj: cannot read"
  "mesh_scale_zero|mesh_scale_zero\\.json: objects\\[0\\]\\.transform\\.scale: expected a factor in \\(0, 1e6., got 0"
  "mesh_transform_key|mesh_transform_key\\.json: objects\\[0\\]\\.transform\\.rotate: unknown key \\(expected translate, scale, rotate_deg\\)"
  "mesh_unknown_material|mesh_unknown_material\\.json: objects\\[0\\]\\.material: unknown material \"gold\""
  "mesh_models_with_material|mesh_models_with_material\\.json: objects\\[0\\]\\.models: not with \"material\""
  "mesh_model_unknown|mesh_model_unknown\\.json: objects\\[0\\]\\.models\\.gold: no such material in [^ ]*quad\\.obj"
)
# render_bad_cases(PREFIX FOLDER EXT "NAME|REGEX"...): bad.PREFIXNAME runs
# FOLDER/NAME.EXT (under tests/) and expects REGEX after the folder.
function(render_bad_cases prefix folder ext)
  foreach(case IN LISTS ARGN)
    string(FIND "${case}" "|" bar)
    string(SUBSTRING "${case}" 0 ${bar} name)
    math(EXPR from "${bar} + 1")
    string(SUBSTRING "${case}" ${from} -1 regex)
    render_test(bad.${prefix}${name} RC 2 STDERR_LINES 1
      REGEX "^brdf-render: [^\n]*tests/${folder}/${regex}"
      ARGS ${render_tests}/${folder}/${name}.${ext} --engine all -o @DIR@/out.png
           --heatmap @DIR@/heat.png)
  endforeach()
endfunction()
render_bad_cases("" bad json ${bad_cases})
# A lone OBJ file: each class of malformed OBJ or MTL is one line naming the
# file and its line.
set(bad_obj_cases
  "bad_index|bad_index\\.obj: line 6: bad vertex index 5: 4 vertices defined so far"
  "nan|nan\\.obj: line 2: expected a number for a vertex, got 'NaN'"
  "inf|inf\\.obj: line 3: expected a finite number for a vertex, got '-1e999'"
  "short_face|short_face\\.obj: line 4: expected a face of at least 3 vertices, got 2"
  "bad_number|bad_number\\.obj: line 2: expected a number for a vertex, got '0,5'"
  "bad_mtl|bad_ns\\.mtl: line 5: expected a number for Ns, got 'high' \\(mtllib of [^ ]*bad_mtl\\.obj line 1\\)"
  "missing_mtl|missing_mtl\\.obj: line 1: mtllib absent\\.mtl: cannot read"
  "no_such|no_such\\.obj: cannot read"
  "folder|folder\\.obj: not a regular file"
)
render_bad_cases(obj_ bad/meshes obj ${bad_obj_cases})
# Over the size limit, at the real limit: 67 651 faces of 64 corners (62
# triangles each) pass 2^22 triangles at the last (written here, 9 MB, not
# committed).
string(REPEAT " 1" 64 corners)
string(REPEAT "f${corners}\n" 67651 faces)
file(WRITE ${render_work}/over_limit/over.obj "v 0 0 0\nv 1 0 0\nv 0 1 0\n${faces}")
render_test(bad.obj_over_limit RC 2 STDERR_LINES 1
  REGEX "^brdf-render: [^\n]*over_limit/over\\.obj: line 67654: more than 4194304 triangles \\(the limit\\)\n"
  ARGS ${render_work}/over_limit/over.obj -o @DIR@/out.png)
render_test(bad.missing_file RC 2 STDERR_LINES 1 REGEX "no_such\\.json: cannot read"
  ARGS ${render_tests}/no_such.json -o @DIR@/out.png)
render_test(bad.size_zero RC 2 STDERR_LINES 1 REGEX "--size 0x64: expected a width and height"
  ARGS ${render_tests}/tiny.json --size 0x64 -o @DIR@/out.png)
render_test(bad.size_huge RC 2 STDERR_LINES 1
  REGEX "--size 5000x64: expected a width of 1\\.\\.4096 pixels, got 5000"
  ARGS ${render_tests}/tiny.json --size 5000x64 -o @DIR@/out.png)
render_test(bad.size_syntax RC 2 STDERR_LINES 1 REGEX "--size 64: expected WxH"
  ARGS ${render_tests}/tiny.json --size 64 -o @DIR@/out.png)
render_test(bad.engine RC 2 STDERR_LINES 1 REGEX "--engine: spline not in"
  ARGS ${render_tests}/tiny.json --engine spline -o @DIR@/out.png)
render_test(bad.wave_without_systemc RC 2 STDERR_LINES 1
  REGEX "--wave [^ ]*t\\.vcd: only the systemc engine writes waveforms"
  ARGS ${render_tests}/tiny.json --engine rtl -o @DIR@/out.png --wave @DIR@/t.vcd)
render_test(bad.fault_not_simulated RC 2 STDERR_LINES 1
  REGEX "--fault rtl:0:0:0: that fragment does not go to the engine \\(the pixel hits nothing\\)"
  ARGS ${render_tests}/tiny.json --engine all -o @DIR@/out.png --fault rtl:0:0:0)
render_test(bad.pow_systemc RC 2 STDERR_LINES 1
  REGEX "--engine systemc: the pow units have no SystemC model \\(--pow lin5\\); expected golden, rtl or all\n"
  ARGS ${render_tests}/tiny.json --engine systemc --pow lin5 -o @DIR@/out.png)
render_test(bad.pow_fault_systemc RC 2 STDERR_LINES 1
  REGEX "--fault systemc:0:1:0: engine systemc does not run with --engine all --pow lin5\n"
  ARGS ${render_tests}/tiny.json --engine all --pow lin5 -o @DIR@/out.png --fault systemc:0:1:0)
render_test(bad.pow_unknown RC 2 STDERR_LINES 1
  REGEX "--pow lin9: no such configuration; expected one of lin5, quad4, quad6\n"
  ARGS ${render_tests}/tiny.json --pow lin9 -o @DIR@/out.png)
render_test(bad.seg_with_pow RC 2 STDERR_LINES 1
  REGEX "--seg: the segmented quadratic has its own PROM and no squarings \\(--prom, --squarings, --pow\\)\n"
  ARGS ${render_tests}/tiny.json --seg --pow lin5 -o @DIR@/out.png)
render_test(bad.seg_systemc RC 2 STDERR_LINES 1
  REGEX "--engine systemc: no SystemC engine for the segmented quadratic \\(--seg\\); expected golden, rtl or all\n"
  ARGS ${render_tests}/tiny.json --seg --engine systemc -o @DIR@/out.png)
render_test(bad.pow_with_squarings RC 2 STDERR_LINES 1
  REGEX "--pow lin5: a pow unit has no PROM image and no squarings"
  ARGS ${render_tests}/tiny.json --pow lin5 --squarings 1 -o @DIR@/out.png)
render_test(bad.squarings_range RC 2 STDERR_LINES 1 REGEX "--squarings: Value 4 not in range 0 to 3"
  ARGS ${render_tests}/tiny.json --squarings 4 -o @DIR@/out.png)
render_test(bad.prom_squarings_differ RC 2 STDERR_LINES 1
  REGEX "--prom [^ ]*a_coeffs_k2\\.hex: its manifest says squarings 2; --squarings 1 expected the same\n"
  ARGS ${render_tests}/tiny.json --prom ${BRDF_ROM_DIR}/a_coeffs_k2.hex --squarings 1 -o @DIR@/out.png)
render_test(bad.prom_missing RC 2 STDERR_LINES 1
  REGEX "--prom [^ ]*no_such\\.hex: cannot read"
  ARGS ${render_tests}/tiny.json --prom ${render_tests}/no_such.hex -o @DIR@/out.png)
render_test(bad.prom_no_manifest RC 2 STDERR_LINES 1
  REGEX "--prom [^ ]*lin5_log2\\.json: cannot read"
  ARGS ${render_tests}/tiny.json --prom ${BRDF_ROM_DIR}/pow/lin5_log2.hex -o @DIR@/out.png)
render_test(bad.compare_unknown RC 2 STDERR_LINES 1
  REGEX "--compare: no configuration 'k4'; expected paper, k1, k2, k3, lin5, quad4, quad6, seg8\n"
  ARGS ${render_tests}/tiny.json --compare paper,k4 -o @DIR@/out.png --csv @DIR@/out.csv)
render_test(bad.compare_empty_name RC 2 STDERR_LINES 1
  REGEX "--compare paper,,k1: expected names separated by commas, no empty one\n"
  ARGS ${render_tests}/tiny.json --compare paper,,k1 -o @DIR@/out.png)
render_test(bad.compare_engine_all RC 2 STDERR_LINES 1
  REGEX "--compare: expected --engine golden or rtl, got all"
  ARGS ${render_scenes}/default.json --compare paper --engine all -o @DIR@/out.png)
render_test(bad.compare_with_pow RC 2 STDERR_LINES 1
  REGEX "--compare: the list names the configurations; expected no --squarings, --prom, --pow or --seg"
  ARGS ${render_scenes}/default.json --compare paper --pow lin5 -o @DIR@/out.png)
render_test(bad.compare_no_output RC 2 STDERR_LINES 1 REGEX "--compare: expected -o SHEET\\.png\n"
  ARGS ${render_scenes}/default.json --compare paper)
render_test(bad.compare_too_small RC 2 STDERR_LINES 1
  REGEX "--compare: the SSIM window needs images of at least 11x11 pixels, got 2x2\n"
  ARGS ${render_tests}/tiny.json --compare paper -o @DIR@/out.png --csv @DIR@/out.csv)
render_test(bad.csv_without_compare RC 2 STDERR_LINES 1
  REGEX "--csv [^ ]*out\\.csv: only the sheet writes a CSV \\(--compare\\)\n"
  ARGS ${render_tests}/tiny.json -o @DIR@/out.png --csv @DIR@/out.csv)
render_test(bad.fault_engine_not_run RC 2 STDERR_LINES 1
  REGEX "--fault rtl:0:1:0: engine rtl does not run with --engine golden"
  ARGS ${render_tests}/tiny.json --engine golden -o @DIR@/out.png --fault rtl:0:1:0)
