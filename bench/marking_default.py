#!/usr/bin/env python3
"""The marking default against focused and incremental on every bundled arm scene, side by side.

For each scene (environments/*.yaml, environments/arms/*.yaml), command (plan, cover), planner
(OSP, PDFS) and marking, runs `sensorplan CMD --scene S --planner P --marking M --json`, the
markings interleaved, REPS times; reports the median plan_seconds per marking, the default's ratio
to the better of the others, marks, and whether every marking made the same moves (trajectory,
failed moves, moves). A run over --timeout seconds is reported as such.

--cpu: time each run by the child process's CPU time (user + sys, from its rusage at exit: load,
sensing and planning) instead of its plan_seconds (wall time inside the process). On a shared
machine wall time counts the time the process waited for a core; CPU time does not. Sensing and
loading are the same for every marking (the same moves check the same states), so a difference in
CPU time is the markers' difference; the ratio is diluted by the shared part, so the table also
gives adaptive's CPU time minus the better one's ("+s"). --timeout is then CPU seconds.

    bench/marking_default.py --cli build/bin/sensorplan --reps 3 --markings focused,incremental,adaptive
    bench/marking_default.py --cli build/bin/sensorplan --grids 1024 --reps 3   # random grids instead

--grids SIDE: scripts/performance.py's random maps (20% blocked, 3 seeds, corner to corner and the
goal walled in), `grid --algorithm osp|pdfs --marking M`, the same columns.
"""
import argparse
import glob
import hashlib
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import threading

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def child(args, timeout, cpu=False):
    """Runs @p args; returns (returncode, stdout, stderr, CPU seconds) or None past @p timeout
    (seconds of CPU time with @p cpu, enforced by RLIMIT_CPU, so that the load does not decide which
    runs finish; ten times that in wall time as well)."""
    def limit():
        if cpu:
            t = int(math.ceil(timeout))
            resource.setrlimit(resource.RLIMIT_CPU, (t, t + 1))

    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        p = subprocess.Popen(args, stdout=out, stderr=err, preexec_fn=limit)
        timer = threading.Timer(timeout * (10 if cpu else 1), p.kill)
        timer.start()
        try:
            _, status, usage = os.wait4(p.pid, 0)
        finally:
            timer.cancel()
        p.returncode = os.waitstatus_to_exitcode(status)  # reaped here: Popen must not wait again
        if p.returncode < 0:
            return None
        out.seek(0)
        err.seek(0)
        return p.returncode, out.read().decode(), err.read().decode(), usage.ru_utime + usage.ru_stime


def run(cli, cmd, scene, planner, marking, timeout, cpu=False):
    args = [cli, cmd, "--scene", scene, "--planner", planner, "--marking", marking, "--json"]
    got = child(args, timeout, cpu)
    if got is None:
        return None
    code, stdout, stderr, cpu_seconds = got
    if code != 0:
        return dict(error=stderr.strip()[:200])
    j = json.loads(stdout)
    moves = hashlib.sha1(json.dumps([j.get("trajectory"), j.get("failed_moves"), j.get("moves"),
                                     j.get("reached"), j.get("unreachable")]).encode()).hexdigest()[:10]
    return dict(seconds=cpu_seconds if cpu else j["plan_seconds"], plan_seconds=j["plan_seconds"],
                cpu_seconds=cpu_seconds, marks=j["marks"], moves=j["moves"], failed=j["failed_moves"], hash=moves)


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
    ap.add_argument("--cpu", action="store_true", help="time by the child's CPU time (user + sys), not plan_seconds")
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
                        got[m].append(run(a.cli, cmd, scene, planner, m, a.timeout, a.cpu))
                row = dict(scene=name, cmd=cmd, planner=planner)
                for m in markings:
                    ok = [r for r in got[m] if r and "seconds" in r]
                    if len(ok) < len(got[m]):
                        bad = [r for r in got[m] if not r or "seconds" not in r][0]
                        row[m] = dict(failed=bad["error"] if bad else f"timeout {a.timeout:g}s")
                        continue
                    row[m] = dict(seconds=statistics.median(r["seconds"] for r in ok),
                                  plan_seconds=statistics.median(r["plan_seconds"] for r in ok),
                                  cpu_seconds=statistics.median(r["cpu_seconds"] for r in ok), marks=ok[0]["marks"],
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
        parts.append(f"{row[default]['seconds'] - best:+.4f}s")
    if not hashes:
        parts.append("no run finished")
    else:
        parts.append("same moves" if len(hashes) == 1 else f"MOVES DIFFER {sorted(hashes)}")
    return " | ".join(parts)


if __name__ == "__main__":
    sys.exit(main())
