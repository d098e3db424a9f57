#!/usr/bin/env python3
"""Writes closed triangle meshes as STL files, for -NAME_shape mesh objects and their tests.

  make_stl.py box XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX OUT.stl [--binary]
  make_stl.py sphere CX,CY,CZ,R OUT.stl [--level L] [--binary]
  make_stl.py sheet XMIN,YMIN,XMAX,YMAX,Z OUT.stl [--binary]

box: 12 triangles, each face split along one diagonal. sphere: an icosahedron whose triangles
are split L times into four (20 * 4^L triangles), every vertex on the sphere. sheet: an open
horizontal rectangle of 2 triangles, its normals up (+z). Normals point outwards, vertices go
counter-clockwise seen from outside (from above). STL stores single-precision floats:
coordinates that must be exact (a box on given planes) should be exact in float, e.g. integers
in millimetres, read with -NAME_scale 0.001.
"""
import argparse
import math
import struct
import sys


def box(b):
    x0, y0, z0, x1, y1, z1 = b
    v = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]  # index = 4 iz + 2 iy + ix
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]  # -z +z -y +y -x +x
    tris = []
    for a, b_, c, d in quads:
        tris += [(v[a], v[b_], v[c]), (v[a], v[c], v[d])]
    return tris


def sphere(c, r, level):
    t = (1 + math.sqrt(5)) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
         (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    unit = lambda p: tuple(x / math.sqrt(sum(y * y for y in p)) for x in p)
    tris = [tuple(unit(v[i]) for i in tri) for tri in f]
    for _ in range(level):
        mid = lambda p, q: unit(tuple((a + b) / 2 for a, b in zip(p, q)))
        tris = [s for a, b, cc in tris for s in ((a, mid(a, b), mid(cc, a)), (b, mid(b, cc), mid(a, b)), (cc, mid(cc, a), mid(b, cc)), (mid(a, b), mid(b, cc), mid(cc, a)))]
    return [tuple(tuple(c[d] + r * p[d] for d in range(3)) for p in tri) for tri in tris]


def sheet(v):
    x0, y0, x1, y1, z = v
    return [((x0, y0, z), (x1, y0, z), (x1, y1, z)), ((x0, y0, z), (x1, y1, z), (x0, y1, z))]


def normal(t):
    a, b, c = t
    u = [b[d] - a[d] for d in range(3)]
    w = [c[d] - a[d] for d in range(3)]
    n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
    s = math.sqrt(sum(x * x for x in n)) or 1
    return [x / s for x in n]


def write(path, tris, binary):
    if binary:
        with open(path, "wb") as f:
            f.write(b"make_stl.py".ljust(80, b" ") + struct.pack("<I", len(tris)))
            for t in tris:
                f.write(struct.pack("<12fH", *normal(t), *[x for p in t for x in p], 0))
    else:
        with open(path, "w") as f:
            f.write("solid make_stl\n")
            for t in tris:
                f.write("facet normal %.9g %.9g %.9g\n outer loop\n" % tuple(normal(t)))
                for p in t:
                    f.write("  vertex %.9g %.9g %.9g\n" % p)
                f.write(" endloop\nendfacet\n")
            f.write("endsolid make_stl\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("shape", choices=["box", "sphere", "sheet"])
    ap.add_argument("values", help="box: xmin,ymin,zmin,xmax,ymax,zmax; sphere: cx,cy,cz,r; sheet: xmin,ymin,xmax,ymax,z")
    ap.add_argument("out")
    ap.add_argument("--level", type=int, default=3, help="sphere: subdivisions of the icosahedron (default 3: 1280 triangles)")
    ap.add_argument("--binary", action="store_true", help="binary STL (default ASCII)")
    a = ap.parse_args()
    v = [float(x) for x in a.values.split(",")]
    need = {"box": 6, "sphere": 4, "sheet": 5}[a.shape]
    if len(v) != need:
        sys.exit(f"make_stl.py: {a.shape} takes {need} values, got {len(v)}")
    tris = {"box": lambda: box(v), "sphere": lambda: sphere(v[:3], v[3], a.level), "sheet": lambda: sheet(v)}[a.shape]()
    write(a.out, tris, a.binary)


if __name__ == "__main__":
    main()
