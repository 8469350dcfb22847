#!/usr/bin/env bash
# One shard of an `sdm batch` run per task of a Slurm array job (see docs/cluster.md).
#
# Submit from a directory every node sees (the manifest, its targets and OUT must be on shared
# storage), one array task per shard:
#   sbatch --array=0-3 --export=ALL,TEMPLATE=sphere:L2,MANIFEST=targets.csv,OUT=fits \
#          docs/cluster/sdm-batch.sbatch [more sdm batch options, e.g. --seed 1]
# Once every task has ended (sbatch --wait waits for that and exits with the highest task exit
# status), merge the shards' summaries into OUT/summary.json:
#   sdm batch --summarize fits
#
# sdm batch takes its shard index from SLURM_ARRAY_TASK_ID (less SLURM_ARRAY_TASK_MIN, so
# --array=1-4 works too); the shard count is the number of array tasks. Set SDM to the sdm
# binary when it is not on the nodes' PATH. --cpus-per-task=N gives each shard N fits at once.
#SBATCH --job-name=sdm-batch
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
: "${TEMPLATE:?set TEMPLATE, e.g. sbatch --export=ALL,TEMPLATE=sphere:L2,MANIFEST=...,OUT=...}"
: "${MANIFEST:?set MANIFEST, the CSV naming the targets (sbatch --export=ALL,...,MANIFEST=...)}"
: "${OUT:?set OUT, the output directory every shard writes into (sbatch --export=ALL,...,OUT=...)}"
: "${SLURM_ARRAY_TASK_COUNT:?submit as an array job: sbatch --array=0-N ...}"

exec "${SDM:-sdm}" batch "$TEMPLATE" --manifest "$MANIFEST" -o "$OUT" \
  --shard-count "$SLURM_ARRAY_TASK_COUNT" --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
