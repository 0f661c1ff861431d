#!/usr/bin/env python3
"""Writes a random Moving AI map (.map): each cell blocked ('@') with probability DENSITY, else
passable ('.'); the corner cells (0,0) and (W-1,H-1) are always passable, so `grid --start 0,0
--goal W-1,H-1` is a valid corner-to-corner problem (whether it is solvable is for the search to find).

    scripts/random_map.py --width 1024 --height 1024 --density 0.2 --seed 1 --out random-1024-20-s1.map
"""
import argparse
import random
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--width", type=int, required=True)
    ap.add_argument("--height", type=int, required=True)
    ap.add_argument("--density", type=float, required=True, help="fraction of blocked cells, 0..1")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", required=True, help="map file to write ('-' for stdout)")
    a = ap.parse_args()
    if a.width < 1 or a.height < 1:
        ap.error(f"--width {a.width} --height {a.height}: both must be at least 1")
    if not 0.0 <= a.density <= 1.0:
        ap.error(f"--density {a.density}: must be in 0..1")
    rng = random.Random(a.seed)
    rows = []
    for y in range(a.height):
        row = ["@" if rng.random() < a.density else "." for _ in range(a.width)]
        rows.append(row)
    rows[0][0] = "."
    rows[a.height - 1][a.width - 1] = "."
    text = f"type octile\nheight {a.height}\nwidth {a.width}\nmap\n" + "".join("".join(r) + "\n" for r in rows)
    if a.out == "-":
        sys.stdout.write(text)
    else:
        with open(a.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
