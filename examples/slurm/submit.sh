#!/bin/bash
# Submits a sweep as a Slurm job array of N shards and its merge, queued to start when every task
# of the array has succeeded (--dependency=afterok). Prints the two job ids.
#   examples/slurm/submit.sh reproduce N OUT [TRIALS]           e.g. submit.sh reproduce 4 /scratch/sweep 200
#   examples/slurm/submit.sh benchmark N OUT SCENE RUNS [PLANNERS]
# To resume after failed tasks, re-submit only those: the merge names them, e.g.
#   sbatch --array=1,3 --export=ALL,OUT=...,... reproduce-shard.sbatch   (then the merge job again).
# SENSORPLAN (default: sensorplan on PATH) and SEED (default 1) are passed on; any further sbatch
# options (partition, account, time) go in SBATCH_* environment variables, which sbatch reads.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
kind=${1:?usage: submit.sh reproduce|benchmark N OUT ...}
N=${2:?shard count}
OUT=$(mkdir -p "${3:?output folder}" && cd "$3" && pwd)
export SENSORPLAN=${SENSORPLAN:-$(command -v sensorplan || echo sensorplan)} SEED=${SEED:-1} OUT SHARDS=$N
cd "$OUT"  # the jobs' .out files go here
case $kind in
  reproduce) export TRIALS=${4:-} ;;
  benchmark) export SCENE=${4:?scene} RUNS=${5:?runs} PLANNERS=${6:-OSP,PDFS,RRTConnect} ;;
  *) echo "submit.sh: the sweep is reproduce or benchmark, not '$kind'" >&2; exit 2 ;;
esac
array=$(sbatch --parsable --array=0-$((N - 1)) --export=ALL "$here/$kind-shard.sbatch")
merge=$(sbatch --parsable --dependency=afterok:"${array%%;*}" --export=ALL "$here/$kind-merge.sbatch")
echo "$array $merge"
