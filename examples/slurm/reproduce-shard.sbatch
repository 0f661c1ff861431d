#!/bin/bash
# One shard of a `sensorplan reproduce` sweep, as a Slurm array task: task K of N runs trials
# K, K+N, K+2N, ... of every problem set and writes OUT/shard-K.json (written whole or not at all).
#   sbatch --array=0-3 --export=ALL,SENSORPLAN=...,OUT=...,TRIALS=200,SEED=1 reproduce-shard.sbatch
# (submit.sh does this and queues the merge after it.)
#SBATCH --job-name=sp-reproduce
#SBATCH --cpus-per-task=2
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
: "${SENSORPLAN:=sensorplan}" "${OUT:?set OUT, the folder for the shards}" "${SEED:=1}"
K=${SLURM_ARRAY_TASK_ID:?run as an array task (sbatch --array=0-N)}
N=${SLURM_ARRAY_TASK_COUNT:?}
args=(reproduce --seed "$SEED" --shard "$K/$N" --json --threads "${SLURM_CPUS_PER_TASK:-0}")
[ -n "${TRIALS:-}" ] && args+=(--trials "$TRIALS")
for f in ${FIGURES:-}; do args+=(--figure "$f"); done
mkdir -p "$OUT"
"$SENSORPLAN" "${args[@]}" > "$OUT/shard-$K.json.part"
mv "$OUT/shard-$K.json.part" "$OUT/shard-$K.json"  # a killed task leaves no shard-K.json: the merge names it
