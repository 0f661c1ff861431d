#!/usr/bin/env python3
"""Write the small meshes sensorplan's tests and bundled scenes use (python3 standard library only).

Outputs (all sizes in metres, z up, right-handed, triangles wound counter-clockwise seen from outside):

  environments/meshes/
    box.stl box_binary.stl box.obj box.ply box.dae
        The same box, size BOX_SIZE, centred at the origin, axis-aligned. In box.dae the geometry is
        stored elsewhere and only the node tree (translate, then rotate + scale) puts it there, so a
        loader that ignores node transforms gets a different box.
    cylinder.stl cylinder_binary.stl cylinder.obj cylinder.ply cylinder.dae
        A closed cylinder, radius CYL_RADIUS, length CYL_LENGTH, axis z, centred at the origin (the
        convention of fcl::Cylinder), CYL_SEGMENTS sides (inscribed polygon). cylinder.dae places it
        with a <matrix> node transform.
    conveyor.dae   belt on four legs with rails and X braces; one leg geometry instanced four times.
    bucket.stl     a plant bucket: tapered open-top shell with a wall thickness (binary STL).
    workcell.obj   a table, two pillars and a three-board shelf between them (one OBJ object each).

  tests/data/meshes/  (inputs the mesh-loading error tests expect to fail on)
    empty.stl      zero bytes
    corrupt.stl    binary STL header promising more facets than the file holds
    corrupt.dae    Collada file cut off in the middle of its XML
    points.ply     vertices only, no faces
    lines.obj      vertices and line elements only
    nan.stl        binary STL whose first vertex is NaN

The output is deterministic (no time stamps), so running the script again changes nothing.
Usage: scripts/make_meshes.py [--root DIR]   (DIR defaults to the repository root)
"""

import argparse
import math
import os
import struct

BOX_SIZE = (1.0, 0.6, 0.4)
CYL_RADIUS = 0.3
CYL_LENGTH = 0.8
CYL_SEGMENTS = 48


# ----------------------------------------------------------------------------------------------------
# small 4x4 matrix helpers (row-major lists of lists)


def identity():
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def translation(x, y, z):
    m = identity()
    m[0][3], m[1][3], m[2][3] = x, y, z
    return m


def scaling(x, y, z):
    m = identity()
    m[0][0], m[1][1], m[2][2] = x, y, z
    return m


def rotation(axis, degrees):
    """Rotation about a unit axis by an angle in degrees (the meaning of Collada's <rotate>)."""
    x, y, z = axis
    n = math.sqrt(x * x + y * y + z * z)
    x, y, z = x / n, y / n, z / n
    a = math.radians(degrees)
    c, s, t = math.cos(a), math.sin(a), 1.0 - math.cos(a)
    return [
        [t * x * x + c, t * x * y - s * z, t * x * z + s * y, 0.0],
        [t * x * y + s * z, t * y * y + c, t * y * z - s * x, 0.0],
        [t * x * z - s * y, t * y * z + s * x, t * z * z + c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]


def inverse_affine(m):
    """Inverse of an affine 4x4 matrix (general 3x3 part, by the adjugate)."""
    a = [row[:3] for row in m[:3]]
    det = (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
    inv = [[0.0] * 3 for _ in range(3)]
    for i in range(3):
        for j in range(3):
            r = [k for k in range(3) if k != j]
            c = [k for k in range(3) if k != i]
            minor = a[r[0]][c[0]] * a[r[1]][c[1]] - a[r[0]][c[1]] * a[r[1]][c[0]]
            inv[i][j] = ((-1) ** (i + j)) * minor / det
    t = [m[0][3], m[1][3], m[2][3]]
    out = identity()
    for i in range(3):
        for j in range(3):
            out[i][j] = inv[i][j]
        out[i][3] = -sum(inv[i][k] * t[k] for k in range(3))
    return out


def transform_points(m, points):
    return [tuple(m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3] for i in range(3)) for p in points]


# ----------------------------------------------------------------------------------------------------
# primitive geometry: (vertices, triangles) with outward counter-clockwise triangles


def box(size, center=(0.0, 0.0, 0.0)):
    hx, hy, hz = size[0] / 2.0, size[1] / 2.0, size[2] / 2.0
    cx, cy, cz = center
    v = [(cx + sx * hx, cy + sy * hy, cz + sz * hz) for sz in (-1, 1) for sy in (-1, 1) for sx in (-1, 1)]
    # vertex index = ix + 2*iy + 4*iz with i = 0 for -, 1 for +
    quads = [
        (0, 2, 3, 1),  # z-
        (4, 5, 7, 6),  # z+
        (0, 1, 5, 4),  # y-
        (2, 6, 7, 3),  # y+
        (0, 4, 6, 2),  # x-
        (1, 3, 7, 5),  # x+
    ]
    t = []
    for a, b, c, d in quads:
        t.append((a, b, c))
        t.append((a, c, d))
    return v, t


def cylinder(radius, length, segments):
    h = length / 2.0
    v = []
    for z in (-h, h):
        for i in range(segments):
            a = 2.0 * math.pi * i / segments
            v.append((radius * math.cos(a), radius * math.sin(a), z))
    bottom_center, top_center = len(v), len(v) + 1
    v += [(0.0, 0.0, -h), (0.0, 0.0, h)]
    t = []
    for i in range(segments):
        j = (i + 1) % segments
        b0, b1, t0, t1 = i, j, segments + i, segments + j
        t.append((b0, b1, t1))
        t.append((b0, t1, t0))
        t.append((bottom_center, b1, b0))
        t.append((top_center, t0, t1))
    return v, t


def bucket(bottom_radius, top_radius, height, wall, segments):
    """Tapered open-top container with a wall thickness, as one closed surface."""
    inner_bottom_radius = bottom_radius - wall
    inner_top_radius = top_radius - wall
    rings = [
        (bottom_radius, 0.0),  # 0 outer bottom
        (top_radius, height),  # 1 outer top
        (inner_top_radius, height),  # 2 inner top
        (inner_bottom_radius, wall),  # 3 inner bottom
    ]
    v = []
    for r, z in rings:
        for i in range(segments):
            a = 2.0 * math.pi * i / segments
            v.append((r * math.cos(a), r * math.sin(a), z))
    outer_center, inner_center = len(v), len(v) + 1
    v += [(0.0, 0.0, 0.0), (0.0, 0.0, wall)]

    def idx(ring, i):
        return ring * segments + i % segments

    t = []
    for i in range(segments):
        for ring in range(3):  # outer wall, rim, inner wall: ring -> ring + 1, all facing outward/up/inward
            a0, a1 = idx(ring, i), idx(ring, i + 1)
            b0, b1 = idx(ring + 1, i), idx(ring + 1, i + 1)
            t.append((a0, a1, b1))
            t.append((a0, b1, b0))
        t.append((outer_center, idx(0, i + 1), idx(0, i)))  # underside, facing down
        t.append((inner_center, idx(3, i), idx(3, i + 1)))  # inner floor, facing up
    return v, t


# ----------------------------------------------------------------------------------------------------
# writers. A "part" is (name, vertices, triangles) in final (world) coordinates.


def fmt(x):
    if abs(x) < 5e-13:
        x = 0.0
    return "%.9g" % x


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    w = [c[i] - a[i] for i in range(3)]
    n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / length for x in n]


def all_triangles(parts):
    for _, v, t in parts:
        for a, b, c in t:
            yield v[a], v[b], v[c]


def write_stl_ascii(path, name, parts):
    lines = ["solid " + name]
    for a, b, c in all_triangles(parts):
        lines.append("  facet normal " + " ".join(fmt(x) for x in normal(a, b, c)))
        lines.append("    outer loop")
        for p in (a, b, c):
            lines.append("      vertex " + " ".join(fmt(x) for x in p))
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append("endsolid " + name)
    write_text(path, "\n".join(lines) + "\n")


def stl_binary_bytes(name, parts, facet_count=None):
    tris = list(all_triangles(parts))
    # The header must not begin with "solid", or readers take the file for ASCII.
    header = ("binary STL " + name + " by sensorplan make_meshes.py").encode("ascii")[:80].ljust(80, b" ")
    out = [header, struct.pack("<I", len(tris) if facet_count is None else facet_count)]
    for a, b, c in tris:
        out.append(struct.pack("<12fH", *normal(a, b, c), *a, *b, *c, 0))
    return b"".join(out)


def write_stl_binary(path, name, parts):
    write_bytes(path, stl_binary_bytes(name, parts))


def write_obj(path, parts, comment):
    lines = ["# " + comment]
    offset = 1
    for name, v, t in parts:
        lines.append("o " + name)
        lines += ["v " + " ".join(fmt(x) for x in p) for p in v]
        lines += ["f %d %d %d" % (a + offset, b + offset, c + offset) for a, b, c in t]
        offset += len(v)
    write_text(path, "\n".join(lines) + "\n")


def write_ply(path, parts, comment):
    verts, tris = [], []
    for _, v, t in parts:
        base = len(verts)
        verts += v
        tris += [(a + base, b + base, c + base) for a, b, c in t]
    lines = [
        "ply", "format ascii 1.0", "comment " + comment,
        "element vertex %d" % len(verts), "property float x", "property float y", "property float z",
        "element face %d" % len(tris), "property list uchar int vertex_indices", "end_header"
    ]
    lines += [" ".join(fmt(x) for x in p) for p in verts]
    lines += ["3 %d %d %d" % t for t in tris]
    write_text(path, "\n".join(lines) + "\n")


def dae_transform_xml(ops, indent):
    """ops: list of ("translate", (x,y,z)) | ("rotate", (ax,ay,az,deg)) | ("scale", (x,y,z)) | ("matrix", m)."""
    out = []
    for kind, value in ops:
        if kind == "matrix":
            text = " ".join(fmt(value[i][j]) for i in range(4) for j in range(4))
        else:
            text = " ".join(fmt(x) for x in value)
        out.append("%s<%s>%s</%s>" % (indent, kind, text, kind))
    return out


def dae_ops_matrix(ops):
    m = identity()
    for kind, value in ops:
        if kind == "translate":
            m = matmul(m, translation(*value))
        elif kind == "rotate":
            m = matmul(m, rotation(value[:3], value[3]))
        elif kind == "scale":
            m = matmul(m, scaling(*value))
        else:
            m = matmul(m, value)
    return m


def write_dae(path, geometries, nodes, comment):
    write_text(path, dae_text(geometries, nodes, comment))


def dae_text(geometries, nodes, comment):
    """geometries: {id: (vertices, triangles)} in geometry-local coordinates.
    nodes: list of {"name", "ops", "geometry" (id or None), "children" (list of nodes)}."""
    x = ['<?xml version="1.0" encoding="utf-8"?>']
    x.append('<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">')
    x.append("  <asset>")
    x.append("    <contributor><authoring_tool>sensorplan scripts/make_meshes.py</authoring_tool>"
             "<comments>%s</comments></contributor>" % comment)
    x.append("    <created>2024-01-01T00:00:00</created>")
    x.append("    <modified>2024-01-01T00:00:00</modified>")
    x.append('    <unit name="meter" meter="1"/>')
    x.append("    <up_axis>Z_UP</up_axis>")
    x.append("  </asset>")
    x.append("  <library_geometries>")
    for gid, (v, t) in geometries.items():
        x.append('    <geometry id="%s-mesh" name="%s">' % (gid, gid))
        x.append("      <mesh>")
        x.append('        <source id="%s-positions">' % gid)
        x.append('          <float_array id="%s-positions-array" count="%d">%s</float_array>' %
                 (gid, 3 * len(v), " ".join(fmt(c) for p in v for c in p)))
        x.append("          <technique_common>")
        x.append('            <accessor source="#%s-positions-array" count="%d" stride="3">' % (gid, len(v)))
        x.append('              <param name="X" type="float"/><param name="Y" type="float"/>'
                 '<param name="Z" type="float"/>')
        x.append("            </accessor>")
        x.append("          </technique_common>")
        x.append("        </source>")
        x.append('        <vertices id="%s-vertices"><input semantic="POSITION" source="#%s-positions"/></vertices>' %
                 (gid, gid))
        x.append('        <triangles count="%d">' % len(t))
        x.append('          <input semantic="VERTEX" source="#%s-vertices" offset="0"/>' % gid)
        x.append("          <p>%s</p>" % " ".join(str(i) for tri in t for i in tri))
        x.append("        </triangles>")
        x.append("      </mesh>")
        x.append("    </geometry>")
    x.append("  </library_geometries>")
    x.append("  <library_visual_scenes>")
    x.append('    <visual_scene id="Scene" name="Scene">')

    def emit(node, depth):
        ind = "  " * depth
        x.append('%s<node id="%s" name="%s" type="NODE">' % (ind, node["name"], node["name"]))
        x.extend(dae_transform_xml(node.get("ops", []), ind + "  "))
        if node.get("geometry"):
            x.append('%s  <instance_geometry url="#%s-mesh"/>' % (ind, node["geometry"]))
        for child in node.get("children", []):
            emit(child, depth + 1)
        x.append("%s</node>" % ind)

    for node in nodes:
        emit(node, 3)
    x.append("    </visual_scene>")
    x.append("  </library_visual_scenes>")
    x.append('  <scene><instance_visual_scene url="#Scene"/></scene>')
    x.append("</COLLADA>")
    return "\n".join(x) + "\n"


def write_text(path, text):
    write_bytes(path, text.encode("ascii"))


def write_bytes(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)
    if len(data) > 100 * 1024:
        raise SystemExit("%s is %d bytes, above the 100 KB budget" % (path, len(data)))
    print("wrote %s (%d bytes)" % (path, len(data)))


# ----------------------------------------------------------------------------------------------------
# the files


def write_primitive_set(out, name, verts, tris, dae_nodes_ops, comment):
    """One primitive in every format. dae_nodes_ops: list of op lists, outermost node first; the Collada
    geometry is stored so that only these nested node transforms put it where the other formats have it."""
    parts = [(name, verts, tris)]
    write_stl_ascii(os.path.join(out, name + ".stl"), name, parts)
    write_stl_binary(os.path.join(out, name + "_binary.stl"), name, parts)
    write_obj(os.path.join(out, name + ".obj"), parts, comment)
    write_ply(os.path.join(out, name + ".ply"), parts, comment)

    chain = identity()
    for ops in dae_nodes_ops:
        chain = matmul(chain, dae_ops_matrix(ops))
    local = transform_points(inverse_affine(chain), verts)
    node = None
    for depth, ops in reversed(list(enumerate(dae_nodes_ops))):
        node = {"name": "%s_node%d" % (name, depth), "ops": ops, "children": [node] if node else [],
                "geometry": name if node is None else None}
    write_dae(os.path.join(out, name + ".dae"), {name: (local, tris)}, [node],
              comment + "; geometry is placed by the node transforms")


def conveyor(out):
    belt_size = (2.0, 0.5, 0.1)
    belt_z = 0.75
    leg_size = (0.06, 0.06, belt_z - belt_size[2] / 2.0)
    leg_x, leg_y = 0.9, 0.2
    rail_z = 0.25
    geometries = {
        "belt": box(belt_size),
        "leg": box(leg_size),
        "rail_x": box((2 * leg_x, 0.04, 0.04)),
        "rail_y": box((0.04, 2 * leg_y, 0.04)),
    }
    nodes = [{"name": "belt", "ops": [("translate", (0.0, 0.0, belt_z))], "geometry": "belt"}]
    for i, (sx, sy) in enumerate([(-1, -1), (1, -1), (1, 1), (-1, 1)]):
        nodes.append({"name": "leg%d" % i, "ops": [("translate", (sx * leg_x, sy * leg_y, leg_size[2] / 2.0))],
                      "geometry": "leg"})
    for sy in (-1, 1):
        nodes.append({"name": "rail_x_%s" % ("front" if sy < 0 else "back"),
                      "ops": [("translate", (0.0, sy * leg_y, rail_z))], "geometry": "rail_x"})
    for sx in (-1, 1):
        nodes.append({"name": "rail_y_%s" % ("left" if sx < 0 else "right"),
                      "ops": [("translate", (sx * leg_x, 0.0, rail_z))], "geometry": "rail_y"})
    # X braces on both long sides, between the rail and the belt, just inside the legs
    z0, z1 = rail_z + 0.02, belt_z - belt_size[2] / 2.0
    length = math.hypot(2 * leg_x, z1 - z0)
    geometries["brace"] = box((length, 0.03, 0.03))
    angle = math.degrees(math.atan2(z1 - z0, 2 * leg_x))
    zc = (z0 + z1) / 2.0
    for sy in (-1, 1):
        for k, a in enumerate((angle, -angle)):
            nodes.append({"name": "brace_%s%d" % ("front" if sy < 0 else "back", k),
                          "ops": [("translate", (0.0, sy * (leg_y - 0.045), zc)), ("rotate", (0.0, -1.0, 0.0, a))],
                          "geometry": "brace"})
    write_dae(os.path.join(out, "conveyor.dae"), geometries,
              [{"name": "conveyor", "ops": [], "children": nodes}],
              "conveyor: belt %gx%gx%g m on four legs, top at z=%g" % (*belt_size, belt_z + belt_size[2] / 2.0))


def workcell(out):
    parts = []
    top = (1.2, 0.8, 0.04)
    table_height = 0.75
    parts.append(("table_top",) + box(top, (0.0, 0.0, table_height - top[2] / 2.0)))
    leg_h = table_height - top[2]
    for i, (sx, sy) in enumerate([(-1, -1), (1, -1), (1, 1), (-1, 1)]):
        parts.append(("table_leg%d" % i,) + box((0.05, 0.05, leg_h), (sx * 0.55, sy * 0.35, leg_h / 2.0)))
    pillar, pillar_h, pillar_x, pillar_y = 0.12, 2.0, 0.9, 0.6
    for name, sx in (("pillar_left", -1), ("pillar_right", 1)):
        parts.append((name,) + box((pillar, pillar, pillar_h), (sx * pillar_x, pillar_y, pillar_h / 2.0)))
    span = 2 * pillar_x - pillar
    for i, z in enumerate((1.2, 1.5, 1.8)):
        parts.append(("shelf_board%d" % i,) + box((span, 0.3, 0.02), (0.0, pillar_y, z)))
    parts.append(("crossbar",) + box((span, pillar, 0.08), (0.0, pillar_y, pillar_h - 0.04)))
    write_obj(os.path.join(out, "workcell.obj"), parts,
              "work cell: table (top at z=0.75), two 2 m pillars, shelf boards at z=1.2/1.5/1.8")


def error_files(out):
    write_bytes(os.path.join(out, "empty.stl"), b"")
    v, t = box((1.0, 1.0, 1.0))
    # a binary STL that promises 100 facets but holds 12
    write_bytes(os.path.join(out, "corrupt.stl"), stl_binary_bytes("corrupt", [("corrupt", v, t)], facet_count=100))
    # a Collada file cut off in the middle
    full = dae_text({"box": (v, t)}, [{"name": "n", "geometry": "box"}], "cut off in the middle")
    write_text(os.path.join(out, "corrupt.dae"), full[:len(full) // 2])
    pts = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    write_text(os.path.join(out, "points.ply"), "\n".join(
        ["ply", "format ascii 1.0", "comment vertices only, no faces", "element vertex 4",
         "property float x", "property float y", "property float z", "end_header"] +
        [" ".join(fmt(c) for c in p) for p in pts]) + "\n")
    write_text(os.path.join(out, "lines.obj"), "\n".join(
        ["# vertices and line elements only, no faces"] + ["v " + " ".join(fmt(c) for c in p) for p in pts] +
        ["l 1 2", "l 1 3", "l 1 4"]) + "\n")
    nan = float("nan")
    bad = [(nan, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    write_bytes(os.path.join(out, "nan.stl"), stl_binary_bytes("nan", [("nan", bad, [(0, 1, 2), (0, 2, 3)])]))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=os.path.dirname(here), help="repository root (default: %(default)s)")
    args = parser.parse_args()
    meshes = os.path.join(args.root, "environments", "meshes")
    test_meshes = os.path.join(args.root, "tests", "data", "meshes")

    bv, bt = box(BOX_SIZE)
    write_primitive_set(meshes, "box", bv, bt, [
        [("translate", (0.3, -0.2, 0.1))],
        [("rotate", (0.0, 0.0, 1.0, 90.0)), ("scale", (2.0, 1.0, 1.0))],
    ], "box %gx%gx%g m centred at the origin" % BOX_SIZE)

    cv, ct = cylinder(CYL_RADIUS, CYL_LENGTH, CYL_SEGMENTS)
    cyl_matrix = matmul(translation(-0.25, 0.4, 0.15), rotation((1.0, 0.0, 0.0), 90.0))
    write_primitive_set(meshes, "cylinder", cv, ct, [[("matrix", cyl_matrix)]],
                        "cylinder radius %g m length %g m axis z centred at the origin, %d sides" %
                        (CYL_RADIUS, CYL_LENGTH, CYL_SEGMENTS))

    conveyor(meshes)
    write_stl_binary(os.path.join(meshes, "bucket.stl"), "bucket",
                     [("bucket",) + bucket(0.12, 0.15, 0.25, 0.01, 32)])
    workcell(meshes)
    error_files(test_meshes)


if __name__ == "__main__":
    main()
