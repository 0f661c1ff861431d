#!/usr/bin/env python3
"""Writes the generated Moving AI maps of environments/maps/ (python3 standard library only).

The five benchmark maps beside them (empty, random, room, warehouse) come from the Moving AI
collection; these two add the kinds it lacks in small sizes:

  maze-32-32-2.map     a perfect maze (one path between any two cells), corridors 2 cells wide,
                       walls 1 cell thick: the worst case for a depth-first explorer.
  game-128-128.map     a game-like outdoor area in the spirit of the DAO / Baldur's Gate maps:
                       a large open area with irregular walls ('@', connected to the border) and
                       tree clusters ('T'), a few swamp patches ('S', passable) and some closed
                       pockets that cannot be reached from the open area.

Both are deterministic: the same seed gives byte-identical files on every Python 3 (only
random.Random.random() is used, whose sequence CPython keeps stable).

  scripts/make_maps.py                 # (re)writes the two maps into environments/maps/
  scripts/make_maps.py --out DIR       # into DIR instead
  scripts/make_maps.py --large DIR     # also writes the open 1000x1000 game-like map
                                       # DIR/game-1000-1000.map (not committed: 1 MB)
"""
import argparse
import os
import random
import sys


def write_map(path, rows):
    height, width = len(rows), len(rows[0])
    assert all(len(r) == width for r in rows)
    with open(path, "w", newline="\n") as f:
        f.write("type octile\nheight %d\nwidth %d\nmap\n" % (height, width))
        for r in rows:
            f.write("".join(r) + "\n")


def pick(rng, items):
    return items[int(rng.random() * len(items))]


def maze(size, corridor, seed):
    """A perfect maze by randomized depth-first carving on a lattice of corridor x corridor rooms
    separated by 1-cell walls. Rows and columns left over at the far border stay wall."""
    rng = random.Random(seed)
    period = corridor + 1
    n = (size - 1) // period  # rooms per side
    grid = [["@"] * size for _ in range(size)]

    def carve(cx, cy, w, h):
        for y in range(cy, cy + h):
            for x in range(cx, cx + w):
                grid[y][x] = "."

    def origin(i):
        return 1 + i * period

    seen = [[False] * n for _ in range(n)]
    stack = [(0, 0)]
    seen[0][0] = True
    carve(origin(0), origin(0), corridor, corridor)
    while stack:
        i, j = stack[-1]
        options = [(i + di, j + dj) for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1))
                   if 0 <= i + di < n and 0 <= j + dj < n and not seen[j + dj][i + di]]
        if not options:
            stack.pop()
            continue
        ni, nj = pick(rng, options)
        seen[nj][ni] = True
        carve(origin(ni), origin(nj), corridor, corridor)
        # the wall between the two rooms
        if ni != i:
            carve(origin(max(i, ni)) - 1, origin(j), 1, corridor)
        else:
            carve(origin(i), origin(max(j, nj)) - 1, corridor, 1)
        stack.append((ni, nj))
    return grid


def game_area(size, seed, fill=0.45, steps=5):
    """Cellular-automaton caves (random fill, then the 4-5 smoothing rule: a cell becomes wall with
    five or more wall neighbours of eight, stays wall with four), which reads as open ground with
    irregular walls and blobs. Cells off the map count as wall; a 2-cell border is wall."""
    rng = random.Random(seed)
    border = 2
    blocked = [[1 if (x < border or y < border or x >= size - border or y >= size - border or
                      rng.random() < fill) else 0 for x in range(size)] for y in range(size)]
    for _ in range(steps):
        padded = [[1] * (size + 2)] + [[1] + row + [1] for row in blocked] + [[1] * (size + 2)]
        # column sums of three rows, then windows of three columns: the 3x3 count minus the centre
        nxt = []
        for y in range(size):
            a, b, c = padded[y], padded[y + 1], padded[y + 2]
            col = [a[i] + b[i] + c[i] for i in range(size + 2)]
            old = blocked[y]
            row = []
            for x in range(size):
                count = col[x] + col[x + 1] + col[x + 2] - old[x]
                wall = count >= 5 or (count == 4 and old[x])
                row.append(1 if wall or x < border or y < border or x >= size - border or y >= size - border else 0)
            nxt.append(row)
        blocked = nxt

    # Blocked regions touching the border are out-of-bounds walls '@'; the others are tree clusters 'T'.
    grid = [["@" if b else "." for b in row] for row in blocked]
    label = [[False] * size for _ in range(size)]
    for sy in range(size):
        for sx in range(size):
            if not blocked[sy][sx] or label[sy][sx]:
                continue
            region, stack, touches = [], [(sx, sy)], False
            label[sy][sx] = True
            while stack:
                x, y = stack.pop()
                region.append((x, y))
                touches = touches or x == 0 or y == 0 or x == size - 1 or y == size - 1
                for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                    if 0 <= nx < size and 0 <= ny < size and blocked[ny][nx] and not label[ny][nx]:
                        label[ny][nx] = True
                        stack.append((nx, ny))
            if not touches:
                for x, y in region:
                    grid[y][x] = "T"

    # A few swamp patches: passable, so they change nothing but the characters a parser must accept.
    for _ in range(max(1, size // 40)):
        cx, cy = int(rng.random() * size), int(rng.random() * size)
        radius = 2 + int(rng.random() * max(2, size // 40))
        for y in range(max(0, cy - radius), min(size, cy + radius + 1)):
            for x in range(max(0, cx - radius), min(size, cx + radius + 1)):
                if (x - cx) ** 2 + (y - cy) ** 2 <= radius * radius and grid[y][x] == ".":
                    grid[y][x] = "S"
    return grid


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description="Write the generated Moving AI maps.")
    parser.add_argument("--out", default=os.path.join(here, "..", "environments", "maps"),
                        help="folder for maze-32-32-2.map and game-128-128.map (default: environments/maps)")
    parser.add_argument("--large", metavar="DIR", help="also write DIR/game-1000-1000.map")
    args = parser.parse_args(argv)

    os.makedirs(args.out, exist_ok=True)
    jobs = [(os.path.join(args.out, "maze-32-32-2.map"), lambda: maze(32, 2, seed=20240601)),
            (os.path.join(args.out, "game-128-128.map"), lambda: game_area(128, seed=20240602))]
    if args.large:
        os.makedirs(args.large, exist_ok=True)
        jobs.append((os.path.join(args.large, "game-1000-1000.map"), lambda: game_area(1000, seed=20240603)))
    for path, make in jobs:
        rows = make()
        write_map(path, rows)
        free = sum(c in ".GS" for r in rows for c in r)
        print("wrote %s (%d x %d, %d passable cells)" % (os.path.normpath(path), len(rows[0]), len(rows), free))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
