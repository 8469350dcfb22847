#!/usr/bin/env bash
# CTest "cluster/slurm array job": sdm batch sharded over a real Slurm array job gives the same
# bytes as one local run.
#
#   tests/cluster/slurm_array_test.sh SDM SCRATCH
#
# Starts a private single-node Slurm under SCRATCH/slurm (tests/cluster/slurm-single-node), runs a
# stand-in array job that proves the cluster runs 4 tasks, then fits 8 small targets twice: once
# locally (sdm batch --jobs 1) and once as 4 shards of docs/cluster/sdm-batch.sbatch merged with
# sdm batch --summarize. Every fitted mesh and the summary must match byte for byte. The cluster
# is stopped whatever happens, and the test checks that none of its daemons is left.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 SDM SCRATCH" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
sdm=$(realpath "$1")  # absolute: the array tasks run elsewhere
mkdir -p "$2"
scratch=$(cd "$2" && pwd)
cluster=$scratch/slurm  # the cluster's own directory
work=$scratch/work      # this run's targets, outputs and job logs
node=$here/slurm-single-node
tasks=4

# Each array job's deadline, well inside CTest's TIMEOUT: a hung job fails with a message and the
# EXIT trap still stops the cluster (CTest's timeout kills outright, and no trap runs then).
job_timeout=300

t0=$(date +%s.%N)
elapsed() { awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }
say() { echo "slurm_array_test [$(elapsed) s]: $*"; }
die() { echo "slurm_array_test: FAIL: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work/logs"
cd "$work"

started_pids=()
stop_cluster() {
  local rc=$?
  trap - EXIT
  "$node" stop "$cluster" || { echo "slurm_array_test: FAIL: stopping the cluster failed" >&2; rc=1; }
  exit "$rc"
}
trap stop_cluster EXIT
trap 'exit 130' INT TERM

"$node" start "$cluster"
export SLURM_CONF=$cluster/slurm.conf
for f in "$cluster/run/slurmctld.pid" "$cluster/run/slurmd.pid" "$cluster/munge/munged.pid"; do
  started_pids+=("$(cat "$f")")
done
say "cluster up (pids ${started_pids[*]})"

# Submits an array job of $tasks tasks (sbatch options after NAME), waits for it to end, and checks
# that every task ran to completion with exit status 0 (each task's output: logs/NAME-<index>.out).
# With no accounting, scontrol's job records are where the tasks' states and exit codes are; they
# are kept for MinJobAge (300 s) after a task ends. Polling them also beats sbatch --wait, which
# backs off to polling every 8 and then 32 s.
tasks_said() { sed -E 's/.* ArrayTaskId=([^ ]+) .* JobState=([^ ]+) .* ExitCode=([^ ]+) .*/  task \1: \2, exit code \3/' <<<"$1" >&2; }
run_array() {
  local name=$1 id records deadline=$((SECONDS + job_timeout)); shift
  id=$(sbatch --parsable --array=0-$((tasks - 1)) --chdir "$work" --output "$work/logs/$name-%a.out" "$@") ||
    die "sbatch of the $name array job failed"
  id=${id%%;*}
  while :; do
    records=$(scontrol show job -o "$id" 2>/dev/null) || records=""  # a busy controller: ask again
    [ -n "$records" ] &&
      ! grep -qE 'JobState=(PENDING|CONFIGURING|RUNNING|COMPLETING|SUSPENDED|REQUEUE|RESIZING|SIGNALING|STAGE_OUT)' <<<"$records" &&
      break
    [ $SECONDS -lt $deadline ] || { tasks_said "$records"; die "the $name array job $id did not end within $job_timeout s"; }
    sleep 0.5
  done
  local i line
  for i in $(seq 0 $((tasks - 1))); do
    line=$(grep -E "ArrayJobId=$id ArrayTaskId=$i " <<<"$records" || true)
    [[ $line == *" JobState=COMPLETED "* && $line == *" ExitCode=0:0 "* ]] || {
      tasks_said "$records"
      tail -n 20 "$work/logs/$name-$i.out" >&2 2>/dev/null || true
      die "array task $i of the $name job $id did not complete with exit status 0"
    }
  done
  [ "$(grep -c . <<<"$records")" -eq "$tasks" ] || { tasks_said "$records"; die "the $name job $id has other tasks"; }
}

# The stand-in: each array task writes its index and the task count, nothing else can go wrong.
standin() {
  mkdir -p standin
  run_array standin --wrap 'echo "$SLURM_ARRAY_TASK_ID $SLURM_ARRAY_TASK_COUNT" >standin/task-$SLURM_ARRAY_TASK_ID'
  local i
  for i in $(seq 0 $((tasks - 1))); do
    [ "$(cat "standin/task-$i" 2>/dev/null)" = "$i $tasks" ] ||
      die "stand-in task $i wrote '$(cat "standin/task-$i" 2>/dev/null)', not '$i $tasks'"
  done
  [ "$(ls standin | wc -l)" -eq "$tasks" ] || die "the stand-in wrote $(ls standin) (want $tasks files)"
  say "stand-in array job: $tasks tasks ran"
}

# 8 small targets (each fit of sphere:L2 takes a second or two) and their manifest, with the
# targets' paths relative to it.
make_targets() {
  mkdir -p targets
  local -a specs=(
    "ellipsoid --radii 1x0.7x0.5 --level 2"
    "ellipsoid --radii 1x1x0.4 --level 2"
    "ellipsoid --radii 0.6x0.8x1 --level 2"
    "box --size 1x0.8x0.6 --resolution 3"
    "box --size 1x1x1 --resolution 2"
    "capsule --radius 0.4 --height 1.5 --segments 12"
    "cylinder --radius 0.5 --height 1.2 --segments 12"
    "capsule --radius 0.3 --height 1 --segments 10"
  )
  echo "target,name" >manifest.csv
  local i name
  for i in "${!specs[@]}"; do
    name=t$i-${specs[$i]%% *}
    # shellcheck disable=SC2086  # the spec is a kind followed by its options
    "$sdm" primitive ${specs[$i]} -o "targets/$name.off"
    echo "targets/$name.off,$name" >>manifest.csv
  done
}

# sdm batch sharded over the array job against one local run: the same bytes.
sdm_batch_on_slurm() {
  make_targets
  "$sdm" batch sphere:L2 --manifest manifest.csv -o local --jobs 1 --seed 1 --progress none
  say "local run: $(ls local/*.glb | wc -l) fits"

  run_array sdm-batch --export="ALL,SDM=$sdm,TEMPLATE=sphere:L2,MANIFEST=$work/manifest.csv,OUT=$work/cluster" \
    "$root/docs/cluster/sdm-batch.sbatch" --seed 1 --progress none
  local i
  for i in $(seq 0 $((tasks - 1))); do
    [ -f "cluster/summary.shard-$i-of-$tasks.json" ] || die "array task $i left no cluster/summary.shard-$i-of-$tasks.json"
  done
  "$sdm" batch --summarize cluster
  say "array job: $tasks shards, merged"

  local n=0 f
  for f in local/*.glb; do
    cmp "$f" "cluster/${f#local/}" || die "cluster/${f#local/} differs from $f"
    n=$((n + 1))
  done
  [ "$n" -eq 8 ] || die "the local run wrote $n meshes, not 8"
  [ "$(ls cluster/*.glb | wc -l)" -eq "$n" ] || die "the cluster run wrote other meshes: $(ls cluster/*.glb)"
  cmp local/summary.json cluster/summary.json || die "cluster/summary.json differs from local/summary.json"
  say "all $n meshes and summary.json byte-identical"
}

standin
sdm_batch_on_slurm

# Stop here, not in the trap, to check that nothing of the cluster is left.
trap - EXIT
"$node" stop "$cluster" || die "stopping the cluster failed"
running() {  # process $1 exists and has not finished (a zombie only waits for init to reap it)
  local state
  state=$(awk '{ sub(/^.*\) /, ""); print $1 }' "/proc/$1/stat" 2>/dev/null || true)
  [ -n "$state" ] && [ "$state" != Z ]
}
for pid in "${started_pids[@]}"; do
  ! running "$pid" || die "process $pid ($(cat "/proc/$pid/comm" 2>/dev/null)) is still running"
done
# Nor any other daemon of this cluster (slurmscriptd, a slurmstepd): the ones started by
# slurm-single-node carry its SLURM_CONF in their environment or its directory in their arguments.
left=""
for proc in /proc/[0-9]*; do
  read -r comm 2>/dev/null <"$proc/comm" || continue
  case $comm in slurmctld | slurmd | slurmstepd | slurmscriptd | munged) ;; *) continue ;; esac
  running "${proc#/proc/}" || continue
  { tr '\0' '\n' <"$proc/environ" | grep -qxF "SLURM_CONF=$SLURM_CONF" ||
    tr '\0' ' ' <"$proc/cmdline" | grep -qF "$cluster/"; } 2>/dev/null || continue
  left+=" ${proc#/proc/} ($comm)"
done
[ -z "$left" ] || die "processes of the cluster are left:$left"
# No socket left listening on the cluster's ports (state 0A: LISTEN) and no MUNGE socket.
for port in $(sed -n 's/^\(SlurmctldPort\|SlurmdPort\)=//p' "$SLURM_CONF"); do
  awk -v p="$(printf ':%04X' "$port")" 'NR > 1 && substr($2, length($2) - 4) == p && $4 == "0A" { exit 1 }' \
    /proc/net/tcp /proc/net/tcp6 || die "port $port still has a listener"
done
[ ! -e "$cluster/munge/munge.socket" ] || die "the MUNGE socket is left"
say "cluster stopped, nothing left running or listening"
