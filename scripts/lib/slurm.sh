# shellcheck shell=bash
# Sourced by scripts/cost for --slurm (docs/slurm.md): stages 2 and 3 as one
# Slurm job array, one configuration per array task, each task
# scripts/lib/sweep_task.sh, the same script the local sweep runs.
#
#   slurm_submit DIR TASK IDS ARGS OPTIONS
#       submits the array (IDS, ARGS, OPTIONS: names of arrays: the
#       configurations, the task's arguments, the user's sbatch options);
#       DIR gets the ids file and one log per task (task-<index>.log); sets
#       slurm_job. Until slurm_gather has passed, leaving the script cancels
#       the job.
#   slurm_wait
#       returns when no task of the job is pending or running any more
#   slurm_gather WORK IDS DEVICES RTL_IDS
#       checks that every task ended COMPLETED with its files in WORK (the
#       RTL figures of the ids in RTL_IDS, the place and route of all), and
#       prints the tasks' logs; otherwise names each task that did not (array
#       index and configuration, its state and exit code, the end of its
#       log) and exits non-zero, before any report is written.
#
# The caller defines say() for progress lines.

slurm_job=""
slurm_dir=""
slurm_count=0
slurm_finished=0

slurm_fail() {
  echo "cost: $*" >&2
  exit 2
}

# On the way out before the job was gathered: cancel what is left of it.
slurm_cancel() {
  [ -n "${slurm_job}" ] && [ "${slurm_finished}" = 0 ] || return 0
  echo "cost: cancelling Slurm job ${slurm_job}" >&2
  scancel "${slurm_job}" 2>/dev/null || true
}

slurm_submit() {
  slurm_dir=$1
  local task=$2
  local -n submit_ids=$3 submit_args=$4 submit_options=$5
  command -v sbatch >/dev/null || slurm_fail "--slurm: sbatch is not on the PATH"
  slurm_count=${#submit_ids[@]}
  mkdir -p "${slurm_dir}"
  printf '%s\n' "${submit_ids[@]}" >"${slurm_dir}/ids"
  local out rc=0
  # The user's options last: they may override the job's name and its time.
  out=$(sbatch --parsable --job-name=brdf-cost --array="0-$((slurm_count - 1))" \
    --output="${slurm_dir}/task-%a.log" "${submit_options[@]}" \
    "${task}" --ids "${slurm_dir}/ids" "${submit_args[@]}" 2>&1) || rc=$?
  if [ "${rc}" -ne 0 ]; then
    echo "cost: sbatch failed (exit ${rc}), nothing submitted: $(tail -n 1 <<<"${out}")" >&2
    exit 2
  fi
  slurm_job=$(tail -n 1 <<<"${out}")
  slurm_job=${slurm_job%%;*}
  [[ "${slurm_job}" =~ ^[0-9]+$ ]] || slurm_fail "sbatch: expected a job id, got '${out}'"
  trap slurm_cancel EXIT
  trap 'exit 130' INT TERM
  local tasks="${slurm_count} array tasks"
  [ "${slurm_count}" != 1 ] || tasks="1 array task"
  say "2-3/5 submitted Slurm job ${slurm_job}: ${tasks}, one per configuration (logs ${slurm_dir}/task-<index>.log)"
}

slurm_wait() {
  local since=${SECONDS} out last="" errors=0 left running
  while :; do
    if out=$(squeue -h -r -j "${slurm_job}" -o %T 2>&1); then
      errors=0
      [ -z "${out}" ] && break
      left=$(wc -l <<<"${out}")
      running=$(grep -c '^RUNNING' <<<"${out}" || true)
      if [ "${left} ${running}" != "${last}" ]; then
        say "2-3/5 job ${slurm_job}: $((slurm_count - left)) of ${slurm_count} tasks done, ${running} running"
        last="${left} ${running}"
      fi
    elif grep -q 'Invalid job id' <<<"${out}"; then
      break  # finished long enough ago that slurmctld forgot it
    else
      errors=$((errors + 1))
      [ "${errors}" -lt 10 ] || slurm_fail "squeue failed 10 times in a row for job ${slurm_job}: ${out}"
    fi
    # Every second at first, then less often: at most every 10 s.
    sleep $((1 + (SECONDS - since) / 30 < 10 ? 1 + (SECONDS - since) / 30 : 10))
  done
  say "2-3/5 job ${slurm_job}: no task pending or running"
}

# "3", "2-5", "0-3,7" (an array index list, maybe with "%N"): one a line.
slurm_indices() {
  local part
  IFS=, read -r -a parts <<<"${1%%%*}"
  for part in "${parts[@]}"; do
    if [[ "${part}" =~ ^([0-9]+)-([0-9]+)$ ]]; then
      seq "${BASH_REMATCH[1]}" "${BASH_REMATCH[2]}"
    elif [[ "${part}" =~ ^[0-9]+$ ]]; then
      echo "${part}"
    fi
  done
}

# Fills the arrays slurm_state and slurm_exit by array index, from slurmctld
# (scontrol, which remembers finished jobs for MinJobAge) or else from the
# accounting database (sacct). Unknown entries stay unset.
slurm_states() {
  local line f index state code i
  slurm_state=()
  slurm_exit=()
  local records
  if records=$(scontrol -o show job "${slurm_job}" 2>/dev/null) && [ -n "${records}" ]; then
    while read -r line; do
      index="" state="" code=""
      for f in ${line}; do
        case "${f}" in
          ArrayTaskId=*) index=${f#ArrayTaskId=} ;;
          JobState=*) state=${f#JobState=} ;;
          ExitCode=*) code=${f#ExitCode=} ;;
        esac
      done
      for i in $(slurm_indices "${index}"); do
        slurm_state[i]=${state}
        slurm_exit[i]=${code}
      done
    done <<<"${records}"
  elif records=$(sacct -n -P -X -j "${slurm_job}" -o JobID,State,ExitCode 2>/dev/null) &&
    [ -n "${records}" ]; then
    while IFS='|' read -r index state code; do
      index=${index#*_}
      index=${index#[}
      index=${index%]}
      for i in $(slurm_indices "${index}"); do
        slurm_state[i]=${state%% *}
        slurm_exit[i]=${code}
      done
    done <<<"${records}"
  fi
}

slurm_gather() {
  local work=$1
  local -n gather_ids=$2 gather_devices=$3 gather_rtl_ids=$4
  slurm_states
  local i id state code missing file dev failed=0 rc=0 log files
  for i in "${!gather_ids[@]}"; do
    id=${gather_ids[i]}
    state=${slurm_state[i]:-}
    code=${slurm_exit[i]:-}
    missing=""
    # A block row writes its RTL figures; a stream row only its place and route.
    files=()
    [[ " ${gather_rtl_ids[*]} " == *" ${id} "* ]] && files+=("rtl/${id}.json")
    for dev in "${gather_devices[@]}"; do files+=("pnr/${id}-${dev}.json"); done
    for file in "${files[@]}"; do
      [ -f "${work}/${file}" ] || { missing=${work}/${file}; break; }
    done
    [ "${state:-COMPLETED}" = COMPLETED ] && [ -z "${missing}" ] && continue
    failed=$((failed + 1))
    log=${slurm_dir}/task-${i}.log
    if [ "${state}" = COMPLETED ]; then
      echo "cost: array task ${i} of job ${slurm_job} (configuration ${id}): COMPLETED but" \
        "${missing} is missing: is ${work} on a filesystem every node shares? (log ${log})" >&2
    elif [ -z "${state}" ]; then
      echo "cost: array task ${i} of job ${slurm_job} (configuration ${id}): state unknown" \
        "(scontrol and sacct no longer know the job) and ${missing} is missing; log ${log} ends:" >&2
      if [ -f "${log}" ]; then tail -n 3 "${log}" | sed 's/^/    /' >&2; else echo "    (no log)" >&2; fi
    else
      echo "cost: array task ${i} of job ${slurm_job} (configuration ${id}): ${state}, exit" \
        "${code:-unknown}; log ${log} ends:" >&2
      if [ -f "${log}" ]; then tail -n 3 "${log}" | sed 's/^/    /' >&2; else echo "    (no log)" >&2; fi
    fi
    # The task's own exit code: 1 a check failed, 2 anything else.
    [ "${rc}" -ne 0 ] || { rc=${code%%:*}; [[ "${rc}" =~ ^[1-9][0-9]*$ ]] || rc=2; }
  done
  if [ "${failed}" -gt 0 ]; then
    slurm_finished=1
    echo "cost: ${failed} of ${#gather_ids[@]} array task(s) of job ${slurm_job} failed; no report written" >&2
    exit "${rc}"
  fi
  slurm_finished=1
  for i in "${!gather_ids[@]}"; do cat "${slurm_dir}/task-${i}.log"; done
  say "2-3/5 job ${slurm_job}: all ${#gather_ids[@]} task(s) completed with their files"
}
