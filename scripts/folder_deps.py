#!/usr/bin/env python3
"""The folder dependency graph of sensorplan, read from #include lines.

A file's folder is its role: include/sensorplan/<folder>/... and src/<folder>/... are <folder>;
planners/*.cpp is 'planners'. An edge a -> b means a file of folder a includes a header of folder
b. The graph must be acyclic and every edge must be one docs/ARCHITECTURE.md allows (ALLOWED below
is that diagram). Usage:
  scripts/folder_deps.py            print the edges, with the files behind each
  scripts/folder_deps.py --check    exit 1 on a cycle or an edge that is not allowed
  scripts/folder_deps.py --dot      the graph in Graphviz dot
"""
import re
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# folder -> the folders it may include (besides itself); keep in step with docs/ARCHITECTURE.md
ALLOWED = {
    "core": set(),
    "graph": {"core"},
    "kinematics": {"core"},
    "collision": {"core"},
    "io": {"core", "graph"},
    "search": {"core", "graph", "io"},
    "cspace": {"core", "graph", "kinematics"},
    "planners": {"core", "graph", "search", "cspace", "kinematics"},
    "scene": {"core", "graph", "search", "cspace", "kinematics", "collision", "planners"},
    "viz": {"core", "graph", "search", "cspace"},
    "eval": {"core", "graph", "search", "cspace", "kinematics", "viz"},
    "reactive": {"core", "graph", "search", "cspace", "kinematics", "collision", "scene"},
    "cli": {"core", "graph", "search", "cspace", "kinematics", "io", "collision", "scene", "planners", "viz",
            "eval", "reactive"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"sensorplan/([a-z_]+)/')


def folder_of(path: Path):
    rel = path.relative_to(ROOT).parts
    if rel[0] == "include" and len(rel) > 3 and rel[1] == "sensorplan":
        return rel[2]
    if rel[0] == "include" and len(rel) == 3:
        return "core"  # include/sensorplan/X.h
    if rel[0] == "src" and len(rel) > 2:
        return rel[1]
    if rel[0] == "planners":
        return "planners"
    return None


def edges():
    out = defaultdict(set)
    files = [p for d in ("include", "src", "planners") for p in (ROOT / d).rglob("*") if p.suffix in (".h", ".cpp")]
    for f in files:
        a = folder_of(f)
        if a is None:
            continue
        for line in f.read_text(errors="replace").splitlines():
            m = INCLUDE.match(line)
            if m and m.group(1) != a:
                out[(a, m.group(1))].add(str(f.relative_to(ROOT)))
    return out


def cycle(graph):
    """A cycle as a list of folders, or None."""
    state, stack = {}, []

    def visit(v):
        state[v] = 1
        stack.append(v)
        for w in sorted(graph.get(v, ())):
            if state.get(w) == 1:
                return stack[stack.index(w):] + [w]
            if w not in state:
                c = visit(w)
                if c:
                    return c
        state[v] = 2
        stack.pop()
        return None

    for v in sorted(graph):
        if v not in state:
            c = visit(v)
            if c:
                return c
    return None


def main():
    e = edges()
    graph = defaultdict(set)
    for a, b in e:
        graph[a].add(b)
    if "--dot" in sys.argv:
        print("digraph sensorplan {")
        for a, b in sorted(e):
            print(f'  "{a}" -> "{b}";')
        print("}")
        return 0
    bad = [(a, b) for a, b in sorted(e) if b not in ALLOWED.get(a, set())]
    c = cycle(graph)
    if "--check" in sys.argv:
        for a, b in bad:
            print(f"not allowed: {a} -> {b} ({', '.join(sorted(e[(a, b)])[:4])})")
        if c:
            print("cycle: " + " -> ".join(c))
        if bad or c:
            return 1
        print(f"folder graph: {len(e)} edges between {len(graph)} folders, acyclic, all allowed")
        return 0
    for (a, b), fs in sorted(e.items()):
        mark = "" if b in ALLOWED.get(a, set()) else "   <-- not allowed"
        print(f"{a} -> {b}{mark}: {', '.join(sorted(fs)[:3])}{' ...' if len(fs) > 3 else ''}")
    print("cycle: " + " -> ".join(c) if c else "acyclic")
    return 0


if __name__ == "__main__":
    sys.exit(main())
