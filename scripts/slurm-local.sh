#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for testing the pipelines under a real scheduler
# (make test-slurm, README "Clusters"): munge, slurmctld and slurmd on 127.0.0.1, one node
# named `hostname -s` with this machine's CPUs, one partition `local`.
#
#   scripts/slurm-local.sh up       install (apt) what is missing, write the config, start the
#                                   daemons, wait until the node takes jobs and has run one
#                                   (srun true); idempotent
#   scripts/slurm-local.sh down     stop the daemons this script started (jobs are killed)
#   scripts/slurm-local.sh status   daemons and node state; exit 0 when the node takes jobs
#
# As root (Slurm's and munge's daemons need it). The daemons are started directly, never
# through systemd, so it works the same inside a container without an init. Nothing listens
# beyond localhost: slurmctld and slurmd bind their default ports (6817, 6818) but the node's
# and the controller's address is 127.0.0.1. The config goes to /etc/slurm/slurm.conf (where
# srun, sbatch and sinfo look without SLURM_CONF); a slurm.conf that this script did not
# write is never replaced: `up` refuses. Daemon state, logs and pid files are under
# $SLURM_LOCAL_DIR (default /var/lib/granseis-slurm).
#
# Exit codes: 0 ok; 1 usage, not root, or a foreign slurm.conf; 2 a daemon did not start or
# the node cannot run a job step (its log is printed); 3 status: not up.
set -euo pipefail

dir=${SLURM_LOCAL_DIR:-/var/lib/granseis-slurm}
conf=/etc/slurm/slurm.conf
marker='# written by granseis scripts/slurm-local.sh'
node=$(hostname -s)
partition=local
# How long `up` waits for munged, the controller and the node (the node registers in ~1 s).
wait_s=${SLURM_LOCAL_WAIT:-60}

say() { echo "slurm-local: $*" >&2; }
die() { say "error: $*"; exit "${2:-1}"; }

# pid from a pid file if that process is alive, else nothing
alive() { local p; p=$(cat "$1" 2>/dev/null) && [ -n "$p" ] && kill -0 "$p" 2>/dev/null && echo "$p"; }

# poll CMD until it succeeds, at most $wait_s seconds (a deadline, never an assertion on time)
wait_for() {
  local what=$1; shift
  local end=$((SECONDS + wait_s))
  until "$@" >/dev/null 2>&1; do
    [ $SECONDS -lt $end ] || return 1
    sleep 0.2
  done
}

install_missing() {
  local missing=()
  command -v munged >/dev/null || [ -x /usr/sbin/munged ] || missing+=(munge)
  { [ -x /usr/sbin/slurmctld ] && [ -x /usr/sbin/slurmd ] && command -v srun >/dev/null; } || missing+=(slurm-wlm)
  [ ${#missing[@]} -eq 0 ] && return 0
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
}

munge_ok() { munge -n 2>/dev/null | unmunge >/dev/null 2>&1; }

start_munge() {
  if [ ! -s /etc/munge/munge.key ]; then
    say "creating /etc/munge/munge.key"
    mkdir -p /etc/munge
    if command -v mungekey >/dev/null; then mungekey --create --keyfile=/etc/munge/munge.key
    else dd if=/dev/urandom of=/etc/munge/munge.key bs=1 count=1024 status=none; fi
    chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key
  fi
  munge_ok && return 0
  mkdir -p /run/munge /var/lib/munge /var/log/munge
  chown munge:munge /run/munge /var/lib/munge /var/log/munge
  chmod 755 /run/munge
  say "starting munged"
  runuser -u munge -- /usr/sbin/munged --pid-file=/run/munge/munged.pid 9>&-
  wait_for munged munge_ok || die "munged does not answer (/var/log/munge/munged.log)" 2
  cp /run/munge/munged.pid "$dir/munged.pid"  # ours: `down` stops it
}

# The config for this machine: its CPUs as slurmd sees them (slurmd -C), cores as the unit
# of allocation, no cgroups (linuxproc/none work in a container), no accounting.
write_conf() {
  local hw; hw=$(slurmd -C | head -1 | sed "s/^NodeName=[^ ]* //; s/ RealMemory=[0-9]*//")
  mkdir -p /etc/slurm "$dir"/{ctld,spool,log}
  local new
  new=$(cat <<EOF
$marker: do not edit, it is rewritten by \`up\`
ClusterName=granseis-local
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$dir/ctld
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
JobRequeue=1
KillWait=30
InactiveLimit=0
MinJobAge=300
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$node $hw State=UNKNOWN
PartitionName=$partition Nodes=$node Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
)
  if [ -e "$conf" ] && ! head -1 "$conf" | grep -qF "$marker"; then
    die "$conf exists and was not written by this script: not replacing it"
  fi
  if [ "$new" != "$(cat "$conf" 2>/dev/null)" ]; then
    printf '%s\n' "$new" > "$conf"
    return 0  # changed: running daemons must restart
  fi
  return 1
}

node_up() {  # the node takes jobs: idle, mixed or allocated (a trailing * means not responding)
  local s; s=$(sinfo -h -n "$node" -o %t 2>/dev/null | head -1)
  [[ "$s" =~ ^(idle|mix|alloc)$ ]]
}

stop_daemon() {  # name pidfile
  local p; p=$(alive "$2") || { rm -f "$2"; return 0; }
  say "stopping $1 ($p)"
  kill "$p"
  local end=$((SECONDS + wait_s))
  while kill -0 "$p" 2>/dev/null; do
    if [ $SECONDS -ge $end ]; then kill -KILL "$p" 2>/dev/null || true; break; fi
    sleep 0.2
  done
  rm -f "$2"
}

up() {
  install_missing
  mkdir -p "$dir"
  start_munge
  local changed=0 started=0
  write_conf && changed=1
  if [ $changed = 1 ]; then
    stop_daemon slurmd "$dir/slurmd.pid"
    stop_daemon slurmctld "$dir/slurmctld.pid"
  fi
  if ! alive "$dir/slurmctld.pid" >/dev/null; then
    if pgrep -x slurmctld >/dev/null; then die "a slurmctld not started by this script is running (pid $(pgrep -x slurmctld | tr '\n' ' '))"; fi
    say "starting slurmctld"; started=1
    /usr/sbin/slurmctld -f "$conf" 9>&- || { tail -n 20 "$dir/log/slurmctld.log" >&2; die "slurmctld did not start" 2; }
  fi
  wait_for slurmctld scontrol ping || { tail -n 20 "$dir/log/slurmctld.log" >&2; die "slurmctld does not answer" 2; }
  if ! alive "$dir/slurmd.pid" >/dev/null; then
    if pgrep -x slurmd >/dev/null; then die "a slurmd not started by this script is running (pid $(pgrep -x slurmd | tr '\n' ' '))"; fi
    say "starting slurmd"; started=1
    /usr/sbin/slurmd -f "$conf" -N "$node" 9>&- || { tail -n 20 "$dir/log/slurmd.log" >&2; die "slurmd did not start" 2; }
  fi
  # A node left down or drained by an earlier run (e.g. killed daemons) is brought back.
  if sinfo -h -n "$node" -o %t 2>/dev/null | grep -qE '^(down|drain|drng|fail)'; then
    scontrol update nodename="$node" state=resume 2>/dev/null || true
  fi
  wait_for node node_up || { tail -n 20 "$dir/log/slurmd.log" >&2; sinfo >&2 || true; die "node $node does not take jobs" 2; }
  # Freshly started (so no job holds the CPUs): can the node run a job step? slurmstepd
  # needs what a container may deny.
  if [ $started = 1 ]; then
    timeout "$wait_s" srun -n1 -t 1 -J slurm-local-probe true ||
      { tail -n 20 "$dir/log/slurmd.log" >&2; die "a one-task job step (srun true) failed" 2; }
  fi
  say "up: node $node ($(sinfo -h -n "$node" -o %c) CPUs), partition $partition"
}

down() {
  [ -d "$dir" ] || { say "not set up ($dir missing)"; return 0; }
  stop_daemon slurmd "$dir/slurmd.pid"
  stop_daemon slurmctld "$dir/slurmctld.pid"
  # munged only if this script started it (a system munge serves others too).
  if [ -e "$dir/munged.pid" ]; then stop_daemon munged "$dir/munged.pid"; fi
  say "down"
}

status() {
  local rc=0 d
  for d in slurmctld slurmd munged; do
    local p; if p=$(alive "$dir/$d.pid"); then echo "$d: running ($p)"
    elif [ $d = munged ] && munge_ok; then echo "munged: running (not started by this script)"
    else echo "$d: not running"; rc=3; fi
  done
  if [ $rc = 0 ] && node_up; then sinfo -N -n "$node" -o '%N %P %t %c'
  else echo "node $node: not taking jobs"; rc=3; fi
  return $rc
}

[ $# -eq 1 ] || die "usage: $0 up|down|status"
case $1 in
  up|down)
    [ "$(id -u)" -eq 0 ] || die "must run as root (the daemons need it)"
    # One `up` or `down` at a time (two `make test-slurm` of different trees share the cluster).
    # The daemons are started with fd 9 closed, or they would hold the lock for ever.
    mkdir -p "$dir"; exec 9>"$dir/lock"; flock 9
    "$1" ;;
  status) status ;;
  *) die "usage: $0 up|down|status" ;;
esac
