#!/usr/bin/env bash
# slurm_local.sh start DIR | stop DIR: a one-node Slurm cluster on this machine, everything (the
# munge key and socket, slurm.conf, state, spool, logs, pid files) inside DIR, on free ports, so
# it touches no system configuration and several can run side by side. After start, commands
# find it with SLURM_CONF=DIR/slurm.conf. start exits 3 with the reason on stderr when this
# machine cannot run the daemons (not root, a tool missing, a daemon that does not come up).
set -euo pipefail
cmd=$1 dir=$2

cannot() { echo "slurm_local: $*" >&2; stop; exit 3; }

stop() {
    for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munged.pid"; do
        [ -s "$pidfile" ] || continue
        pid=$(cat "$pidfile")
        kill "$pid" 2>/dev/null || true
        for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -9 "$pid" 2>/dev/null || true
        rm -f "$pidfile"
    done
}

free_port() {
    python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

start() {
    [ "$(id -u)" = 0 ] || cannot "the Slurm daemons need root here (slurmd runs jobs as their users)"
    for tool in munged slurmctld slurmd sbatch squeue sinfo; do
        command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] || cannot "$tool not installed (Debian slurm-wlm, munge)"
    done
    export PATH="$PATH:/usr/sbin"
    mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
    chmod 700 "$dir/munge"
    dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
    chmod 400 "$dir/munge/munge.key"
    munged --force --socket="$dir/munge/socket" --key-file="$dir/munge/munge.key" \
        --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munge/seed" ||
        cannot "munged did not start: $(tail -n 2 "$dir/munged.log" 2>/dev/null)"
    local host cpus ctld_port d_port
    host=$(hostname -s)
    cpus=$(nproc)
    ctld_port=$(free_port)
    d_port=$(free_port)
    cat > "$dir/slurm.conf" <<CONF
ClusterName=dronecourse-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
# No cgroups: a container or a CI runner rarely delegates them.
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
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
    export SLURM_CONF="$dir/slurm.conf"
    slurmctld -i -f "$dir/slurm.conf" || cannot "slurmctld did not start: $(tail -n 3 "$dir/slurmctld.log" 2>/dev/null)"
    slurmd -f "$dir/slurm.conf" || cannot "slurmd did not start: $(tail -n 3 "$dir/slurmd.log" 2>/dev/null)"
    # Up when the node is idle (the controller heard from slurmd).
    for _ in $(seq 150); do
        state=$(sinfo -h -N -o %t 2>/dev/null | head -n 1 || true)
        [ "$state" = idle ] && return 0
        sleep 0.2
    done
    cannot "the node did not come up (state '${state:-none}'): $(tail -n 3 "$dir/slurmd.log" 2>/dev/null)"
}

case $cmd in
    start) start ;;
    stop) stop ;;
    *) echo "usage: slurm_local.sh start|stop DIR" >&2; exit 2 ;;
esac
