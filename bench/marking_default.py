#!/usr/bin/env python3
"""The marking default against focused and incremental on every bundled arm scene, side by side.

For each scene (environments/*.yaml, environments/arms/*.yaml), command (plan, cover), planner
(OSP, PDFS) and marking, runs `sensorplan CMD --scene S --planner P --marking M --json`, the
markings interleaved, REPS times; reports the median plan_seconds per marking, the default's ratio
to the better of the others, marks, and whether every marking made the same moves (trajectory,
failed moves, moves). A run over --timeout seconds is reported as such.

    bench/marking_default.py --cli build/bin/sensorplan --reps 3 --markings focused,incremental,adaptive
    bench/marking_default.py --cli build/bin/sensorplan --grids 1024 --reps 3   # random grids instead

--grids SIDE: scripts/performance.py's random maps (20% blocked, 3 seeds, corner to corner and the
goal walled in), `grid --algorithm osp|pdfs --marking M`, the same columns.
"""
import argparse
import glob
import hashlib
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cli, cmd, scene, planner, marking, timeout):
    args = [cli, cmd, "--scene", scene, "--planner", planner, "--marking", marking, "--json"]
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    if p.returncode != 0:
        return dict(error=p.stderr.strip()[:200])
    j = json.loads(p.stdout)
    moves = hashlib.sha1(json.dumps([j.get("trajectory"), j.get("failed_moves"), j.get("moves"),
                                     j.get("reached"), j.get("unreachable")]).encode()).hexdigest()[:10]
    return dict(seconds=j["plan_seconds"], marks=j["marks"], moves=j["moves"], failed=j["failed_moves"], hash=moves)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", required=True)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--markings", default="focused,incremental,adaptive")
    ap.add_argument("--default", default="adaptive", help="the marking whose ratio is reported")
    ap.add_argument("--commands", default="plan,cover")
    ap.add_argument("--planners", default="OSP,PDFS")
    ap.add_argument("--scenes", default="", help="comma-separated scene names (default: all bundled)")
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("--json-out", default="")
    ap.add_argument("--grids", type=int, default=0, help="measure random SIDE x SIDE grids instead of the scenes")
    a = ap.parse_args()
    if a.grids:
        return grids(a)
    scenes = sorted(glob.glob(os.path.join(ROOT, "environments", "*.yaml"))) + \
        sorted(glob.glob(os.path.join(ROOT, "environments", "arms", "*.yaml")))
    if a.scenes:
        want = set(a.scenes.split(","))
        scenes = [s for s in scenes if os.path.basename(s)[:-5] in want]
    markings = a.markings.split(",")
    rows = []
    for scene in scenes:
        name = os.path.basename(scene)[:-5]
        for cmd in a.commands.split(","):
            for planner in a.planners.split(","):
                got = {m: [] for m in markings}
                for _ in range(a.reps):
                    for m in markings:
                        got[m].append(run(a.cli, cmd, scene, planner, m, a.timeout))
                row = dict(scene=name, cmd=cmd, planner=planner)
                for m in markings:
                    ok = [r for r in got[m] if r and "seconds" in r]
                    if len(ok) < len(got[m]):
                        bad = [r for r in got[m] if not r or "seconds" not in r][0]
                        row[m] = dict(failed=bad["error"] if bad else f"timeout {a.timeout:g}s")
                        continue
                    row[m] = dict(seconds=statistics.median(r["seconds"] for r in ok), marks=ok[0]["marks"],
                                  moves=ok[0]["moves"], failed=ok[0]["failed"],
                                  hashes=sorted({r["hash"] for r in ok}))
                rows.append(row)
                print(fmt(row, markings, a.default), flush=True)
    if a.json_out:
        with open(a.json_out, "w") as f:
            json.dump(rows, f, indent=1)


def grids(a):
    sys.path.insert(0, os.path.join(ROOT, "scripts"))
    import performance  # noqa: E402  (make_map, run_grid)
    import tempfile
    markings = a.markings.split(",")
    with tempfile.TemporaryDirectory() as tmp:
        for walled in (False, True):
            for seed in (1, 2, 3):
                path = os.path.join(tmp, f"r{a.grids}-{seed}-{int(walled)}.map")
                performance.make_map(path, a.grids, seed, walled)
                for alg in ("osp", "pdfs"):
                    got = {m: [] for m in markings}
                    for _ in range(a.reps):
                        for m in markings:
                            j = performance.run_grid(a.cli, path, a.grids, alg, m)
                            h = hashlib.sha1(json.dumps([j.get("moves"), j.get("failed_moves"), j.get("reached"),
                                                         j.get("unreachable")]).encode()).hexdigest()[:10]
                            got[m].append(dict(seconds=j["plan_seconds"], marks=j["marks"], hash=h))
                    row = dict(scene=f"random{a.grids} s{seed}{' walled' if walled else ''}", cmd="grid", planner=alg)
                    for m in markings:
                        row[m] = dict(seconds=statistics.median(r["seconds"] for r in got[m]), marks=got[m][0]["marks"],
                                      hashes=sorted({r["hash"] for r in got[m]}))
                    print(fmt(row, markings, a.default), flush=True)


def fmt(row, markings, default):
    parts = [f"{row['scene']:24s} {row['cmd']:5s} {row['planner']:4s}"]
    hashes = set()
    for m in markings:
        r = row[m]
        if "seconds" not in r:
            parts.append(f"{m}: {r['failed']}")
            continue
        hashes.update(r["hashes"])
        parts.append(f"{m} {r['seconds']:.4f}s {r['marks']} marks")
    others = [row[m]["seconds"] for m in markings if m != default and "seconds" in row[m]]
    if default in row and "seconds" in row[default] and others:
        best = min(others)
        parts.append(f"ratio {row[default]['seconds'] / best:.2f}" if best > 0 else "ratio -")
    if not hashes:
        parts.append("no run finished")
    else:
        parts.append("same moves" if len(hashes) == 1 else f"MOVES DIFFER {sorted(hashes)}")
    return " | ".join(parts)


if __name__ == "__main__":
    sys.exit(main())
