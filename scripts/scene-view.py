#!/usr/bin/env python3
"""An oblique view of an hsig scene (the ASCII PLY that `hsig plan --scene S.ply` writes) as an SVG picture.

The scene's faces (the obstacle voxels' surface) are drawn back to front with a little shading, then its edges
(the skeleton and the class paths, in their own colours) on top, so that a reader without MeshLab can see the
paths wind through the obstacles. Plain Python, no plotting library.

Usage: scripts/scene-view.py SCENE.ply OUT.svg [--azimuth DEG] [--elevation DEG] [--width PIXELS]
"""
import argparse
import math


def read_ply(path):
    with open(path) as f:
        counts, order = {}, []
        line = f.readline().strip()
        if line != "ply":
            raise SystemExit("%s: not a PLY file" % path)
        while True:
            line = f.readline()
            if not line:
                raise SystemExit("%s: no end_header" % path)
            words = line.split()
            if words[:1] == ["format"] and words[1] != "ascii":
                raise SystemExit("%s: only ASCII PLY scenes are drawn" % path)
            if words[:1] == ["element"]:
                counts[words[1]] = int(words[2])
                order.append(words[1])
            if words[:1] == ["end_header"]:
                break
        vertices, faces, edges = [], [], []
        for element in order:
            for _ in range(counts[element]):
                w = f.readline().split()
                if element == "vertex":
                    vertices.append(([float(x) for x in w[:3]], [int(c) for c in w[3:6]] if len(w) >= 6 else [150] * 3))
                elif element == "face":
                    faces.append([int(i) for i in w[1:1 + int(w[0])]])
                elif element == "edge":
                    edges.append((int(w[0]), int(w[1])))
    return vertices, faces, edges


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene")
    ap.add_argument("out")
    ap.add_argument("--azimuth", type=float, default=35)
    ap.add_argument("--elevation", type=float, default=28)
    ap.add_argument("--width", type=int, default=800)
    a = ap.parse_args()
    vertices, faces, edges = read_ply(a.scene)
    az, el = math.radians(a.azimuth), math.radians(a.elevation)

    def view(p):
        x, y, z = p
        # Turn about z by the azimuth, then tilt about the horizontal axis by the elevation: (right, up, depth).
        xr = x * math.cos(az) - y * math.sin(az)
        yr = x * math.sin(az) + y * math.cos(az)
        return xr, z * math.cos(el) - yr * math.sin(el), yr * math.cos(el) + z * math.sin(el)

    pts = [view(p) for p, _ in vertices]
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    scale = (a.width - 40) / max(x1 - x0, y1 - y0, 1e-12)
    height = int((y1 - y0) * scale) + 40

    def screen(p):
        return 20 + (p[0] - x0) * scale, 20 + (y1 - p[1]) * scale

    light = (0.3, 0.8, 0.5)
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d">' %
           (a.width, height, a.width, height), '<rect width="100%" height="100%" fill="white"/>']
    drawn = []
    for f in faces:
        q = [pts[i] for i in f]
        # The face's normal in view coordinates, for shading; its mean depth, for the order.
        ux, uy, uz = (q[1][k] - q[0][k] for k in range(3))
        vx, vy, vz = (q[2][k] - q[0][k] for k in range(3))
        n = (uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx)
        length = math.sqrt(sum(c * c for c in n)) or 1
        shade = abs(sum(n[k] * light[k] for k in range(3))) / length
        depth = sum(p[2] for p in q) / len(q)
        drawn.append((depth, f, shade))
    drawn.sort(key=lambda t: -t[0])
    for _, f, shade in drawn:
        r, g, b = vertices[f[0]][1]
        k = 0.45 + 0.55 * shade
        points = " ".join("%.1f,%.1f" % screen(pts[i]) for i in f)
        out.append('<polygon points="%s" fill="rgb(%d,%d,%d)" fill-opacity="0.55" stroke="none"/>' %
                   (points, r * k, g * k, b * k))
    for i, j in edges:
        (sx, sy), (tx, ty) = screen(pts[i]), screen(pts[j])
        r, g, b = vertices[i][1]
        out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="rgb(%d,%d,%d)" stroke-width="2.2"/>' %
                   (sx, sy, tx, ty, r, g, b))
    out.append("</svg>")
    with open(a.out, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
