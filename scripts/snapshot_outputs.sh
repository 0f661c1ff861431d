#!/usr/bin/env bash
# Writes the CLI's JSON outputs on every bundled map and scene, and `reproduce --trials 50`, into
# DIR with the timing fields removed, so that a refactoring can be checked byte for byte:
#   scripts/snapshot_outputs.sh build/bin/sensorplan before/ ; (change) ; ... after/ ; diff -r before after
set -euo pipefail
CLI=${1:?usage: snapshot_outputs.sh CLI DIR}
OUT=${2:?usage: snapshot_outputs.sh CLI DIR}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$OUT"
strip() {  # drop wall-clock fields, keep everything else in order
  python3 -c '
import json, sys
TIMING = {"plan_seconds", "wall_seconds", "seconds", "time_seconds", "elapsed_seconds"}
def walk(x):
    if isinstance(x, dict):
        return {k: walk(v) for k, v in x.items() if k not in TIMING}
    if isinstance(x, list):
        return [walk(v) for v in x]
    return x
print(json.dumps(walk(json.load(sys.stdin)), indent=1))'
}
for map in "$ROOT"/environments/maps/*.map; do
  name=$(basename "$map" .map)
  # 1,1 where it is free (every map but the game map), else the first free cell from the top left.
  start=$(python3 - "$map" <<'PY'
import sys
rows = open(sys.argv[1]).read().split("map\n", 1)[1].split()
free = lambda x, y: rows[y][x] in ".GS"
if len(rows) > 1 and len(rows[1]) > 1 and free(1, 1):
    print("1,1"); sys.exit()
for y in range(len(rows)):
    for x in range(len(rows[y])):
        if free(x, y):
            print(f"{x},{y}"); sys.exit()
PY
)
  for alg in osp pdfs dfs cover-osp cover-pdfs cover-pdfs-forget cell-closing; do
    args=(grid --map "$map" --algorithm "$alg" --start "$start" --json --log-moves)
    case $alg in osp|pdfs|dfs) args+=(--goal "$(python3 - "$map" <<'PY'
import sys
rows = open(sys.argv[1]).read().split("map\n", 1)[1].split()
for y in range(len(rows) - 1, -1, -1):
    for x in range(len(rows[y]) - 1, -1, -1):
        if rows[y][x] in ".GS":
            print(f"{x},{y}"); sys.exit()
PY
)");; esac
    "$CLI" "${args[@]}" 2>/dev/null | strip > "$OUT/grid-$name-$alg.json" || echo "exit $?" > "$OUT/grid-$name-$alg.json"
  done
done
for scene in "$ROOT"/environments/*.yaml; do
  name=$(basename "$scene" .yaml)
  for planner in OSP PDFS; do
    "$CLI" plan --scene "$scene" --planner "$planner" --json 2>/dev/null | strip > "$OUT/plan-$name-$planner.json" || true
    "$CLI" cover --scene "$scene" --planner "$planner" --json 2>/dev/null | strip > "$OUT/cover-$name-$planner.json" || true
  done
done
"$CLI" reproduce --trials 50 --json 2>/dev/null | strip > "$OUT/reproduce-50.json"
echo "snapshot in $OUT: $(ls "$OUT" | wc -l) files"
