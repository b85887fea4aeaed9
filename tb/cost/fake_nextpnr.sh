#!/usr/bin/env bash
# A stand-in for nextpnr-ice40 in the tests of brdf-cost pnr --seeds
# (cost.pnr_best_of_seeds): writes the --report file nextpnr would, with an
# Fmax that depends on --seed alone (seed 1: 50 MHz, 2: 60, 3: 55, any
# other: 40), so that the best of the seeds is known.
set -euo pipefail
seed="" report=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seed) seed=$2; shift ;;
    --report) report=$2; shift ;;
  esac
  shift
done
case "${seed}" in
  1) fmax=50 ;;
  2) fmax=60 ;;
  3) fmax=55 ;;
  *) fmax=40 ;;
esac
cat >"${report:?fake nextpnr: no --report}" <<JSON
{"fmax": {"clk_i\$SB_IO_IN_\$glb_clk": {"achieved": ${fmax}, "constraint": 100}},
 "utilization": {"ICESTORM_LC": {"available": 5280, "used": 300},
                 "ICESTORM_DSP": {"available": 8, "used": 5},
                 "ICESTORM_RAM": {"available": 30, "used": 6}}}
JSON
