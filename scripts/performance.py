#!/usr/bin/env python3
"""Measures what docs/PERFORMANCE.md reports and writes its tables (Markdown) and plots (PNG).

    /usr/bin/python3 scripts/performance.py --cli build/bin/sensorplan \\
        --chain BUILD_OMPL_USER/kinematic_chain --out docs/performance [--quick]

Grids: random Moving AI maps (20% blocked, scripts/random_map.py) from 32x32 (10^3 cells) to
1024x1024 (10^6), corner to corner, three seeds each, and the same maps with the goal walled in;
every algorithm through `sensorplan grid --json`: plan_seconds (computation only), marks (D* Lite:
expansions too), moves, and the process's peak RSS (/usr/bin/time). Scratch marking is measured
up to 256x256 only (it redoes a full BFS after every failed move).
Arms: OMPL's KinematicChainBenchmark horn (examples/ompl_user/kinematic_chain, built against the
installed package) for 2..10 links: RRTConnect beside OSP and PDFS with each marking, under the
demo's own 60 s limit per run (--chain-time).
The plots need matplotlib (Debian: python3-matplotlib); without it only the tables are written.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))

GRID_RUNS = [  # (label, algorithm, marking or None, largest side measured)
    ("OSP scratch", "osp", "scratch", 256),
    ("OSP incremental", "osp", "incremental", 1024),
    ("OSP focused", "osp", "focused", 1024),
    ("P-DFS incremental", "pdfs", "incremental", 1024),
    ("P-DFS focused", "pdfs", "focused", 1024),
    ("D* Lite", "dstar-lite", None, 1024),
]


def make_map(path, side, seed, walled):
    subprocess.run([sys.executable, os.path.join(HERE, "random_map.py"), "--width", str(side), "--height",
                    str(side), "--density", "0.2", "--seed", str(seed), "--out", path], check=True)
    if walled:  # a ring of blocked cells around the goal corner
        lines = open(path).read().split("\n")
        head = lines.index("map") + 1
        rows = [list(r) for r in lines[head:head + side]]
        for x in range(side - 3, side):
            rows[side - 3][x] = "@"
        for y in range(side - 3, side):
            rows[y][side - 3] = "@"
        lines[head:head + side] = ["".join(r) for r in rows]
        open(path, "w").write("\n".join(lines))


def run_grid(cli, path, side, alg, marking):
    cmd = ["/usr/bin/time", "-f", "%M", cli, "grid", "--map", path, "--algorithm", alg, "--start", "0,0", "--goal",
           f"{side - 1},{side - 1}", "--json"]
    if marking:
        cmd += ["--marking", marking]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed: {p.stderr}")
    j = json.loads(p.stdout)
    j["rss_mb"] = int(p.stderr.strip().split("\n")[-1]) / 1024.0
    return j


def grid_tables(cli, sides, seeds, out, reps=1):
    """Every algorithm on every map REPS times, interleaved; a row keeps the median plan time (this
    machine's timings vary by tens of percent from run to run) and the first rep's counts."""
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for walled in (False, True):
            for side in sides:
                for seed in seeds:
                    path = os.path.join(tmp, f"r{side}-{seed}-{int(walled)}.map")
                    make_map(path, side, seed, walled)
                    runs = [(label, alg, marking) for label, alg, marking, largest in GRID_RUNS if side <= largest]
                    got = {label: [] for label, _, _ in runs}
                    for _ in range(reps):
                        for label, alg, marking in runs:
                            got[label].append(run_grid(cli, path, side, alg, marking))
                    for label, _, _ in runs:
                        j = got[label][0]
                        seconds = statistics.median(r["plan_seconds"] for r in got[label])
                        rows.append(dict(walled=walled, side=side, seed=seed, label=label, seconds=seconds,
                                         marks=j["marks"], expansions=j.get("expansions"), moves=j["moves"],
                                         reached=j["reached"], unreachable=j["unreachable"], rss=j["rss_mb"]))
                        print(f"grid {side} seed {seed} walled {walled} {label}: {seconds:.4f} s "
                              f"{j['marks']} marks {j['moves']} moves", file=sys.stderr)
    json.dump(rows, open(os.path.join(out, "grid.json"), "w"), indent=1)
    return rows


def grid_markdown(rows):
    md = []
    for walled in (False, True):
        md.append(f"\n### {'Goal walled in (proved unreachable)' if walled else 'Corner to corner'}\n")
        md.append("| cells | algorithm | plan s (median) | marks | expansions | moves | peak RSS MB | vs D* Lite |")
        md.append("|---|---|---|---|---|---|---|---|")
        sides = sorted({r["side"] for r in rows})
        for side in sides:
            sel = [r for r in rows if r["walled"] == walled and r["side"] == side]
            dstar = statistics.median(r["seconds"] for r in sel if r["label"] == "D* Lite")
            for label, *_ in GRID_RUNS:
                rs = [r for r in sel if r["label"] == label]
                if not rs:
                    continue
                t = statistics.median(r["seconds"] for r in rs)
                exp = statistics.median(r["expansions"] for r in rs) if rs[0]["expansions"] is not None else None
                md.append(f"| {side * side:,} | {label} | {t:.4f} | {statistics.median(r['marks'] for r in rs):,.0f} | "
                          f"{'-' if exp is None else f'{exp:,.0f}'} | {statistics.mean(r['moves'] for r in rs):,.1f} | "
                          f"{max(r['rss'] for r in rs):.0f} | {t / dstar if dstar > 0 else float('nan'):.2f} |")
    return "\n".join(md)


def run_chain(chain, links, markings, runs, limit):
    """RRTConnect, then OSP and PDFS once per marking (rows "OSP[focused]")."""
    p = subprocess.run([chain, str(runs), str(limit), str(limit), ",".join(map(str, links)), ",".join(markings)],
                       capture_output=True, text=True)
    if p.returncode not in (0,):
        raise SystemExit(f"kinematic_chain failed: {p.stderr}")
    summary = p.stdout.split("Summary:")[1]
    rows = []
    for line in summary.split("\n"):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 8 and cells[0].isdigit():
            try:
                seconds = float(cells[5])
            except ValueError:
                seconds = None
            rows.append(dict(links=int(cells[0]), planner=cells[1], solved=int(cells[2]), timeouts=int(cells[3]),
                             other=int(cells[4]), seconds=seconds if int(cells[2]) > 0 else None, length=cells[6],
                             checks=cells[7]))
    return rows


def chain_markdown(rows):
    md = ["| links | planner | solved | timeouts | median s | vs RRTConnect | median motion checks |",
          "|---|---|---|---|---|---|---|"]
    for r in rows:
        rrt = next((x for x in rows if x["links"] == r["links"] and x["planner"] == "RRTConnect"), None)
        ratio = "-"
        if rrt and rrt["seconds"] and r["seconds"] is not None:
            ratio = f"{r['seconds'] / rrt['seconds']:.2f}"
        md.append(f"| {r['links']} | {r['planner']} | {r['solved']}/{r['solved'] + r['timeouts'] + r['other']} | "
                  f"{r['timeouts']} | {'-' if r['seconds'] is None else format(r['seconds'], '.3f')} | "
                  f"{ratio} | {r['checks']} |")
    return "\n".join(md)


def plots(grid, chain, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found (Debian: python3-matplotlib): no plots", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for label, *_ in GRID_RUNS:
        sel = [r for r in grid if r["label"] == label and not r["walled"]]
        sides = sorted({r["side"] for r in sel})
        if sides:
            axes[0].loglog([s * s for s in sides],
                           [max(1e-6, statistics.median(r["seconds"] for r in sel if r["side"] == s)) for s in sides],
                           marker="o", label=label)
    axes[0].set_xlabel("grid cells")
    axes[0].set_ylabel("plan seconds (median of seeds)")
    axes[0].set_title("Random grids, 20% blocked, corner to corner")
    axes[0].legend(fontsize=8)
    for planner in sorted({r["planner"] for r in chain}):
        sel = [r for r in chain if r["planner"] == planner and r["seconds"] is not None and r["solved"] > 0]
        if sel:
            axes[1].semilogy([r["links"] for r in sel], [max(1e-5, r["seconds"]) for r in sel], marker="o",
                             label=planner)
    axes[1].set_xlabel("links")
    axes[1].set_ylabel("median seconds (solved runs)")
    axes[1].set_title("KinematicChain horn (OMPL demo)")
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "performance.png"), dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", required=True)
    ap.add_argument("--chain", help="kinematic_chain built from examples/ompl_user")
    ap.add_argument("--out", required=True)
    ap.add_argument("--quick", action="store_true", help="one seed, grids up to 316x316, chain 2..7")
    ap.add_argument("--grid-reps", type=int, default=1,
                    help="runs per grid problem, the median time kept (default 1)")
    ap.add_argument("--chain-runs", type=int, default=3, help="runs per planner and chain length (default 3)")
    ap.add_argument("--chain-time", type=float, default=60,
                    help="time limit per chain run in s (default 60, KinematicChainBenchmark's own)")
    ap.add_argument("--chain-markings", default="focused,incremental",
                    help="markings of OSP and PDFS on the chain (default focused,incremental)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    sides = [32, 100, 316] if a.quick else [32, 100, 256, 316, 1024]
    seeds = [1] if a.quick else [1, 2, 3]
    grid = grid_tables(a.cli, sides, seeds, a.out, a.grid_reps)
    md = ["## Grids", grid_markdown(grid)]
    chain = []
    if a.chain:
        links = list(range(2, 8)) if a.quick else list(range(2, 11))
        chain = run_chain(a.chain, links, a.chain_markings.split(","), 1 if a.quick else a.chain_runs,
                          5 if a.quick else a.chain_time)
        json.dump(chain, open(os.path.join(a.out, "chain.json"), "w"), indent=1)
        md += ["\n## KinematicChain horn\n", chain_markdown(chain)]
    open(os.path.join(a.out, "tables.md"), "w").write("\n".join(md) + "\n")
    plots(grid, chain, a.out)
    print("\n".join(md))


if __name__ == "__main__":
    main()
