#!/bin/bash
# The same sweeps without a cluster: the shards are plain commands, so GNU parallel (Debian's
# `parallel`) runs them over this machine's cores, or over several machines with --sshlogin.
#   examples/slurm/parallel.sh reproduce N OUT [TRIALS]
#   examples/slurm/parallel.sh benchmark N OUT SCENE RUNS [PLANNERS]
set -euo pipefail
kind=${1:?usage: parallel.sh reproduce|benchmark N OUT ...}
N=${2:?shard count}
OUT=${3:?output folder}
S=${SENSORPLAN:-sensorplan}
SEED=${SEED:-1}
mkdir -p "$OUT"
case $kind in
  reproduce)
    trials=(); [ -n "${4:-}" ] && trials=(--trials "$4")
    parallel --halt now,fail=1 "$S reproduce --seed $SEED ${trials[*]} --threads 1 --shard {}/$N --json > $OUT/shard-{}.json.part && mv $OUT/shard-{}.json.part $OUT/shard-{}.json" ::: $(seq 0 $((N - 1)))
    "$S" reproduce --merge "$OUT"/shard-*.json --json > "$OUT/results.json" ;;
  benchmark)
    scene=${4:?scene}; runs=${5:?runs}; planners=${6:-OSP,PDFS,RRTConnect}
    parallel --halt now,fail=1 "$S benchmark --scene $scene --planners $planners --runs $runs --seed $SEED --shard {}/$N --log $OUT/benchmark-{}.log > /dev/null" ::: $(seq 0 $((N - 1)))
    rm -f "$OUT/benchmark.db"
    ompl_benchmark_statistics "$OUT"/benchmark-*.log -d "$OUT/benchmark.db" ;;
  *) echo "parallel.sh: the sweep is reproduce or benchmark, not '$kind'" >&2; exit 2 ;;
esac
