#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for running sharded dataset generation the way
# users run it on theirs. Debian 12's slurm-wlm (22.05) and munge, as root; everything (munge
# key and socket, slurm.conf, state, spool, pid and log files) lives under one folder, and the
# daemons listen on 127.0.0.1 only.
#
#   tools/slurm-local.sh start [DIR]   starts munged, slurmctld and slurmd; prints
#                                      `export SLURM_CONF=DIR/slurm.conf`; waits until the
#                                      node is idle (default DIR: /tmp/millimap-slurm)
#   tools/slurm-local.sh stop [DIR]    stops them by their pid files and removes DIR, leaving
#                                      nothing running
# Then `SLURM_CONF=DIR/slurm.conf sbatch ...` submits to it.
set -euo pipefail

command=${1:-}
dir=${2:-/tmp/millimap-slurm}
host=$(hostname -s)
cpus=$(nproc)

stop_pid() {  # stop_pid FILE: TERM the daemon of a pid file, then wait for it to exit
  local file=$1
  [ -f "$file" ] || return 0
  local pid
  pid=$(cat "$file")
  if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
    kill "$pid"
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  fi
}

case "$command" in
  start)
    if [ "$(id -u)" -ne 0 ]; then echo "slurm-local: run as root (slurmd needs it)" >&2; exit 2; fi
    for p in munged slurmctld slurmd; do
      command -v "$p" >/dev/null || {
        echo "slurm-local: $p not found (tools/install-deps.sh installs slurm-wlm and munge)" >&2
        exit 2
      }
    done
    if [ -f "$dir/slurmctld.pid" ]; then echo "slurm-local: already started in $dir" >&2; exit 2; fi
    mkdir -p "$dir"/{state,spool,log}
    chmod 700 "$dir"
    dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 status=none
    chmod 600 "$dir/munge.key"
    munged --key-file="$dir/munge.key" --socket="$dir/munge.socket" \
      --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge.seed" \
      --force
    cat > "$dir/slurm.conf" <<CONF
ClusterName=millimap-local
SlurmctldHost=${host}(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
NodeName=${host} NodeAddr=127.0.0.1 CPUs=${cpus} State=UNKNOWN
PartitionName=local Nodes=${host} Default=YES MaxTime=INFINITE State=UP
CONF
    export SLURM_CONF="$dir/slurm.conf"
    slurmctld -f "$SLURM_CONF"
    slurmd -f "$SLURM_CONF"
    for _ in $(seq 100); do
      if sinfo -h -o '%t' 2>/dev/null | grep -qx 'idle'; then
        echo "export SLURM_CONF=$SLURM_CONF"
        exit 0
      fi
      sleep 0.2
    done
    echo "slurm-local: the node did not become idle in 20 s; logs in $dir/log" >&2
    exit 1
    ;;
  stop)
    stop_pid "$dir/slurmd.pid"
    stop_pid "$dir/slurmctld.pid"
    stop_pid "$dir/munged.pid"
    rm -rf "$dir"
    ;;
  *)
    echo "usage: tools/slurm-local.sh start|stop [DIR]" >&2
    exit 2
    ;;
esac
