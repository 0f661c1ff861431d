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
    "search": {"core", "graph"},
    "cspace": {"core", "graph", "kinematics"},
    "scene": {"core", "graph", "search", "cspace", "kinematics", "collision"},
    # planners/*.cpp and most planners headers are sensorplan::planners (OMPL only); the OMPL adapters
    # of a scene (ARM_ADAPTERS) are sensorplan::arm and alone may include collision and scene.
    "planners": {"core", "graph", "search", "cspace", "kinematics", "collision", "scene"},
    "viz": {"core", "graph", "search", "cspace"},
    "eval": {"core", "graph", "search", "cspace", "kinematics", "viz"},
    "reactive": {"core", "graph", "search", "cspace", "kinematics", "collision", "scene"},
    "runs": {"core", "graph", "search", "cspace", "kinematics", "io", "collision", "scene", "planners"},
    "cli": {"core", "graph", "search", "cspace", "kinematics", "io", "collision", "scene", "planners", "viz",
            "eval", "reactive", "runs"},
}
# The planners files that are sensorplan::arm's (FCL): the only ones of planners/ that may include
# collision/ or scene/.
ARM_ADAPTERS = {
    "include/sensorplan/planners/ArmMotionValidator.h",
    "include/sensorplan/planners/ArmValidityChecker.h",
    "include/sensorplan/planners/SceneSetup.h",
    "src/planners/ArmMotionValidator.cpp",
    "src/planners/ArmValidityChecker.cpp",
    "src/planners/SceneSetup.cpp",
}
# The cli files that may include collision/ (the FCL world's counters, obstacles and cross-sections);
# the others reach it through scene/ and runs/.
CLI_COLLISION = {
    "src/cli/BenchmarkCommand.cpp",
    "src/cli/ReactiveCommand.cpp",
    "src/cli/SceneCheckCommand.cpp",
    "src/cli/ScenePicture.cpp",
    "src/cli/Viewer.cpp",
    "src/cli/Viewer3d.cpp",
}
# Folders whose files include no third-party header of these prefixes (scene/ means file -> Scene:
# no OMPL, no JSON).
FORBIDDEN_SYSTEM = {"scene": ("ompl/", "nlohmann/")}
SYSTEM_INCLUDE = re.compile(r'^\s*#\s*include\s+<([^>]+)>')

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


def rule_breaks(e):
    """Edges and includes that the folder table allows but a finer rule forbids, as messages."""
    out = []
    for (a, b), fs in sorted(e.items()):
        if a == "planners" and b in ("collision", "scene"):
            out += [f"not allowed: {f} (planners, not an arm adapter) includes {b}/" for f in sorted(fs - ARM_ADAPTERS)]
        if a == "cli" and b == "collision":
            out += [f"not allowed: {f} includes collision/ (not in CLI_COLLISION)" for f in sorted(fs - CLI_COLLISION)]
    files = [p for d in ("include", "src") for p in (ROOT / d).rglob("*") if p.suffix in (".h", ".cpp")]
    for f in files:
        prefixes = FORBIDDEN_SYSTEM.get(folder_of(f))
        if not prefixes:
            continue
        for line in f.read_text(errors="replace").splitlines():
            m = SYSTEM_INCLUDE.match(line)
            if m and m.group(1).startswith(prefixes):
                out.append(f"not allowed: {f.relative_to(ROOT)} ({folder_of(f)}) includes <{m.group(1)}>")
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
    breaks = rule_breaks(e)
    if "--check" in sys.argv:
        for a, b in bad:
            print(f"not allowed: {a} -> {b} ({', '.join(sorted(e[(a, b)])[:4])})")
        for message in breaks:
            print(message)
        if c:
            print("cycle: " + " -> ".join(c))
        if bad or breaks or c:
            return 1
        print(f"folder graph: {len(e)} edges between {len(graph)} folders, acyclic, all allowed")
        return 0
    for (a, b), fs in sorted(e.items()):
        mark = "" if b in ALLOWED.get(a, set()) else "   <-- not allowed"
        print(f"{a} -> {b}{mark}: {', '.join(sorted(fs)[:3])}{' ...' if len(fs) > 3 else ''}")
    for message in breaks:
        print(message)
    print("cycle: " + " -> ".join(c) if c else "acyclic")
    return 0


if __name__ == "__main__":
    sys.exit(main())
