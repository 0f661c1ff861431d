#!/bin/bash
# One shard of a `sensorplan benchmark` sweep, as a Slurm array task: task K of N runs its block of
# run indices of every planner and writes OMPL's benchmark log OUT/benchmark-K.log.
#   sbatch --array=0-3 --export=ALL,SENSORPLAN=...,OUT=...,SCENE=2link-boxes,PLANNERS=OSP,PDFS,RRTConnect,RUNS=40,SEED=1 benchmark-shard.sbatch
#SBATCH --job-name=sp-benchmark
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
: "${SENSORPLAN:=sensorplan}" "${OUT:?set OUT}" "${SCENE:?set SCENE}" "${SEED:=1}" "${RUNS:=10}" "${TIME:=10}"
: "${PLANNERS:=OSP,PDFS,RRTConnect}"
K=${SLURM_ARRAY_TASK_ID:?run as an array task (sbatch --array=0-N)}
N=${SLURM_ARRAY_TASK_COUNT:?}
mkdir -p "$OUT"
"$SENSORPLAN" benchmark --scene "$SCENE" --planners "$PLANNERS" --runs "$RUNS" --time "$TIME" --seed "$SEED" \
  --shard "$K/$N" --log "$OUT/benchmark-$K.log"  # the log is written whole or not at all
