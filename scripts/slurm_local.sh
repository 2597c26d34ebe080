#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for trying `erp estimate --slurm` and for its tests:
#   slurm_local.sh start   generate a munge key, write a slurm.conf naming this host, start
#                          munged, slurmctld and slurmd; print the SLURM_CONF line to export
#   slurm_local.sh stop    stop the three daemons (a no-op when none runs)
#   slurm_local.sh status  exit 0 when the controller answers and the node is idle or busy
# Everything lives in $ERP_SLURM_DIR (default /tmp/erp-slurm): key, configuration, state, logs.
# Nothing under /etc is touched, so a real cluster's configuration on the same machine stays as it
# is. The daemons talk over 127.0.0.1 on ports $ERP_SLURM_PORT and the next (default 16817 and
# 16818, not Slurm's usual 6817 and 6818, so that a real slurmd on this machine is left alone).
# Slurm 22.05 has no option to bind to one address, so they listen on every interface; only
# requests signed with this cluster's munge key are accepted. Needs root (Debian's slurm-wlm and
# munge: scripts/setup.sh installs them).
set -euo pipefail
dir=${ERP_SLURM_DIR:-/tmp/erp-slurm}
conf=$dir/slurm.conf
port=${ERP_SLURM_PORT:-16817}
host=$(hostname -s)

pid_alive() { [ -f "$1" ] && kill -0 "$(cat "$1" 2>/dev/null)" 2>/dev/null; }

stop_daemon() {
  local pidfile=$1
  pid_alive "$pidfile" || return 0
  kill "$(cat "$pidfile" 2>/dev/null)" 2>/dev/null || true
  for _ in $(seq 50); do
    pid_alive "$pidfile" || return 0
    sleep 0.2
  done
  kill -9 "$(cat "$pidfile" 2>/dev/null)" 2>/dev/null || true
}

stop() {
  stop_daemon "$dir/slurmd.pid"
  stop_daemon "$dir/slurmctld.pid"
  stop_daemon "$dir/munged.pid"
  echo "slurm_local: stopped"
}

answers() {
  SLURM_CONF=$conf timeout 10 sinfo -h -N -o "%T" 2>/dev/null | grep -qE "^(idle|mixed|allocated)"
}

start() {
  for tool in munged mungekey slurmctld slurmd sinfo; do
    command -v "$tool" >/dev/null || {
      echo "slurm_local: $tool not found: install Debian's slurm-wlm and munge" >&2
      exit 2
    }
  done
  [ "$(id -u)" -eq 0 ] || {
    echo "slurm_local: the daemons run as root here; run as root" >&2
    exit 2
  }
  stop >/dev/null
  mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
  chmod 700 "$dir/munge"
  [ -f "$dir/munge/munge.key" ] || mungekey --create --keyfile="$dir/munge/munge.key"
  chmod 600 "$dir/munge/munge.key"
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munge/seed"

  local cpus memory_mb
  cpus=$(nproc)
  memory_mb=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
  cat >"$conf" <<EOF
# Written by scripts/slurm_local.sh: a one-node cluster on $host, over the loopback address.
ClusterName=erp-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=erp Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  SLURM_CONF=$conf slurmctld -i
  SLURM_CONF=$conf slurmd

  for _ in $(seq 60); do
    if answers; then
      echo "slurm_local: $host up (partition erp, $cpus CPUs); for the clients:"
      echo "export SLURM_CONF=$conf"
      return 0
    fi
    sleep 0.5
  done
  echo "slurm_local: the controller did not answer within 30 s; see $dir/slurmctld.log" >&2
  stop >/dev/null
  exit 1
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) answers ;;
  *)
    echo "usage: slurm_local.sh start|stop|status" >&2
    exit 2
    ;;
esac
