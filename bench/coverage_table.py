#!/usr/bin/env python3
"""Coverage at scale (issue 25 item 5): time, marks, moves and bytes per cell against cells.

For every map and every coverage run (cover-osp with each marking, cover-pdfs, cover-pdfs-forget),
runs `sensorplan grid --map M --algorithm A [--marking K] --start X,Y --json`, REPS times with the
runs interleaved (rep 1 of every run, then rep 2, ...), and reports the median CPU time of the
child (user + sys, from wait4: the machine is shared, so CPU time and not wall time), the median
plan_seconds, marks, moves, failed moves, peak resident memory per cell (ru_maxrss over the map's
cells) and the SHA-1 of the JSON document with plan_seconds blanked (equal hashes: the same run).
The document is read as it streams (an 8192^2 trajectory is over 1 GB); only its scalar head is
parsed. Then the time exponent: the least-squares slope of log(CPU s) on log(cells) over the open
maps of --fit-sides, also of the CPU time above the program's fixed cost (a cover-osp run on a 2 x 2
map, once per rep: loading and the first page faults, ~0.04 s, most of a 128^2 run).

    bench/coverage_table.py --cli build/bin/sensorplan --sides 128,256,512,1024,2048 --reps 3
    bench/coverage_table.py --cli build/bin/sensorplan --sides 128,256,512 --random 0.2 --reps 3
    bench/coverage_table.py --cli build/bin/sensorplan --sides "" --maps a.map,b.map --reps 3   # real maps
    bench/coverage_table.py --cli build/bin/sensorplan --scenes horn-3,ur5-table-bins --reps 1

Open maps (every cell '.') are written to --map-dir. On a real map the start is the first
passable cell in row-major order unless --start says otherwise. A run over --timeout seconds of CPU
is stopped (RLIMIT_CPU) and reported as such; its larger sides are then skipped. --scenes runs `sensorplan cover
--scene S --planner OSP|PDFS --json` instead (bytes per graph vertex are not computed: the
document has no vertex count; peak RSS is given in MB).
"""
import argparse
import hashlib
import json
import math
import os
import re
import resource
import signal
import statistics
import subprocess
import sys

RUNS = [  # (label, algorithm, marking)
    ("cover-osp adaptive", "cover-osp", "adaptive"),
    ("cover-osp incremental", "cover-osp", "incremental"),
    ("cover-osp focused", "cover-osp", "focused"),
    ("cover-osp scratch", "cover-osp", "scratch"),
    ("cover-pdfs adaptive", "cover-pdfs", "adaptive"),
    ("cover-pdfs incremental", "cover-pdfs", "incremental"),
    ("cover-pdfs focused", "cover-pdfs", "focused"),
    ("cover-pdfs-forget adaptive", "cover-pdfs-forget", "adaptive"),
    ("cover-pdfs-forget incremental", "cover-pdfs-forget", "incremental"),
]

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLAN_SECONDS = re.compile(rb'"plan_seconds":[-+0-9.eE]+')


def open_map(directory, side):
    path = os.path.join(directory, f"open-{side}.map")
    if not os.path.exists(path):
        os.makedirs(directory, exist_ok=True)
        row = "." * side + "\n"
        with open(path + ".tmp", "w", newline="\n") as f:
            f.write(f"type octile\nheight {side}\nwidth {side}\nmap\n")
            for _ in range(side):
                f.write(row)
        os.replace(path + ".tmp", path)
    return path


def random_map(directory, side, density):
    path = os.path.join(directory, f"random-{side}-{int(round(density * 100))}-s1.map")
    if not os.path.exists(path):
        os.makedirs(directory, exist_ok=True)
        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "random_map.py"), "--width", str(side), "--height",
                        str(side), "--density", str(density), "--seed", "1", "--out", path], check=True)
    return path


def map_size(path):
    """(width, height, first passable cell) of a Moving AI map."""
    with open(path) as f:
        head = {}
        for line in f:
            line = line.strip()
            if line == "map":
                break
            k, _, v = line.partition(" ")
            head[k] = v
        w, h = int(head["width"]), int(head["height"])
        for y, row in enumerate(f):
            for x, c in enumerate(row.rstrip("\n")):
                if c in ".GS":
                    return w, h, (x, y)
    return w, h, (0, 0)


def run(cmd, timeout):
    """Runs cmd, streaming its JSON: (head dict, hash, cpu s, peak RSS bytes) or a failure string.

    The limit is on the child's CPU time (RLIMIT_CPU: SIGXCPU past it), not on the wall clock,
    which a loaded machine stretches several times over."""
    limit = max(1, int(math.ceil(timeout)))
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         env=dict(os.environ, SENSORPLAN_PROGRESS="0"),
                         preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_CPU, (limit, limit + 5)))
    sha, head, first, plan = hashlib.sha1(), b"", True, None
    while True:
        chunk = p.stdout.read(1 << 20)
        if not chunk:
            break
        if first:  # plan_seconds is in the scalar head, before the trajectory: blanked for the hash
            m = re.search(rb'"plan_seconds":([-+0-9.eE]+)', chunk)
            plan = float(m.group(1)) if m else None
            chunk, first = PLAN_SECONDS.sub(b'"plan_seconds":0', chunk, count=1), False
        if len(head) < 4096:
            head += chunk[:4096 - len(head)]
        sha.update(chunk)
    err = p.stderr.read()
    _, status, ru = os.wait4(p.pid, 0)
    if os.WIFSIGNALED(status) and os.WTERMSIG(status) in (signal.SIGXCPU, signal.SIGKILL):
        return f"over {limit} s CPU"
    if status != 0:
        return "failed: " + err.decode(errors="replace").strip()[:160]
    cut = head.find(b',"trajectory"')
    text = head[:cut] + b"}" if cut >= 0 else head
    fields = json.loads(text)
    return dict(fields=fields, hash=sha.hexdigest()[:10], cpu=ru.ru_utime + ru.ru_stime, rss=ru.ru_maxrss * 1024,
                plan=plan)


def run_grid(cli, path, alg, marking, start, timeout):
    cmd = [cli, "grid", "--map", path, "--algorithm", alg, "--start", f"{start[0]},{start[1]}", "--json"]
    if marking:
        cmd += ["--marking", marking]
    return run(cmd, timeout)


def slope(points):
    xs, ys = [math.log(c) for c, _ in points], [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    den = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / den if den else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", required=True)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--sides", default="128,256,512,1024,2048", help="open maps SIDE x SIDE")
    ap.add_argument("--random", type=float, default=0.0,
                    help="maps of --sides with this fraction blocked (scripts/random_map.py, seed 1) instead of open ones")
    ap.add_argument("--one-rep-above", type=int, default=0,
                    help="maps of more cells than this get one rep (the slow runs' largest maps)")
    ap.add_argument("--maps", default="", help="comma-separated .map files (real maps) instead of or beside --sides")
    ap.add_argument("--scenes", default="", help="comma-separated bundled scene names: `cover` runs instead")
    ap.add_argument("--runs", default="", help="comma-separated labels of RUNS to keep (default: all)")
    ap.add_argument("--fit-sides", default="128,256,512,1024,2048")
    ap.add_argument("--map-dir", default="/tmp/coverage_maps")
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--json-out", default="")
    a = ap.parse_args()
    if a.scenes:
        return scenes(a)
    runs = [r for r in RUNS if not a.runs or r[0] in a.runs.split(",")]
    maps = []  # (name, path, cells, start, side or None)
    for s in [int(s) for s in a.sides.split(",") if s]:
        if a.random:
            maps.append((f"random {a.random:g} {s}²", random_map(a.map_dir, s, a.random), s * s, (0, 0), s))
        else:
            maps.append((f"open {s}²", open_map(a.map_dir, s), s * s, (0, 0), s))
    for m in [m for m in a.maps.split(",") if m]:
        w, h, start = map_size(m)
        maps.append((os.path.basename(m)[:-4], m, w * h, start, None))
    results = {(r[0], m[0]): [] for r in runs for m in maps}
    dead = set()  # (run, kind) over the timeout: its larger open maps are skipped
    startup = []  # the program's fixed cost: cover-osp on a 2 x 2 open map, once per rep
    for rep in range(a.reps):
        got = run_grid(a.cli, open_map(a.map_dir, 2), "cover-osp", None, (0, 0), a.timeout)
        startup.append(got["cpu"] if isinstance(got, dict) else 0.0)
        for name, path, cells, start, side in maps:
            for label, alg, marking in runs:
                if side and (label, "open") in dead:
                    continue
                if rep > 0 and results[(label, name)] and isinstance(results[(label, name)][0], str):
                    continue
                if rep > 0 and a.one_rep_above and cells > a.one_rep_above:
                    continue
                got = run_grid(a.cli, path, alg, marking, start, a.timeout)
                results[(label, name)].append(got)
                if isinstance(got, str) and side:
                    dead.add((label, "open"))
                print(f"rep {rep + 1} {label} {name}: " +
                      (got if isinstance(got, str) else f"{got['cpu']:.3f} s cpu, {got['fields']['marks']} marks"),
                      file=sys.stderr, flush=True)
    rows, fits = [], {}
    start_cpu = statistics.median(startup)
    print(f"startup (cover-osp on a 2 x 2 map): {start_cpu:.3f} s CPU\n")
    print(f"| run | map | cells | CPU s (median of {a.reps}) | plan s | marks | moves | failed | B/cell | hash |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for label, _, _ in runs:
        pts = []
        for name, _, cells, _, side in maps:
            got = results[(label, name)]
            if not got:
                print(f"| {label} | {name} | {cells:,} | not run (a smaller map was over {a.timeout:g} s CPU) | | | | | | |")
                continue
            if isinstance(got[0], str):
                print(f"| {label} | {name} | {cells:,} | {got[0]} | | | | | | |")
                continue
            cpu = statistics.median(g["cpu"] for g in got)
            plan = statistics.median(g["plan"] for g in got if g["plan"] is not None)
            f = got[0]["fields"]
            rss = statistics.median(g["rss"] for g in got)
            hashes = {g["hash"] for g in got}
            row = dict(run=label, map=name, cells=cells, cpu=cpu, plan=plan, marks=f["marks"], moves=f["moves"],
                       failed=f["failed_moves"], bytes_per_cell=rss / cells, hash=",".join(sorted(hashes)))
            rows.append(row)
            if side and str(side) in a.fit_sides.split(","):
                pts.append((cells, cpu, max(cpu - start_cpu, 1e-4)))
            print(f"| {label} | {name} | {cells:,} | {cpu:.3f} | {plan:.3f} | {f['marks']:,} | {f['moves']:,} | "
                  f"{f['failed_moves']:,} | {rss / cells:.1f} | {row['hash']} |")
        if len(pts) >= 2:
            fits[label] = dict(exponent=slope([(c, t) for c, t, _ in pts]),
                               above_startup=slope([(c, t) for c, _, t in pts]), over=[c for c, _, _ in pts])
    if fits:
        print("\n| run | time exponent: CPU s | CPU s above startup | over cells |")
        print("|---|---|---|---|")
        for label, fit in fits.items():
            print(f"| {label} | {fit['exponent']:.2f} | {fit['above_startup']:.2f} | "
                  f"{fit['over'][0]:,}..{fit['over'][-1]:,} |")
    if a.json_out:
        with open(a.json_out, "w") as f:
            json.dump(dict(rows=rows, fits=fits, startup_cpu=start_cpu), f, indent=1)


def scenes(a):
    rows = []
    print("| scene | planner | CPU s | plan s | marks | moves | cleaning / proving moves | covered / mapped | peak RSS MB |")
    print("|---|---|---|---|---|---|---|---|---|")
    for scene in a.scenes.split(","):
        for planner in ("OSP", "PDFS"):
            got = []
            for _ in range(a.reps):
                got.append(run([a.cli, "cover", "--scene", scene, "--planner", planner, "--json"], a.timeout))
                if isinstance(got[-1], str):
                    break
            if isinstance(got[-1], str):
                print(f"| {scene} | {planner} | {got[-1]} | | | | | | |", flush=True)
                continue
            f = got[0]["fields"]
            cpu = statistics.median(g["cpu"] for g in got)
            plan = statistics.median(g["plan"] for g in got if g["plan"] is not None)
            rss = statistics.median(g["rss"] for g in got) / 1e6
            rows.append(dict(scene=scene, planner=planner, cpu=cpu, plan=plan, **{k: f.get(k) for k in (
                "marks", "moves", "cleaning_moves", "proving_moves", "covered_cells", "mapped_cells")}, rss_mb=rss))
            print(f"| {scene} | {planner} | {cpu:.3f} | {plan:.3f} | {f['marks']:,} | {f['moves']:,} | "
                  f"{f.get('cleaning_moves', 0):,} / {f.get('proving_moves', 0):,} | "
                  f"{f.get('covered_cells')} / {f.get('mapped_cells')} | {rss:.0f} |", flush=True)
    if a.json_out:
        with open(a.json_out, "w") as f:
            json.dump(dict(rows=rows), f, indent=1)


if __name__ == "__main__":
    sys.exit(main())
