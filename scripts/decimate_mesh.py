#!/usr/bin/env python3
"""Decimate a triangle mesh by vertex clustering, for collision geometry too big to bundle.

    scripts/decimate_mesh.py IN OUT --triangles N

Reads binary or ASCII STL, OBJ (v/f lines) or Collada (<triangles>/<polylist> under <node>s, their
<matrix> transforms and the <unit> scale, as the mesh loader's assimp applies them); writes binary STL
or a minimal Collada file (one geometry, identity node, metres), chosen by OUT's extension. Vertices
are snapped to the centroid of their cell in a uniform grid whose cell size is bisected until at most
N triangles survive (triangles whose corners share a cell, and repeats, are dropped). The largest
displacement of a vertex is the cell's diagonal, printed with the result. Python 3 standard library only.
"""
import argparse
import math
import os
import re
import struct
import sys
import xml.etree.ElementTree as ET


def fail(message):
    sys.exit("decimate_mesh.py: " + message)


def read_stl(path):
    data = open(path, "rb").read()
    if len(data) >= 84:
        count = struct.unpack_from("<I", data, 80)[0]
        if 84 + 50 * count == len(data):
            tris = []
            for i in range(count):
                v = struct.unpack_from("<12f", data, 84 + 50 * i)
                tris.append((v[3:6], v[6:9], v[9:12]))
            return tris
    words = data.decode("ascii", "replace").split()
    points = [tuple(float(w) for w in words[i + 1:i + 4]) for i, w in enumerate(words) if w == "vertex"]
    if not points or len(points) % 3:
        fail(path + ": neither a binary STL nor an ASCII one with whole facets")
    return [tuple(points[i:i + 3]) for i in range(0, len(points), 3)]


def read_obj(path):
    vertices, tris = [], []
    for line in open(path, encoding="utf-8", errors="replace"):
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            vertices.append(tuple(float(x) for x in w[1:4]))
        elif w[0] == "f":
            idx = [int(x.split("/")[0]) for x in w[1:]]
            idx = [i - 1 if i > 0 else len(vertices) + i for i in idx]
            for k in range(1, len(idx) - 1):
                tris.append((vertices[idx[0]], vertices[idx[k]], vertices[idx[k + 1]]))
    return tris


def local(tag):
    return tag.rsplit("}", 1)[-1]


def children(element, name):
    return [c for c in element if local(c.tag) == name]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def read_dae(path):
    root = ET.parse(path).getroot()
    scale = 1.0
    for element in root.iter():
        if local(element.tag) == "unit" and element.get("meter"):
            scale = float(element.get("meter"))
    by_id = {e.get("id"): e for e in root.iter() if e.get("id")}

    def positions(mesh):
        vertices = next(iter(children(mesh, "vertices")), None)
        source_id = None
        for inp in children(vertices, "input") if vertices is not None else []:
            if inp.get("semantic") == "POSITION":
                source_id = inp.get("source").lstrip("#")
        array = next(e for e in by_id[source_id].iter() if local(e.tag) == "float_array")
        values = [float(x) for x in array.text.split()]
        return [tuple(values[i:i + 3]) for i in range(0, len(values) - 2, 3)]

    def geometry_triangles(geometry):
        out = []
        for mesh in children(geometry, "mesh"):
            points = positions(mesh)
            for prim in mesh:
                kind = local(prim.tag)
                if kind not in ("triangles", "polylist", "polygons", "lines", "linestrips", "trifans", "tristrips"):
                    continue
                if kind not in ("triangles", "polylist"):
                    fail(path + ": <" + kind + "> is not read (only <triangles> and <polylist>)")
                inputs = children(prim, "input")
                stride = 1 + max(int(i.get("offset", "0")) for i in inputs)
                vertex_offset = next(int(i.get("offset", "0")) for i in inputs if i.get("semantic") == "VERTEX")
                p = [int(x) for x in next(iter(children(prim, "p"))).text.split()]
                corners = [points[p[k + vertex_offset]] for k in range(0, len(p), stride)]
                counts = [3] * (len(corners) // 3)
                if kind == "polylist":
                    counts = [int(x) for x in next(iter(children(prim, "vcount"))).text.split()]
                at = 0
                for n in counts:
                    for k in range(1, n - 1):
                        out.append((corners[at], corners[at + k], corners[at + k + 1]))
                    at += n
        return out

    def transform(point, m):
        return tuple(scale * (m[i][0] * point[0] + m[i][1] * point[1] + m[i][2] * point[2] + m[i][3]) for i in range(3))

    tris = []

    def walk(node, parent):
        m = parent
        for t in node:
            kind = local(t.tag)
            if kind == "matrix":
                v = [float(x) for x in t.text.split()]
                m = matmul(m, [v[0:4], v[4:8], v[8:12], v[12:16]])
            elif kind in ("translate", "rotate", "scale", "lookat", "skew"):
                fail(path + ": node transform <" + kind + "> is not read (only <matrix>)")
        for inst in children(node, "instance_geometry"):
            for a, b, c in geometry_triangles(by_id[inst.get("url").lstrip("#")]):
                tris.append((transform(a, m), transform(b, m), transform(c, m)))
        if children(node, "instance_node"):
            fail(path + ": <instance_node> is not read")
        for child in children(node, "node"):
            walk(child, m)

    identity = [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]
    for scene in (e for e in root.iter() if local(e.tag) == "visual_scene"):
        for node in children(scene, "node"):
            walk(node, identity)
    return tris


def cluster(tris, cell):
    """Snaps every vertex to the centroid of its grid cell; returns (vertices, index triangles)."""
    key_of = {}
    sums = []
    indexed = []
    for tri in tris:
        corner = []
        for p in tri:
            key = (math.floor(p[0] / cell), math.floor(p[1] / cell), math.floor(p[2] / cell))
            if key not in key_of:
                key_of[key] = len(sums)
                sums.append([0.0, 0.0, 0.0, 0])
            s = sums[key_of[key]]
            s[0] += p[0]
            s[1] += p[1]
            s[2] += p[2]
            s[3] += 1
            corner.append(key_of[key])
        indexed.append(corner)
    seen = set()
    faces = []
    for a, b, c in indexed:
        if a == b or b == c or a == c:
            continue
        key = tuple(sorted((a, b, c)))
        if key in seen:
            continue
        seen.add(key)
        faces.append((a, b, c))
    used = sorted({i for f in faces for i in f})
    renumber = {old: new for new, old in enumerate(used)}
    vertices = [tuple(sums[i][k] / sums[i][3] for k in range(3)) for i in used]
    return vertices, [tuple(renumber[i] for i in f) for f in faces]


def decimate(tris, budget):
    if len(tris) <= budget:
        return cluster(tris, 1e-9), 0.0
    lo = [min(p[k] for t in tris for p in t) for k in range(3)]
    hi = [max(p[k] for t in tris for p in t) for k in range(3)]
    small, large = 1e-6, max(h - l for h, l in zip(hi, lo))
    best = cluster(tris, large), large
    for _ in range(30):
        middle = math.sqrt(small * large)
        result = cluster(tris, middle)
        if len(result[1]) <= budget:
            best, large = (result, middle), middle
        else:
            small = middle
        if large / small < 1.02:
            break
    return best


def write_stl(path, vertices, faces):
    with open(path, "wb") as out:
        out.write(b"decimate_mesh.py vertex clustering".ljust(80, b" "))
        out.write(struct.pack("<I", len(faces)))
        for f in faces:
            a, b, c = (vertices[i] for i in f)
            u = [b[k] - a[k] for k in range(3)]
            v = [c[k] - a[k] for k in range(3)]
            n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            length = math.sqrt(sum(x * x for x in n)) or 1.0
            out.write(struct.pack("<12fH", *[x / length for x in n], *a, *b, *c, 0))


def write_dae(path, vertices, faces, source):
    name = re.sub(r"[^A-Za-z0-9_]", "_", os.path.splitext(os.path.basename(path))[0])
    floats = " ".join("%.6g %.6g %.6g" % v for v in vertices)
    indices = " ".join("%d %d %d" % f for f in faces)
    text = f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <contributor><authoring_tool>sensorplan scripts/decimate_mesh.py (vertex clustering of {source})</authoring_tool></contributor>
    <unit name="meter" meter="1"/>
    <up_axis>Z_UP</up_axis>
  </asset>
  <library_geometries>
    <geometry id="{name}-mesh" name="{name}">
      <mesh>
        <source id="{name}-positions">
          <float_array id="{name}-positions-array" count="{3 * len(vertices)}">{floats}</float_array>
          <technique_common>
            <accessor source="#{name}-positions-array" count="{len(vertices)}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="{name}-vertices"><input semantic="POSITION" source="#{name}-positions"/></vertices>
        <triangles count="{len(faces)}">
          <input semantic="VERTEX" source="#{name}-vertices" offset="0"/>
          <p>{indices}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="Scene" name="Scene">
      <node id="{name}" name="{name}" type="NODE">
        <instance_geometry url="#{name}-mesh" name="{name}"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>
"""
    open(path, "w", encoding="utf-8").write(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--triangles", type=int, required=True, help="the most triangles the output may have")
    args = parser.parse_args()
    if args.triangles < 4:
        fail("--triangles must be at least 4")
    readers = {".stl": read_stl, ".obj": read_obj, ".dae": read_dae}
    ext_in = os.path.splitext(args.input)[1].lower()
    ext_out = os.path.splitext(args.output)[1].lower()
    if ext_in not in readers:
        fail(args.input + ": reads .stl, .obj and .dae only")
    if ext_out not in (".stl", ".dae"):
        fail(args.output + ": writes .stl and .dae only")
    try:
        tris = readers[ext_in](args.input)
    except OSError as e:
        fail(args.input + ": " + e.strerror)
    except (ET.ParseError, ValueError, KeyError, IndexError, StopIteration, AttributeError) as e:
        fail(args.input + ": cannot be read as " + ext_in + " (" + (str(e) or type(e).__name__) + ")")
    if not tris:
        fail(args.input + ": contains no triangles")
    (vertices, faces), cell = decimate(tris, args.triangles)
    if ext_out == ".stl":
        write_stl(args.output, vertices, faces)
    else:
        write_dae(args.output, vertices, faces, os.path.basename(args.input))
    print("%s: %d -> %d triangles, cell %.4f m (vertices moved at most %.4f m), %d bytes"
          % (args.output, len(tris), len(faces), cell, cell * math.sqrt(3), os.path.getsize(args.output)))


if __name__ == "__main__":
    main()
