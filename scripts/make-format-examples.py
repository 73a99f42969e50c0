#!/usr/bin/env python3
"""Writes data/formats/: one small example of every input format hsig reads that data/ did not already hold, from
first principles (no hsig code), so that the tests can check the readers against known answers.

  torus.{obj,stl,ply,off,gltf,glb}  one closed torus (R = 2, r = 0.8, 16 x 8 quads split into triangles): genus 1
  hopf.obj, hopf.ply                 the Hopf link as two polygonal loops: linking number +-1
  roadmap.dot                        data/search/roadmap.graphml in Graphviz form (the same vertices and edges)
  rooms.png, rooms.pgm, rooms.map    one 24 x 12 map with two interior obstacles, as PNG, PGM and MovingAI

Run from the repository's root: python3 scripts/make-format-examples.py
"""
import base64
import json
import math
import os
import re
import struct
import zlib

OUT = "data/formats"


def torus(n=16, m=8, R=2.0, r=0.8):
    verts = []
    for i in range(n):
        u = 2 * math.pi * i / n
        for j in range(m):
            v = 2 * math.pi * j / m
            verts.append(((R + r * math.cos(v)) * math.cos(u), (R + r * math.cos(v)) * math.sin(u), r * math.sin(v)))
    tris = []
    for i in range(n):
        for j in range(m):
            a, b = i * m + j, ((i + 1) % n) * m + j
            c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            tris += [(a, b, c), (a, c, d)]  # outward normals
    return verts, tris


def write(name, data, mode="w"):
    with open(os.path.join(OUT, name), mode) as f:
        f.write(data)


def meshes():
    V, T = torus()
    write("torus.obj", "# torus, genus 1\n" + "".join("v %.6f %.6f %.6f\n" % p for p in V) +
          "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in T))
    write("torus.off", "OFF\n%d %d 0\n" % (len(V), len(T)) + "".join("%.6f %.6f %.6f\n" % p for p in V) +
          "".join("3 %d %d %d\n" % t for t in T))
    write("torus.ply", "ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
          "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (len(V), len(T)) +
          "".join("%.6f %.6f %.6f\n" % p for p in V) + "".join("3 %d %d %d\n" % t for t in T))
    stl = ["solid torus"]
    for a, b, c in T:
        pa, pb, pc = V[a], V[b], V[c]
        u = [pb[k] - pa[k] for k in range(3)]
        w = [pc[k] - pa[k] for k in range(3)]
        nrm = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        ln = math.sqrt(sum(x * x for x in nrm)) or 1
        stl.append("facet normal %.6f %.6f %.6f\n outer loop" % tuple(x / ln for x in nrm))
        for p in (pa, pb, pc):
            stl.append("  vertex %.6f %.6f %.6f" % p)
        stl.append(" endloop\nendfacet")
    stl.append("endsolid torus\n")
    write("torus.stl", "\n".join(stl))
    # glTF 2.0: one mesh, positions (float32) and indices (uint16) in one buffer.
    pos = b"".join(struct.pack("<3f", *p) for p in V)
    idx = b"".join(struct.pack("<3H", *t) for t in T)
    pad = (4 - len(idx) % 4) % 4
    buf = pos + idx + b"\0" * pad
    lo = [min(p[k] for p in V) for k in range(3)]
    hi = [max(p[k] for p in V) for k in range(3)]

    def gltf(uri):
        g = {
            "asset": {"version": "2.0", "generator": "hsig make-format-examples.py"},
            "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": "torus"}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
            "buffers": [{"byteLength": len(buf)}],
            "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
                            {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx), "target": 34963}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(V), "type": "VEC3", "min": lo, "max": hi},
                          {"bufferView": 1, "componentType": 5123, "count": 3 * len(T), "type": "SCALAR"}],
        }
        if uri:
            g["buffers"][0]["uri"] = uri
        return g

    write("torus.gltf", json.dumps(gltf("data:application/octet-stream;base64," + base64.b64encode(buf).decode()),
                                   indent=1) + "\n")
    js = json.dumps(gltf(None)).encode()
    js += b" " * ((4 - len(js) % 4) % 4)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(buf), 0x004E4942) + buf
    write("torus.glb", struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body, "wb")


def hopf(n=24):
    a = [(math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n), 0.0) for k in range(n)]
    b = [(1 + math.cos(2 * math.pi * k / n), 0.0, math.sin(2 * math.pi * k / n)) for k in range(n)]
    obj = "# the Hopf link: two loops, linking number +-1\n"
    for name, loop, base in (("A", a, 1), ("B", b, n + 1)):
        obj += "o %s\n" % name + "".join("v %.6f %.6f %.6f\n" % p for p in loop)
        obj += "l " + " ".join(str(base + k) for k in range(n)) + " %d\n" % base
    write("hopf.obj", obj)
    ply = ("ply\nformat ascii 1.0\ncomment the Hopf link\nelement vertex %d\nproperty float x\nproperty float y\n"
           "property float z\nelement edge %d\nproperty int vertex1\nproperty int vertex2\nend_header\n" % (2 * n, 2 * n))
    ply += "".join("%.6f %.6f %.6f\n" % p for p in a + b)
    ply += "".join("%d %d\n" % (base + k, base + (k + 1) % n) for base in (0, n) for k in range(n))
    write("hopf.ply", ply)


def roadmap():
    text = open("data/search/roadmap.graphml").read()
    nodes = re.findall(r'<node id="([^"]+)"><data key="x">([^<]+)</data><data key="y">([^<]+)</data></node>', text)
    edges = re.findall(r'<edge[^>]* source="([^"]+)" target="([^"]+)"', text)
    dot = "graph roadmap {\n" + "".join(" %s [x=%s, y=%s];\n" % n for n in nodes)
    dot += "".join(" %s -- %s;\n" % e for e in edges) + "}\n"
    write("roadmap.dot", dot)


def rooms():
    W, H = 24, 12
    occ = [[x in (0, W - 1) or y in (0, H - 1) or (5 <= x <= 8 and 3 <= y <= 7) or (14 <= x <= 17 and 4 <= y <= 9)
            for x in range(W)] for y in range(H)]
    write("rooms.map", "type octile\nheight %d\nwidth %d\nmap\n" % (H, W) +
          "".join("".join("@" if o else "." for o in row) + "\n" for row in occ))
    grey = [[0 if o else 255 for o in row] for row in occ]
    write("rooms.pgm", b"P5\n%d %d\n255\n" % (W, H) + bytes(v for row in grey for v in row), "wb")
    raw = b"".join(b"\0" + bytes(row) for row in grey)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")
    write("rooms.png", png, "wb")


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    meshes()
    hopf()
    roadmap()
    rooms()
