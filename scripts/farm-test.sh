#!/usr/bin/env bash
# The farm recipe of docs/farm.md, for real, on this machine: a single-node Slurm (munged,
# slurmctld and slurmd from Debian's munge and slurm-wlm, a generated minimal slurm.conf, all in a
# temporary folder, on their own ports and socket), an array job whose every task bakes its
# --slice of a project list, and a check that every file the farm wrote equals, byte for byte,
# what one local batch over the same list writes. The daemons are stopped on any exit.
#
# usage: scripts/farm-test.sh [TEXSTITCH [PROJECTS [TASKS]]]
#   TEXSTITCH  the executable (default build/app/texstitch)
#   PROJECTS   how many projects in the list (default 24, at least 20)
#   TASKS      array tasks (default 4)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
TEXSTITCH=$(realpath "${1:-build/app/texstitch}")
PROJECTS=${2:-24}
TASKS=${3:-4}
[ -x "$TEXSTITCH" ] || { echo "farm-test: $TEXSTITCH is not built" >&2; exit 2; }
[ "$PROJECTS" -ge 20 ] || { echo "farm-test: use at least 20 projects" >&2; exit 2; }

scripts/deps.sh --farm

WORK=$(mktemp -d /tmp/texstitch-farm-XXXXXX)
chmod 755 "$WORK"
PIDS=()
cleanup() {
  local code=$?
  for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ "$code" -ne 0 ]; then
    echo "farm-test: failed; the daemons' logs:" >&2
    tail -n 20 "$WORK"/*.log >&2 2>/dev/null || true
  fi
  rm -rf "$WORK"
  exit "$code"
}
trap cleanup EXIT INT TERM

# A port pair nobody listens on.
free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
CTL_PORT=$(free_port)
D_PORT=$(free_port)
while [ "$D_PORT" = "$CTL_PORT" ]; do D_PORT=$(free_port); done
NODE=texstitch-node
HOST=$(hostname -s)

# munge: its own key, socket, log and seed.
mkdir -p "$WORK/munge" && chmod 700 "$WORK/munge"
dd if=/dev/urandom of="$WORK/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$WORK/munge/munge.key"
munged --force --foreground --socket="$WORK/munge/munge.socket" \
  --key-file="$WORK/munge/munge.key" --log-file="$WORK/munged.log" \
  --pid-file="$WORK/munge/munged.pid" --seed-file="$WORK/munge/munged.seed" 2>>"$WORK/munged.log" &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$WORK/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$WORK/munge/munge.socket" ] || { echo "farm-test: munged did not start" >&2; exit 1; }

# Slurm: one node with this machine's cores, one partition, root runs everything.
mkdir -p "$WORK/state" "$WORK/spool"
CPUS=$(nproc)
cat >"$WORK/slurm.conf" <<EOF
ClusterName=texstitch
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$CTL_PORT
SlurmdPort=$D_PORT
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$WORK/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
PlugStackConfig=$WORK/plugstack.conf
NodeName=$NODE NodeAddr=127.0.0.1 NodeHostname=$HOST CPUs=$CPUS RealMemory=1000 State=UNKNOWN
PartitionName=farm Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
: >"$WORK/plugstack.conf"
export SLURM_CONF=$WORK/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" >>"$WORK/slurmctld.log" 2>&1 &
PIDS+=($!)
slurmd -D -N "$NODE" -f "$SLURM_CONF" >>"$WORK/slurmd.log" 2>&1 &
PIDS+=($!)
for _ in $(seq 100); do
  sinfo -h -N -o '%T' 2>/dev/null | grep -qE '^idle' && break
  sleep 0.2
done
sinfo -h -N -o '%T' | grep -qE '^idle' || { echo "farm-test: the node did not come up" >&2; exit 1; }

# The projects and their list, and the local batch to compare with.
python3 bench/batch_projects.py "$PROJECTS" "$WORK/projects" "$ROOT/../shared/assets" --light
LIST=$WORK/projects/list.txt
"$TEXSTITCH" bake --list "$LIST" -o "$WORK/local" 2>"$WORK/local.log"

# The array job of docs/farm.md: task i of TASKS bakes slice i/TASKS.
cat >"$WORK/bake-array.sh" <<EOF
#!/bin/sh
#SBATCH --job-name=texstitch-bake
#SBATCH --cpus-per-task=1
#SBATCH --output=$WORK/task-%a.log
exec "$TEXSTITCH" bake --list "$LIST" --slice "\$SLURM_ARRAY_TASK_ID/\$SLURM_ARRAY_TASK_COUNT" \\
  --jobs 1 -o "$WORK/farm"
EOF
START=$(date +%s)
sbatch --wait --array="0-$((TASKS - 1))" "$WORK/bake-array.sh" >"$WORK/sbatch.out"
echo "farm-test: array job $(cut -d' ' -f4 "$WORK/sbatch.out") of $TASKS tasks done in $(( $(date +%s) - START )) s"

# Every task baked its share, and only it.
total=0
for i in $(seq 0 $((TASKS - 1))); do
  n=$(grep -c '] baked ' "$WORK/task-$i.log" || true)
  total=$((total + n))
  grep -q "batch: $n baked, 0 skipped (up to date), 0 failed" "$WORK/task-$i.log" || {
    echo "farm-test: task $i did not bake cleanly:" >&2; cat "$WORK/task-$i.log" >&2; exit 1; }
done
[ "$total" -eq "$PROJECTS" ] || { echo "farm-test: the tasks baked $total of $PROJECTS" >&2; exit 1; }
# Byte for byte what the local batch wrote: the same folders, the same files, the same bytes.
diff -r "$WORK/local" "$WORK/farm" >"$WORK/diff.txt" || {
  echo "farm-test: the farm's outputs differ from the local batch's:" >&2; head "$WORK/diff.txt" >&2; exit 1; }
files=$(find "$WORK/farm" -type f -not -name '.*' | wc -l)
[ "$files" -ge "$PROJECTS" ] || { echo "farm-test: only $files textures" >&2; exit 1; }
echo "farm-test: $PROJECTS projects in $TASKS slices: $files textures, byte for byte the local batch's"
