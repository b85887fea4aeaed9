#!/usr/bin/env bash
# A single-node Slurm cluster on localhost for the tests of scripts/cost
# --slurm (tb/slurm/CMakeLists.txt), every file of it in one temporary folder:
#
#   cluster.sh start LINK   starts munged (as the munge user), slurmctld and
#                           slurmd (as root) with a generated slurm.conf and
#                           free ports; LINK becomes a symbolic link to the
#                           folder; waits until the node takes jobs
#   cluster.sh exec LINK -- COMMAND...
#                           COMMAND with SLURM_CONF set to LINK's slurm.conf
#   cluster.sh stop LINK    stops the three daemons by their pid files, keeps
#                           their logs in LINK.logs/, removes the folder
#
# Exit 0; 77 (ctest's skip) when the machine cannot run it: not root, or
# Debian's slurm-wlm and munge are not installed; 1 when a daemon does not
# come up, with the last lines of its log. A start that fails half way stops
# what it had started. Only processes whose pid files this cluster wrote are
# ever signalled, and only when their command line names this cluster's files.
set -euo pipefail

die() { echo "cluster: $*" >&2; exit 1; }
skip() { echo "cluster: skipped: $*"; exit 77; }

usage() { sed -n '2,18p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
[ $# -ge 2 ] || { usage >&2; exit 2; }
action=$1
link=$2
shift 2

# The folder behind LINK: "" if there is none.
cluster_dir() { if [ -L "${link}" ]; then readlink "${link}"; fi; }

# The pid in FILE if that process runs and its command line contains WORD.
live_pid() {
  local file=$1 word=$2 pid
  [ -f "${file}" ] || return 1
  pid=$(tr -dc '0-9' <"${file}")
  [ -n "${pid}" ] && [ -r "/proc/${pid}/cmdline" ] || return 1
  tr '\0' ' ' <"/proc/${pid}/cmdline" | grep -qF -- "${word}" || return 1
  echo "${pid}"
}

# Stops the daemons NAME:PIDFILE:WORD... by their pid files, all at once
# (each takes a second or two): SIGTERM, then SIGKILL after 10 s.
stop_daemons() {
  local entry name file word pid pids=() names=() k
  for entry in "$@"; do
    IFS=: read -r name file word <<<"${entry}"
    pid=$(live_pid "${file}" "${word}") || continue
    kill -TERM "${pid}" 2>/dev/null || continue
    pids+=("${pid}")
    names+=("${name}")
  done
  for k in "${!pids[@]}"; do
    for _ in $(seq 100); do
      [ -d "/proc/${pids[k]}" ] || break
      sleep 0.1
    done
    if [ -d "/proc/${pids[k]}" ]; then
      echo "cluster: ${names[k]} (pid ${pids[k]}) did not stop in 10 s; killing it" >&2
      kill -KILL "${pids[k]}" 2>/dev/null || true
    fi
  done
}

stop_cluster() {
  local dir
  dir=$(cluster_dir)
  if [ -z "${dir}" ] || [ ! -d "${dir}" ]; then
    rm -f "${link}"
    return 0
  fi
  stop_daemons "slurmd:${dir}/run/slurmd.pid:${dir}/slurm.conf" \
    "slurmctld:${dir}/run/slurmctld.pid:${dir}/slurm.conf" \
    "munged:${dir}/munge/munged.pid:${dir}/munge/"
  rm -rf "${link}.logs"
  mkdir -p "${link}.logs"
  cp -p "${dir}"/log/*.log "${dir}"/munge/munged.log "${dir}/slurm.conf" "${link}.logs/" 2>/dev/null || true
  rm -rf "${dir}"
  rm -f "${link}"
}

# A TCP port on 127.0.0.1 that nothing listens on, in 20000..59999, not $1.
free_port() {
  local p
  for _ in $(seq 200); do
    p=$((20000 + (RANDOM * 32768 + RANDOM) % 40000))
    [ "${p}" = "${1:-}" ] && continue
    (exec 3<>"/dev/tcp/127.0.0.1/${p}") 2>/dev/null && continue
    echo "${p}"
    return 0
  done
  die "no free TCP port found"
}

# The last lines of a log, indented, for a failure message.
log_tail() { if [ -f "$1" ]; then tail -n 5 "$1" | sed 's/^/    /' >&2; fi; }

start_cluster() {
  [ "$(id -u)" -eq 0 ] || skip "needs root (munged runs as the munge user, slurmd as root)"
  local tool
  for tool in munged slurmctld slurmd sbatch squeue scontrol; do
    command -v "${tool}" >/dev/null || [ -x "/usr/sbin/${tool}" ] ||
      skip "${tool} not found: install Debian's slurm-wlm and munge (scripts/lib/setup.sh)"
  done
  id munge >/dev/null 2>&1 || skip "no munge user: install Debian's munge"
  export PATH=${PATH}:/usr/sbin

  # A cluster left over from a run that was killed: stop it first.
  stop_cluster
  local dir host cpus ctld_port slurmd_port
  dir=$(mktemp -d /tmp/brdf-slurm.XXXXXX)
  chmod 0755 "${dir}"
  mkdir -p "$(dirname "${link}")"
  ln -sfn "${dir}" "${link}"
  trap 'stop_cluster' EXIT

  # munged refuses a key that others can read, a folder that others can
  # write, and a socket folder that others cannot enter.
  mkdir -m 0755 "${dir}/munge"
  head -c 1024 /dev/urandom >"${dir}/munge/munge.key"
  chmod 0400 "${dir}/munge/munge.key"
  chown -R munge:munge "${dir}/munge"
  runuser -u munge -- munged --key-file="${dir}/munge/munge.key" \
    --socket="${dir}/munge/munge.socket" --pid-file="${dir}/munge/munged.pid" \
    --log-file="${dir}/munge/munged.log" --seed-file="${dir}/munge/munged.seed" ||
    { log_tail "${dir}/munge/munged.log"; die "munged did not start"; }

  host=$(hostname -s)
  cpus=$(nproc)
  ctld_port=$(free_port)
  slurmd_port=$(free_port "${ctld_port}")
  mkdir -p "${dir}/state" "${dir}/spool" "${dir}/log" "${dir}/run"
  cat >"${dir}/slurm.conf" <<EOF
# Generated by tb/slurm/cluster.sh: one node, this machine, on localhost.
ClusterName=brdf-test
SlurmctldHost=${host}(127.0.0.1)
SlurmctldPort=${ctld_port}
SlurmdPort=${slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=${dir}/munge/munge.socket
StateSaveLocation=${dir}/state
SlurmdSpoolDir=${dir}/spool
SlurmctldPidFile=${dir}/run/slurmctld.pid
SlurmdPidFile=${dir}/run/slurmd.pid
SlurmctldLogFile=${dir}/log/slurmctld.log
SlurmdLogFile=${dir}/log/slurmd.log
# No cgroups in a container: processes tracked by their parents, no binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
NodeName=${host} NodeAddr=127.0.0.1 CPUs=${cpus} State=UNKNOWN
PartitionName=test Nodes=${host} Default=YES MaxTime=30 State=UP
EOF
  export SLURM_CONF=${dir}/slurm.conf
  slurmctld -f "${SLURM_CONF}" ||
    { log_tail "${dir}/log/slurmctld.log"; die "slurmctld did not start"; }
  slurmd -f "${SLURM_CONF}" ||
    { log_tail "${dir}/log/slurmd.log"; die "slurmd did not start"; }

  # The node registers within a few seconds; then it takes jobs.
  local state=""
  for _ in $(seq 150); do
    state=$(sinfo -h -n "${host}" -o %T 2>/dev/null || true)
    case "${state}" in idle | mixed | allocated) break ;; esac
    sleep 0.2
  done
  case "${state}" in
    idle | mixed | allocated) ;;
    *)
      log_tail "${dir}/log/slurmctld.log"
      log_tail "${dir}/log/slurmd.log"
      die "node ${host} is '${state:-unknown}' after 30 s, not idle"
      ;;
  esac
  trap - EXIT
  echo "cluster: up in ${dir}: slurmctld on port ${ctld_port}, slurmd on ${slurmd_port}," \
    "node ${host} with ${cpus} CPUs; SLURM_CONF=${link}/slurm.conf"
}

case "${action}" in
  start) start_cluster ;;
  stop) stop_cluster; echo "cluster: stopped; logs in ${link}.logs" ;;
  exec)
    [ "${1:-}" = "--" ] && shift
    [ $# -gt 0 ] || die "exec: no command given"
    dir=$(cluster_dir)
    if [ -z "${dir}" ] || [ ! -f "${dir}/slurm.conf" ]; then
      skip "no cluster at ${link} (its start was skipped or failed)"
    fi
    export SLURM_CONF=${dir}/slurm.conf PATH=${PATH}:/usr/sbin
    exec "$@"
    ;;
  *) usage >&2; exit 2 ;;
esac
