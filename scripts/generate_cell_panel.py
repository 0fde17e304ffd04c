#!/usr/bin/python3
"""Writes the example cell's curved panel and its holes (jobs/cell_ur5/, docs/cell.md).

The panel is a segment of a cylindrical shell, a closed solid: outer radius --radius (1.2 m),
--thickness (3 mm) thick, --width (0.6 m) of arc around the cylinder's axis and --length (0.4 m)
along it. In the panel's own frame the cylinder axis is parallel to x at z = -radius, so the
outer surface's crest runs along the x axis through the origin and the outward normal there is
+z; the job places the panel with a pose. The STL (binary, float32 vertices) has --segments
facets around the arc and --axial-segments along it: each facet is a chord, at most
radius * (1 - cos(arc / segments / 2)) (16 µm with the defaults) inside the true surface, so the
holes, computed on the true surface, are never inside the mesh.

The holes are a grid on the outer surface, --rows positions around the arc by the --columns
axial positions, leaving the strip |x| < --clamp-gap / 2 free for the fixture clamp across the
panel. Each row of holes.csv is a hole in world coordinates (the panel's frame moved by
--place, no rotation) with its outward surface normal: x,y,z,nx,ny,nz, the tool approaching along
minus the normal.

Deterministic: the same arguments write the same bytes. Made with (from the repository root):
  /usr/bin/python3 scripts/generate_cell_panel.py --out-dir jobs/cell_ur5
"""
import argparse
import math
import pathlib
import struct

import numpy as np


def shell_triangles(radius, thickness, width, length, segments, axial_segments):
    """Outward-facing triangles of the closed shell segment, as an array (n, 3, 3)."""
    half_arc = 0.5 * width / radius
    theta = np.linspace(-half_arc, half_arc, segments + 1)
    xs = np.linspace(-0.5 * length, 0.5 * length, axial_segments + 1)

    def point(x, t, r):
        return (x, r * math.sin(t), r * math.cos(t) - radius)

    tris = []

    def quad(a, b, c, d):  # a b c d counter-clockwise seen from outside
        tris.append((a, b, c))
        tris.append((a, c, d))

    inner = radius - thickness
    for i in range(axial_segments):
        for j in range(segments):
            x0, x1, t0, t1 = xs[i], xs[i + 1], theta[j], theta[j + 1]
            # outer surface, normal away from the axis
            quad(point(x0, t0, radius), point(x1, t0, radius), point(x1, t1, radius), point(x0, t1, radius))
            # inner surface, normal towards the axis
            quad(point(x0, t0, inner), point(x0, t1, inner), point(x1, t1, inner), point(x1, t0, inner))
    for j in range(segments):  # the two curved end faces, x = -length/2 and x = +length/2
        t0, t1 = theta[j], theta[j + 1]
        x0, x1 = xs[0], xs[-1]
        quad(point(x0, t0, radius), point(x0, t1, radius), point(x0, t1, inner), point(x0, t0, inner))
        quad(point(x1, t0, inner), point(x1, t1, inner), point(x1, t1, radius), point(x1, t0, radius))
    for i in range(axial_segments):  # the two straight side faces, at -half_arc and +half_arc
        x0, x1 = xs[i], xs[i + 1]
        t = theta[0]
        quad(point(x0, t, inner), point(x1, t, inner), point(x1, t, radius), point(x0, t, radius))
        t = theta[-1]
        quad(point(x0, t, radius), point(x1, t, radius), point(x1, t, inner), point(x0, t, inner))
    return np.array(tris, dtype=np.float64)


def check_outward(tris, radius, thickness, length):
    """Every facet faces out of the solid, and the signed volume is the shell's (closed, outward)."""
    axis = np.array([0.0, 0.0, -radius])
    for t in tris:
        n = np.cross(t[1] - t[0], t[2] - t[0])
        c = t.mean(axis=0)
        radial = c - axis
        radial[0] = 0.0
        r = np.linalg.norm(radial)
        if abs(abs(c[0]) - 0.5 * length) < 1e-12:  # an end face
            expected = np.array([math.copysign(1.0, c[0]), 0.0, 0.0])
        elif abs(r - radius) < 0.1 * thickness:  # the outer surface
            expected = radial / r
        elif abs(r - (radius - thickness)) < 0.1 * thickness:  # the inner surface
            expected = -radial / r
        else:  # a side face: along the arc's tangent, away from the crest
            expected = math.copysign(1.0, c[1]) * np.array([0.0, radial[2], -radial[1]]) / r
        if not np.dot(n, expected) > 0:
            raise SystemExit("a facet faces inwards at %s" % c)
    volume = sum(np.dot(t[0], np.cross(t[1], t[2])) for t in tris) / 6.0
    return volume


def write_binary_stl(path, tris):
    header = b"robotour example cell: curved panel (scripts/generate_cell_panel.py)".ljust(80, b" ")
    out = bytearray(header)
    out += struct.pack("<I", len(tris))
    for t in tris:
        n = np.cross(t[1] - t[0], t[2] - t[0])
        n = n / np.linalg.norm(n)
        out += struct.pack("<3f", *n)
        for v in t:
            out += struct.pack("<3f", *v)
        out += b"\0\0"
    path.write_bytes(bytes(out))


def holes(radius, width, length, rows, columns, clamp_gap, edge, place):
    half_arc = 0.5 * width / radius - edge / radius
    thetas = np.linspace(-half_arc, half_arc, rows)
    half = columns // 2
    side = np.linspace(0.5 * clamp_gap, 0.5 * length - edge, half)
    xs = np.concatenate([-side[::-1], side])
    out = []
    for x in xs:
        for t in thetas:
            p = np.array([x, radius * math.sin(t), radius * math.cos(t) - radius]) + place
            n = np.array([0.0, math.sin(t), math.cos(t)])
            out.append((p, n))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--radius", type=float, default=1.2)
    ap.add_argument("--thickness", type=float, default=0.003)
    ap.add_argument("--width", type=float, default=0.6, help="arc length around the axis, m")
    ap.add_argument("--length", type=float, default=0.4, help="along the axis, m")
    ap.add_argument("--segments", type=int, default=48)
    ap.add_argument("--axial-segments", type=int, default=16)
    ap.add_argument("--rows", type=int, default=13, help="holes around the arc")
    ap.add_argument("--columns", type=int, default=8, help="holes along the axis (even: half each side of the clamp)")
    ap.add_argument("--clamp-gap", type=float, default=0.14, help="free strip for the clamp, m")
    ap.add_argument("--edge", type=float, default=0.03, help="least distance of a hole from the panel's edge, m")
    ap.add_argument("--place", type=float, nargs=3, default=[0.45, 0.0, -0.1], help="the panel's position (job pose xyz)")
    ap.add_argument("--out-dir", type=pathlib.Path, required=True)
    a = ap.parse_args()
    if a.columns % 2:
        raise SystemExit("--columns must be even")
    tris = shell_triangles(a.radius, a.thickness, a.width, a.length, a.segments, a.axial_segments)
    volume = check_outward(tris, a.radius, a.thickness, a.length)
    shell = a.length * 0.5 * (a.radius ** 2 - (a.radius - a.thickness) ** 2) * (a.width / a.radius)
    if not abs(volume - shell) < 0.01 * shell:  # the chords cut off a little of the true shell
        raise SystemExit("signed volume %g, expected about %g: not a closed, outward solid" % (volume, shell))
    a.out_dir.mkdir(parents=True, exist_ok=True)
    write_binary_stl(a.out_dir / "panel.stl", tris)
    rows = holes(a.radius, a.width, a.length, a.rows, a.columns, a.clamp_gap, a.edge, np.array(a.place))
    with open(a.out_dir / "holes.csv", "w") as f:
        f.write("# %d holes on the outer surface of panel.stl placed at %s, with outward normals\n" % (len(rows), a.place))
        f.write("x,y,z,nx,ny,nz\n")
        for p, n in rows:
            f.write("%.9f,%.9f,%.9f,%.12f,%.12f,%.12f\n" % (p[0], p[1], p[2], n[0], n[1], n[2]))
    print("wrote %s (%d triangles) and %s (%d holes)" % (a.out_dir / "panel.stl", len(tris), a.out_dir / "holes.csv", len(rows)))


if __name__ == "__main__":
    main()
