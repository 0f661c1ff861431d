#!/usr/bin/env python3
"""D* Lite against OSP (incremental marking) with `sensorplan grid`: per problem the moves, failed
moves, marks, D* Lite's expansions, plan_seconds (median and min over --reps runs) and the ratios.

    scripts/compare_dstar_osp.py build/bin/sensorplan MAP[:START:GOAL] ... [--reps 5]

A map without START:GOAL (X,Y each) goes from its first to its last passable cell in row-major order.
"""
import argparse
import json
import statistics
import subprocess


def corners(path):
    rows = open(path).read().split("map\n", 1)[1].split()
    free = [(x, y) for y in range(len(rows)) for x in range(len(rows[y])) if rows[y][x] in ".GS"]
    return "%d,%d" % free[0], "%d,%d" % free[-1]


def run(cli, path, alg, start, goal, reps):
    runs = []
    for _ in range(reps):
        out = subprocess.run([cli, "grid", "--map", path, "--algorithm", alg, "--start", start, "--goal", goal,
                              "--json"], capture_output=True, text=True, check=True).stdout
        runs.append(json.loads(out))
    j = runs[0]
    j["med"] = statistics.median(r["plan_seconds"] for r in runs)
    j["min"] = min(r["plan_seconds"] for r in runs)
    return j


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cli")
    ap.add_argument("problems", nargs="+", help="MAP or MAP:START:GOAL")
    ap.add_argument("--reps", type=int, default=5)
    a = ap.parse_args()
    print(f"{'map':28} {'start':>9} {'goal':>9} {'alg':10} {'reached':7} {'moves':>6} {'failed':>6} {'marks':>8} "
          f"{'expans':>8} {'med_s':>8} {'min_s':>8}")
    for p in a.problems:
        path, *se = p.split(":")
        start, goal = se if se else corners(path)
        res = {}
        for alg in ("osp", "dstar-lite"):
            j = res[alg] = run(a.cli, path, alg, start, goal, a.reps)
            print(f"{path.split('/')[-1]:28} {start:>9} {goal:>9} {alg:10} {str(j['reached']):7} {j['moves']:6} "
                  f"{j['failed_moves']:6} {j['marks']:8} {j.get('expansions', '-'):>8} {j['med']:8.4f} {j['min']:8.4f}")
        o, d = res["osp"], res["dstar-lite"]
        print(f"{'':28} D*/OSP plan_seconds median {d['med'] / max(o['med'], 1e-9):.2f}, min "
              f"{d['min'] / max(o['min'], 1e-9):.2f}; expansions/OSP marks {d['expansions'] / max(o['marks'], 1):.2f}; "
              f"same trajectory {o['trajectory'] == d['trajectory']}")


if __name__ == "__main__":
    main()
