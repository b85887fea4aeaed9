# Sourced by every script that builds: brdf_configure DIR [CMAKE_ARG...]
# configures DIR (Ninja, Release) with every optional part on, unless it is
# configured so already. CMake's options (README, "Building") leave out by
# default what needs more than Verilator, SystemC and Catch2; the scripts
# want all of it.
brdf_optional_parts=(-DBRDF_ICARUS=ON -DBRDF_SYNTH=ON -DBRDF_RENDER=ON -DBRDF_BENCH=ON -DBRDF_COST=ON)

brdf_configure() {
  local dir=$1
  shift
  local cache=${dir}/CMakeCache.txt want
  if [ -f "${dir}/build.ninja" ]; then
    local missing=0
    for want in "${brdf_optional_parts[@]}" "$@"; do
      want=${want#-D}
      grep -q "^${want%%=*}:[A-Z]*=${want#*=}\$" "${cache}" || missing=1
    done
    [ "${missing}" = 0 ] && return 0
  fi
  cmake -S "${BRDF_ROOT:?}" -B "${dir}" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    "${brdf_optional_parts[@]}" "$@" >/dev/null
}
