#!/bin/bash
# The merge of a benchmark sweep: OMPL's own ompl_benchmark_statistics reads every shard's log into
# one database (OUT/benchmark.db, for Planner Arena). It refuses, naming them, when shards are missing.
#SBATCH --job-name=sp-benchmark-merge
#SBATCH --output=%x-%j.out
set -euo pipefail
: "${OUT:?set OUT}" "${SHARDS:?set SHARDS, the task count of the array}"
missing=()
for ((k = 0; k < SHARDS; k++)); do [ -s "$OUT/benchmark-$k.log" ] || missing+=("$k"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "benchmark-merge: missing shards ${missing[*]} of $SHARDS (re-run them: sbatch --array=$(IFS=,; echo "${missing[*]}") ...)" >&2
  exit 2
fi
logs=(); for ((k = 0; k < SHARDS; k++)); do logs+=("$OUT/benchmark-$k.log"); done
rm -f "$OUT/benchmark.db.part"
ompl_benchmark_statistics "${logs[@]}" -d "$OUT/benchmark.db.part"
mv "$OUT/benchmark.db.part" "$OUT/benchmark.db"
