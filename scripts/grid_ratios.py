#!/usr/bin/env python3
"""Plan time of the grid algorithms as ratios to D* Lite's, measured side by side in one run.

For a before/after comparison of a change: every CLI given runs every algorithm on the same maps
(performance.py's random maps, 20% blocked, corner to corner and with the goal walled in),
interleaved, REPS times; a row is the median over reps per seed, then the median over seeds (as
performance.py reports), and its ratio to the same CLI's D* Lite. Marks, expansions, moves and
peak RSS are those of the first rep. The machine is shared and noisy (about 5%): compare ratios
within one run, not seconds across runs.

    scripts/grid_ratios.py --cli /tmp/old/sensorplan --cli build/bin/sensorplan --side 1024 --reps 3
"""
import argparse
import os
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import performance  # noqa: E402  (make_map, run_grid, GRID_RUNS)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", action="append", required=True, help="a sensorplan binary (repeat to compare)")
    ap.add_argument("--side", type=int, default=1024)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--reps", type=int, default=3)
    a = ap.parse_args()
    runs = [(label, alg, marking) for label, alg, marking, largest in performance.GRID_RUNS if largest >= a.side]
    seeds = range(1, a.seeds + 1)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for rep in range(a.reps):
            for walled in (False, True):
                for seed in seeds:
                    path = os.path.join(tmp, f"r{a.side}-{seed}-{int(walled)}.map")
                    if not os.path.exists(path):
                        performance.make_map(path, a.side, seed, walled)
                    for label, alg, marking in runs:
                        for cli in a.cli:
                            j = performance.run_grid(cli, path, a.side, alg, marking)
                            rows.append(dict(cli=cli, rep=rep, walled=walled, seed=seed, label=label,
                                             seconds=j["plan_seconds"], marks=j["marks"],
                                             expansions=j.get("expansions"), moves=j["moves"], rss=j["rss_mb"]))
            print(f"rep {rep + 1} of {a.reps} done", file=sys.stderr)

    def pick(cli, walled, label, seed=None, rep=None):
        return [r for r in rows if r["cli"] == cli and r["walled"] == walled and r["label"] == label and
                (seed is None or r["seed"] == seed) and (rep is None or r["rep"] == rep)]

    def median_seconds(cli, walled, label):
        return statistics.median(statistics.median(r["seconds"] for r in pick(cli, walled, label, seed=s))
                                 for s in seeds)

    for walled in (False, True):
        print(f"\n### {a.side}x{a.side}, {'goal walled in' if walled else 'corner to corner'}\n")
        print("| cli | algorithm | plan s (median) | marks | expansions | moves | peak RSS MB | vs D* Lite |")
        print("|---|---|---|---|---|---|---|---|")
        for cli in a.cli:
            dstar = median_seconds(cli, walled, "D* Lite")
            for label, _, _ in runs:
                first = pick(cli, walled, label, rep=0)
                t = median_seconds(cli, walled, label)
                ex = [r["expansions"] for r in first if r["expansions"] is not None]
                rss = statistics.median(r["rss"] for r in pick(cli, walled, label))
                print(f"| {cli} | {label} | {t:.4f} | {statistics.mean(r['marks'] for r in first):,.0f} | "
                      f"{f'{statistics.mean(ex):,.0f}' if ex else '-'} | "
                      f"{statistics.mean(r['moves'] for r in first):,.1f} | {rss:.0f} | {t / dstar:.2f} |")


if __name__ == "__main__":
    main()
