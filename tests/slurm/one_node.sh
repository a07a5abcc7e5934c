#!/usr/bin/env bash
# A one-node SLURM cluster on this machine, for running the workflow through its SLURM profile:
#   tests/slurm/one_node.sh start [STATE_DIR]    # installs slurm-wlm and munge when missing
#   tests/slurm/one_node.sh stop  [STATE_DIR]    # ends exactly the daemons start began, removes its slurm.conf
# STATE_DIR (default /tmp/cutterdyn-slurm) holds the state, spool, pid and log files. The node has
# this machine's CPUs and memory (as slurmd -C reads them) in one default partition, no accounting.
# A daemon that does not come up is a failure, with its log shown. Needs root (or sudo).
set -euo pipefail
cmd=${1:-}
state=${2:-/tmp/cutterdyn-slurm}
SUDO=$([ "$(id -u)" = 0 ] || echo sudo)
conf=/etc/slurm/slurm.conf
marker="# written by cutterdyn tests/slurm/one_node.sh"

show_logs() {
  for f in "$state"/log/*.log; do [ -e "$f" ] && { echo "---- $f"; tail -n 40 "$f"; }; done
}

stop_pid() {  # stop_pid NAME PIDFILE: end the daemon of that pid file, and wait for it
  local pidfile=$2
  [ -s "$pidfile" ] || return 0
  local pid; pid=$(cat "$pidfile")
  if $SUDO kill "$pid" 2>/dev/null; then
    for _ in $(seq 50); do $SUDO kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    echo "stopped $1 (pid $pid)"
  fi
  $SUDO rm -f "$pidfile"
}

case "$cmd" in
start)
  if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
    $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq slurm-wlm munge >/dev/null
  fi
  if [ -e "$conf" ] && ! grep -qF "$marker" "$conf"; then
    echo "$conf exists and was not written by this script: refusing to replace a real cluster's configuration" >&2
    exit 1
  fi
  $SUDO mkdir -p "$state"/{ctld,spool,run,log} /etc/slurm /etc/munge /run/munge /var/lib/munge /var/log/munge
  $SUDO chmod 0755 "$state" "$state/run" "$state/log"   # munged runs as munge (mktemp -d makes 0700)
  # munge: a fresh key, and munged as the munge user with its pid file in the state folder.
  if [ ! -s /etc/munge/munge.key ]; then
    $SUDO dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
  fi
  $SUDO chown -R munge:munge /etc/munge /run/munge /var/lib/munge /var/log/munge
  $SUDO chmod 0700 /etc/munge && $SUDO chmod 0400 /etc/munge/munge.key
  $SUDO touch "$state/run/munged.pid" "$state/log/munged.log"
  $SUDO chown munge:munge "$state/run/munged.pid" "$state/log/munged.log"
  $SUDO runuser -u munge -- /usr/sbin/munged --pid-file="$state/run/munged.pid" --log-file="$state/log/munged.log" \
    || { echo "munged did not start" >&2; show_logs; exit 1; }
  host=$(hostname -s)
  node=$(slurmd -C | head -n 1)   # NodeName=<host> CPUs=... RealMemory=...: this machine
  $SUDO tee "$conf" >/dev/null <<CONF
$marker
ClusterName=cutterdyn
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/run/slurmctld.pid
SlurmdPidFile=$state/run/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
$node State=UNKNOWN
PartitionName=main Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  $SUDO slurmctld || { echo "slurmctld did not start" >&2; show_logs; exit 1; }
  $SUDO slurmd || { echo "slurmd did not start" >&2; show_logs; exit 1; }
  for _ in $(seq 60); do
    if sinfo -h -o "%T" 2>/dev/null | grep -qx "idle"; then
      echo "one-node cluster up: $(sinfo -h -o '%P %N %c CPUs %m MB %T')"
      exit 0
    fi
    sleep 1
  done
  echo "the node did not become idle within 60 s: $(sinfo 2>&1 || true)" >&2
  show_logs
  exit 1
  ;;
stop)
  stop_pid slurmd "$state/run/slurmd.pid"
  stop_pid slurmctld "$state/run/slurmctld.pid"
  stop_pid munged "$state/run/munged.pid"
  # A slurm.conf naming a controller that is down makes every SLURM client wait out its
  # MessageTimeout, and the SLURM executor plugin calls scontrol when Snakemake starts (each
  # snakemake call took 9 s more): remove the configuration this script wrote.
  if [ -e "$conf" ] && head -n 1 "$conf" | grep -qxF "$marker"; then
    $SUDO rm -f "$conf"
    echo "removed $conf"
  fi
  ;;
*)
  echo "usage: $0 start|stop [STATE_DIR]" >&2
  exit 2
  ;;
esac
