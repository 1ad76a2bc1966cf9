#!/bin/sh
# tests/slurm-cluster.sh -- a one-node Slurm cluster on this machine, for
# tests/test-slurm.sh and for trying the README's "On a cluster" by hand:
#
#   tests/slurm-cluster.sh start DIR   # then: export SLURM_CONF=DIR/slurm.conf
#   tests/slurm-cluster.sh stop DIR
#
# start: munged, slurmctld and slurmd (Debian's munge and slurm-wlm, as
# root) with a slurm.conf, a MUNGE key, state and spool folders of their own
# in DIR, on free ports of 127.0.0.1 above 20000; the node wbnode with
# CPUs=2, the partition wb; the daemons (and so the jobs) at nice 10.  Exit 0
# once the node is idle with 2 CPUs (one line "cluster: ..." on stdout),
# 1 with one line on stderr when a daemon does not come up (stop cleans up),
# 3 when slurmd cannot run on this machine (no cgroup filesystem: a chroot).
# stop: cancels every job of the cluster, shuts it down and ends the
# daemons by their pid files in DIR (kill -9 after 10 s); leaves DIR.
# Support code: explains no physics.
set -u
usage() { echo "usage: tests/slurm-cluster.sh start|stop DIR" >&2; exit 2; }
[ $# = 2 ] || usage
c=$2
export SLURM_CONF="$c/slurm.conf"

# A free TCP port of 127.0.0.1 (none listening), above 20000.
free_port() {
  while :; do
    p=$(awk 'BEGIN { srand(); print 20000 + int(rand() * 40000) }')
    ss -Htln "sport = :$p" 2> /dev/null | grep -q . || { echo "$p"; return; }
    sleep 1
  done
}

stop() {
  # every job of this cluster, then its daemons, then munged: by their pid files
  if [ -s "$c/slurmctld.pid" ]; then
    timeout 10 scancel --quiet --user=root 2> /dev/null
    i=0; while [ $i -lt 20 ] && [ -n "$(timeout 5 squeue -h 2> /dev/null)" ]; do sleep 1; i=$((i + 1)); done
    timeout 10 scontrol shutdown > /dev/null 2>&1
  fi
  for f in slurmd slurmctld munged; do
    [ -s "$c/$f.pid" ] || continue
    pid=$(cat "$c/$f.pid")
    i=0; while [ $i -lt 10 ] && kill -0 "$pid" 2> /dev/null; do sleep 1; i=$((i + 1)); [ $i = 5 ] && kill "$pid" 2> /dev/null; done
    kill -9 "$pid" 2> /dev/null
  done
  return 0
}

start() {
  mkdir -p "$c/state" "$c/spool" || exit 1
  host=$(hostname -s)
  ctl_port=$(free_port); d_port=$(free_port)
  while [ "$d_port" = "$ctl_port" ]; do d_port=$(free_port); done
  mungekey --create --keyfile="$c/munge.key" > /dev/null 2>&1 || dd if=/dev/urandom of="$c/munge.key" bs=128 count=1 2> /dev/null
  chmod 600 "$c/munge.key"
  munged --force --key-file="$c/munge.key" --socket="$c/munge.sock" --pid-file="$c/munged.pid" \
    --log-file="$c/munged.log" --seed-file="$c/munged.seed" > "$c/munged.out" 2>&1 ||
    { echo "slurm-cluster.sh: munged did not start: $(tail -1 "$c/munged.out")" >&2; exit 1; }
  cat > "$SLURM_CONF" <<EOF
# a one-node cluster of tests/slurm-cluster.sh: this machine, 2 CPUs
ClusterName=wbtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$c/munge.sock
StateSaveLocation=$c/state
SlurmdSpoolDir=$c/spool
SlurmctldPidFile=$c/slurmctld.pid
SlurmdPidFile=$c/slurmd.pid
SlurmctldLogFile=$c/slurmctld.log
SlurmdLogFile=$c/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=2
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
KillWait=5
NodeName=wbnode NodeHostname=$host NodeAddr=127.0.0.1 CPUs=2 RealMemory=2000 State=UNKNOWN
PartitionName=wb Nodes=wbnode Default=YES MaxTime=INFINITE State=UP
EOF
  # The daemons (and so the jobs) run at nice 10: the machine is shared.
  nice -n 10 slurmctld > "$c/slurmctld.out" 2>&1 && nice -n 10 slurmd -N wbnode > "$c/slurmd.out" 2>&1
  rc=$?
  i=0
  while [ $rc = 0 ] && [ $i -lt 30 ] && [ "$(timeout 5 sinfo -h -n wbnode -o %T 2> /dev/null)" != idle ]; do sleep 1; i=$((i + 1)); done
  st=$(timeout 5 sinfo -h -n wbnode -o '%T %c' 2> /dev/null)
  if [ "$st" = "idle 2" ]; then echo "cluster: node wbnode idle with 2 CPUs (ports $ctl_port, $d_port; SLURM_CONF=$SLURM_CONF)"
  elif grep -q 'No filesystem mounted on /sys/fs/cgroup' "$c/slurmd.log" 2> /dev/null; then
    echo "slurm-cluster.sh: slurmd cannot run here: no cgroup filesystem is mounted on /sys/fs/cgroup (a chroot or a container without one)" >&2; exit 3
  else echo "slurm-cluster.sh: the one-node cluster did not come up (sinfo: '$st'; $(tail -1 "$c/slurmctld.log" 2> /dev/null))" >&2; exit 1; fi
}

case $1 in
  start) start ;;
  stop) stop ;;
  *) usage ;;
esac
