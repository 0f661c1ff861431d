#!/usr/bin/env bash
# Runs the benchmarks quoted in docs/BENCHMARKS.md; logs and summaries go to docs/benchmarks/.
# Usage: scripts/run_benchmarks.sh [build-dir]   (about 10 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build}/bin/sensorplan"
out=docs/benchmarks
mkdir -p "$out"
run() {  # name, then benchmark arguments
    local name=$1; shift
    echo "== $name: sensorplan benchmark $*" | tee "$out/$name.txt"
    "$bin" benchmark "$@" --log "$out/$name.log" 2>/dev/null | tee -a "$out/$name.txt"
}
run 2link-boxes --scene environments/2link-boxes.yaml --planners OSP,PDFS,DFS,RRT,RRTConnect,PRM,LazyPRM --runs 20 --time 10
run 3link-boxes --scene environments/3link-boxes.yaml --planners OSP,PDFS,DFS,RRT,RRTConnect,PRM,LazyPRM --runs 20 --time 10
run 2link-unreachable-wall --scene environments/2link-unreachable-wall.yaml --planners OSP,PDFS,DFS,RRT,RRTConnect,PRM,LazyPRM --runs 5 --time 5
for n in 2 3 4 5; do
    run horn-$n --scene environments/horn-$n.yaml --planners OSP,PDFS,DFS,RRT,RRTConnect,PRM,EST,KPIECE1 --runs 10 --time 10
done
