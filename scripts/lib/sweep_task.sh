#!/usr/bin/env bash
# One hardware configuration of the cost sweep (scripts/cost, stages 2 and
# 3): its Verilated RTL (brdf-cost-rtl-<id>), then Yosys + nextpnr-ice40 on
# each device (brdf-cost pnr), into the work folder. scripts/cost runs it
# once per configuration, either here in turn or as the tasks of one Slurm
# job array (scripts/cost --slurm): the same commands either way.
#
#   sweep_task.sh --bin DIR --work DIR --devices hx8k,up5k --bench-seconds S
#                 [--n-list L] [--threads N] [--seeds L] [--yosys F] [--nextpnr F]
#                 (--id ID | --ids FILE)
#
# --ids FILE: the configuration is line SLURM_ARRAY_TASK_ID + 1 of FILE (one
# id a line), for a job array. --threads: the RTL stage's worker threads; by
# default SLURM_CPUS_PER_TASK, else 1 under Slurm, else all cores. --seeds:
# brdf-cost pnr's (its default otherwise).
# Writes WORK/rtl/<id>.json, WORK/pnr/<id>-<device>.json and the flow's files
# in WORK/flow/. Exit 0, or the exit code of the first stage that failed
# after its own one-line message and this script's.
set -euo pipefail

usage() { sed -n '2,18p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
bad() { echo "sweep task: $*; see --help" >&2; exit 2; }
bin="" work="" devices="" bench_seconds="" n_list=() threads="" id="" ids=""
pnr_tools=()
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin=${2:?--bin needs a folder}; shift ;;
    --work) work=${2:?--work needs a folder}; shift ;;
    --devices) devices=${2:?--devices needs a list}; shift ;;
    --bench-seconds) bench_seconds=${2:?--bench-seconds needs seconds}; shift ;;
    --n-list) n_list=(--n-list "${2:?--n-list needs a list}"); shift ;;
    --threads) threads=${2:?--threads needs a count}; shift ;;
    --yosys | --nextpnr) pnr_tools+=("$1" "${2:?$1 needs a program}"); shift ;;
    --seeds) pnr_tools+=("$1" "${2:?--seeds needs a list}"); shift ;;
    --id) id=${2:?--id needs a configuration}; shift ;;
    --ids) ids=${2:?--ids needs a file}; shift ;;
    -h | --help) usage; exit 0 ;;
    *) bad "unknown option '$1'" ;;
  esac
  shift
done
if [ -z "${bin}" ] || [ -z "${work}" ] || [ -z "${devices}" ] || [ -z "${bench_seconds}" ]; then
  bad "--bin, --work, --devices and --bench-seconds are required"
fi
if [ -n "${ids}" ]; then
  [ -n "${SLURM_ARRAY_TASK_ID:-}" ] || bad "--ids needs SLURM_ARRAY_TASK_ID (a job array's task)"
  [ -r "${ids}" ] || bad "--ids: cannot read ${ids}"
  id=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" "${ids}")
  [ -n "${id}" ] || bad "${ids}: no configuration on line $((SLURM_ARRAY_TASK_ID + 1)) for array task ${SLURM_ARRAY_TASK_ID}"
fi
[ -n "${id}" ] || bad "--id or --ids is required"
if [ -z "${threads}" ]; then
  if [ -n "${SLURM_JOB_ID:-}" ]; then threads=${SLURM_CPUS_PER_TASK:-1}; else threads=$(nproc); fi
fi

step() {
  local rc=0
  "$@" || rc=$?
  if [ "${rc}" -ne 0 ]; then
    echo "sweep task: ${id}: failed (exit ${rc}): $*" >&2
    exit "${rc}"
  fi
}

# A block or pow row has a Verilated build; a stream row takes its block's
# RTL figures (model/cost/config.h) and is only placed and routed.
design=$("${bin}/brdf-cost" configs | awk -v id="${id}" '$1 == id { print $6 }')
[ -n "${design}" ] || bad "configuration '${id}' is not in brdf-cost configs"
if [ "${design}" != stream ]; then
  echo "sweep task: ${id}: RTL${SLURM_JOB_ID:+, Slurm job ${SLURM_JOB_ID} on $(hostname -s)}, ${threads} threads"
  step "${bin}/brdf-cost-rtl-${id}" --out "${work}/rtl/${id}.json" --threads "${threads}" \
    --bench-seconds "${bench_seconds}" "${n_list[@]}"
else
  echo "sweep task: ${id}: a ${design} row: no RTL run of its own"
fi
IFS=, read -r -a device_list <<<"${devices}"
for dev in "${device_list[@]}"; do
  echo "sweep task: ${id}: place and route on ${dev}"
  step "${bin}/brdf-cost" pnr --config "${id}" --device "${dev}" --work "${work}/flow" \
    --out "${work}/pnr/${id}-${dev}.json" "${pnr_tools[@]}"
done
