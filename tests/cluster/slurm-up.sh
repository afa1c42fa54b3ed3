#!/usr/bin/env bash
# Start a one-node SLURM cluster on loopback for the workflow's SLURM test: munged, slurmctld
# and slurmd, no accounting. Installs Debian's slurm-wlm and munge when missing (needs root).
# The daemons' PIDs and logs go to $JNS_SLURM_STATE (default /tmp/jns-slurm); slurm-down.sh
# stops exactly those. Prints "slurm up" once the node is idle.
set -euo pipefail
STATE=${JNS_SLURM_STATE:-/tmp/jns-slurm}
CONF=/etc/slurm/slurm.conf  # the jobstep plugin strips SLURM_* variables: SLURM_CONF cannot move it
MARK="# jns test cluster"

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge >"/tmp/jns-slurm-apt.log" 2>&1
fi
if [ -e "$CONF" ] && ! grep -q "^$MARK" "$CONF"; then
    echo "slurm-up: $CONF exists and is not jns' test config: refusing to replace it" >&2
    exit 1
fi
mkdir -p "$STATE/ctld" "$STATE/d" /etc/slurm

# munge: its own user, /run/munge first, a key readable by munge only
mkdir -p /run/munge /var/log/munge /var/lib/munge
chown munge:munge /run/munge /var/log/munge /var/lib/munge
if [ ! -s /etc/munge/munge.key ]; then
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
fi
chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key
setpriv --reuid=munge --regid=munge --init-groups /usr/sbin/munged --foreground >"$STATE/munged.log" 2>&1 &
echo $! >"$STATE/munged.pid"

HOST=$(hostname -s)
MEMORY=$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)
cat >"$CONF" <<CONFIG
$MARK (tests/cluster/slurm-up.sh); removed by slurm-down.sh
ClusterName=jns
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/d
SlurmctldPidFile=$STATE/slurmctld.pidfile
SlurmdPidFile=$STATE/slurmd.pidfile
SlurmctldLogFile=$STATE/slurmctld.log
SlurmdLogFile=$STATE/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
ReturnToService=2
# squeue only sees finished jobs this long: at least 3 times the first status-check delay
MinJobAge=300
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$MEMORY State=UNKNOWN
PartitionName=debug Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONFIG

/usr/sbin/slurmctld -D -i >"$STATE/slurmctld.out" 2>&1 &
echo $! >"$STATE/slurmctld.pid"
/usr/sbin/slurmd -D -N "$HOST" >"$STATE/slurmd.out" 2>&1 &
echo $! >"$STATE/slurmd.pid"

for _ in $(seq 1 60); do
    if [ "$(sinfo -h -o %T 2>/dev/null | head -1)" = "idle" ]; then
        echo "slurm up"
        exit 0
    fi
    sleep 0.5
done
echo "slurm-up: the node did not become idle in 30 s; see $STATE/*.log" >&2
exit 1
