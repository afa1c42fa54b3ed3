#!/usr/bin/env bash
# Stop the daemons slurm-up.sh started (by their recorded PIDs) and remove its slurm.conf.
set -uo pipefail
STATE=${JNS_SLURM_STATE:-/tmp/jns-slurm}
for daemon in slurmd slurmctld munged; do
    file="$STATE/$daemon.pid"
    [ -s "$file" ] || continue
    pid=$(cat "$file")
    kill "$pid" 2>/dev/null
    for _ in $(seq 1 50); do
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
    done
    kill -9 "$pid" 2>/dev/null
    rm -f "$file"
done
if [ -e /etc/slurm/slurm.conf ] && grep -q "^# jns test cluster" /etc/slurm/slurm.conf; then
    rm -f /etc/slurm/slurm.conf
fi
echo "slurm down"
