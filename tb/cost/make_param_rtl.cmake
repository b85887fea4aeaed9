# cmake -DSRC=<stand-ins> -DINCLUDE=<rtl/brdf_format.vh> -DOUT=<folder> -P make_param_rtl.cmake
# An RTL folder for brdf-cost pnr --rtl-dir: the stand-ins of brdf_block
# and brdf_stream with the parameters the harness hands on
# (testdata/param_rtl), and the format header they and the harness include.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(GLOB stand_ins ${SRC}/*.v)
file(COPY ${stand_ins} ${INCLUDE} DESTINATION ${OUT})
