#!/usr/bin/env bash
# The real-arm scenes (environments/arms) run by OSP and PDFS (the default marking, adaptive) and by
# OMPL's RRTConnect, LazyPRM and PRM (10 s, seed 1), every one sensing through the same
# ArmMotionValidator (CollisionWorld::motionFree), then covered by OSP and PDFS (default marking,
# with the reachability oracle); prints the Markdown tables of docs/BENCHMARKS.md.
#   scripts/arm_benchmarks.sh build/bin/sensorplan OUTDIR      (about 10 minutes on 2 cores)
#   scripts/arm_benchmarks.sh --table OUTDIR                   (tables only, from an earlier run)
set -euo pipefail
if [ "${1:-}" != "--table" ]; then
  CLI=${1:?usage: arm_benchmarks.sh CLI OUTDIR}
  OUT=${2:?usage: arm_benchmarks.sh CLI OUTDIR}
  mkdir -p "$OUT"
  for s in ur5-table-bins panda-shelf ur5-pillar-unreachable panda-fine-shelf; do
    for p in OSP PDFS; do
      /usr/bin/time -f "%e %M" -o "$OUT/plan-$s-$p.time" "$CLI" plan --scene $s --planner $p --json > "$OUT/plan-$s-$p.json"
    done
    for p in RRTConnect LazyPRM PRM; do
      /usr/bin/time -f "%e %M" -o "$OUT/plan-$s-$p.time" "$CLI" plan --scene $s --planner $p --time 10 --seed 1 --json > "$OUT/plan-$s-$p.json"
    done
  done
  for s in ur5-table-bins panda-shelf; do
    for p in OSP PDFS; do
      /usr/bin/time -f "%e %M" -o "$OUT/cover-$s-$p.time" "$CLI" cover --scene $s --planner $p --json > "$OUT/cover-$s-$p.json"
    done
  done
else
  OUT=${2:?usage: arm_benchmarks.sh --table OUTDIR}
fi
python3 - "$OUT" <<'PY'
import json, os, sys
out = sys.argv[1]
def load(name):
    j, t = os.path.join(out, name + ".json"), os.path.join(out, name + ".time")
    if not os.path.exists(j) or os.path.getsize(j) == 0:
        return None, None
    times = open(t).read().split() if os.path.exists(t) else []
    return json.load(open(j)), (float(times[-2]), int(times[-1]) // 1024) if len(times) >= 2 else None
print("| scene | planner | result | moves (failed) | motion checks | state checks | plan s | wall s (process) | peak MB |")
print("|---|---|---|---|---|---|---|---|---|")
for s in ["ur5-table-bins", "panda-shelf", "ur5-pillar-unreachable", "panda-fine-shelf"]:
    for p in ["OSP", "PDFS", "RRTConnect", "LazyPRM", "PRM"]:
        j, t = load(f"plan-{s}-{p}")
        if j is None:
            print(f"| {s} | {p} | not run | | | | | | |"); continue
        if "moves" in j:
            res = "reached" if j["reached"] else ("proved unreachable" if j["unreachable"] else "stopped")
            mv = f'{j["moves"]} ({j["failed_moves"]})'
        else:
            res = "exact path" if j["reached"] else ("approximate" if j.get("approximate") else "no path in 10 s")
            mv = "–"
        print(f'| {s} | {p} | {res} | {mv} | {j["motion_checks"]} | {j["state_checks"]} | {j["plan_seconds"]:.3g} | '
              f'{t[0] if t else "?"} | {t[1] if t else "?"} |')
print()
print("| scene | planner | covered / reachable (oracle) / mapped cells | moves (failed) | motion checks | marks | wall s (process, oracle included) | peak MB |")
print("|---|---|---|---|---|---|---|---|")
for s in ["ur5-table-bins", "panda-shelf"]:
    for p in ["OSP", "PDFS"]:
        j, t = load(f"cover-{s}-{p}")
        if j is None:
            print(f"| {s} | {p} | not run | | | | | |"); continue
        print(f'| {s} | {p} | {j["covered_cells"]} / {j["reachable_cells"]} / {j["mapped_cells"]} | {j["moves"]} ({j["failed_moves"]}) | '
              f'{j["motion_checks"]} | {j["marks"]} | {t[0] if t else "?"} | {t[1] if t else "?"} |')
PY
