#!/bin/bash
# The merge of a reproduce sweep's shards (queued by submit.sh with --dependency=afterok on the
# array): OUT/results.json, OUT/results.csv and the plots in OUT/plots, as one unsharded run writes
# them. A missing shard makes it exit 2 naming the shard numbers, and nothing is written.
#SBATCH --job-name=sp-reproduce-merge
#SBATCH --output=%x-%j.out
set -euo pipefail
: "${SENSORPLAN:=sensorplan}" "${OUT:?set OUT, the folder of the shards}"
shopt -s nullglob
shards=("$OUT"/shard-*.json)
"$SENSORPLAN" reproduce --merge "${shards[@]}" --json > "$OUT/results.json.part"
"$SENSORPLAN" reproduce --merge "${shards[@]}" --csv "$OUT/results.csv" --plots "$OUT/plots"
mv "$OUT/results.json.part" "$OUT/results.json"
