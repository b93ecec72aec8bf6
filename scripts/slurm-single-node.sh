#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine, from the Debian packages slurm-wlm and munge, for
# trying `dynalist study --slurm` and for its test. Needs root.
#
#   scripts/slurm-single-node.sh start [STATE_DIR]   # then: export SLURM_CONF=STATE_DIR/slurm.conf
#   scripts/slurm-single-node.sh stop  [STATE_DIR]
#
# STATE_DIR (default /tmp/dynalist-slurm) holds slurm.conf, cgroup.conf, the daemons' state, logs
# and pid files; `stop` ends only the daemons this script started there and removes the folder.
# The controller and node daemon listen on ports 16817 and 16818 (not Slurm's defaults, so a
# system cluster is left alone). munged is started only when none is running, and stopped only then.
set -euo pipefail

cmd=${1:-}
dir=${2:-${DYNALIST_SLURM_DIR:-/tmp/dynalist-slurm}}

fail() { echo "slurm-single-node: $*" >&2; exit 1; }

stop_pid_file() {  # the daemon whose pid is in $1, if it is still running
  local f=$1 pid
  [ -f "$f" ] || return 0
  pid=$(cat "$f" 2>/dev/null || true)
  if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  fi
  rm -f "$f"
}

case "$cmd" in
start)
  [ "$(id -u)" -eq 0 ] || fail "needs root (SlurmUser=root, munged as user munge)"
  for p in slurmctld slurmd sbatch sinfo munged munge unmunge runuser; do
    command -v "$p" >/dev/null || [ -x "/usr/sbin/$p" ] || fail "$p not found: apt-get install slurm-wlm munge"
  done
  export PATH="$PATH:/usr/sbin"
  [ ! -e "$dir/slurm.conf" ] || fail "$dir already holds a cluster (stop it first)"
  mkdir -p "$dir/state" "$dir/spool"
  host=$(hostname -s)
  cat > "$dir/slurm.conf" <<CONF
ClusterName=dynalist
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
MinJobAge=2
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  cat > "$dir/cgroup.conf" <<CONF
CgroupPlugin=cgroup/v1
IgnoreSystemd=yes
CONF
  munge_alive() { timeout 5 munge -n </dev/null 2>/dev/null | timeout 5 unmunge >/dev/null 2>&1; }
  if ! munge_alive; then
    [ -s /etc/munge/munge.key ] || fail "/etc/munge/munge.key is missing (reinstall munge)"
    mkdir -p /run/munge /var/log/munge /var/lib/munge
    chown munge:munge /run/munge /var/log/munge /var/lib/munge
    runuser -u munge -- munged || fail "munged did not start (see /var/log/munge/munged.log)"
    touch "$dir/munged.started"
    for _ in $(seq 50); do munge_alive && break; sleep 0.1; done
    munge_alive || fail "munged does not answer (see /var/log/munge/munged.log)"
  fi
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -f "$SLURM_CONF" -i || fail "slurmctld did not start (see $dir/slurmctld.log)"
  slurmd -f "$SLURM_CONF" || fail "slurmd did not start (see $dir/slurmd.log)"
  SECONDS=0
  while [ "$SECONDS" -lt 20 ]; do
    state=$(timeout 3 sinfo -h -N -o '%t' 2>/dev/null | head -1 || true)
    [ "$state" = "idle" ] && { echo "slurm-single-node: node $host idle ($(nproc) CPUs); export SLURM_CONF=$SLURM_CONF"; exit 0; }
    sleep 0.2
  done
  fail "the node did not become idle (state '${state:-none}'; see $dir/slurmctld.log, $dir/slurmd.log)"
  ;;
stop)
  stop_pid_file "$dir/slurmd.pid"
  stop_pid_file "$dir/slurmctld.pid"
  if [ -f "$dir/munged.started" ]; then
    pid=$(cat /run/munge/munged.pid 2>/dev/null || true)
    [ -n "$pid" ] && kill "$pid" 2>/dev/null || true
  fi
  case "$dir" in /|"") ;; *) rm -rf "$dir" ;; esac
  ;;
*)
  echo "usage: $0 start|stop [STATE_DIR]" >&2
  exit 2
  ;;
esac
