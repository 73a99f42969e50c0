#!/usr/bin/env python3
"""A hostile-input campaign against the hsig command: generated cases of every shape hsig must refuse cleanly.

Each case runs `hsig` once, in a scratch folder, under a time limit and an address-space cap, and is classified:
  crash      killed by a signal, an exit status outside 0-3, or sanitizer / std::terminate text
  hang       still running at the time limit
  bad-exit-0 exit 0 on input the case knows is invalid
  refused-valid  a failed run on input the case knows is valid (a mesh through a FIFO)
  partial    a failed run (exit != 0) that left one of the outputs it named
  raw        a message in a library's words (std:: / boost:: / libpng function names, what():)
  unnamed    exit 2 whose message names neither the input file nor the option the case is about
  ok         everything else
Shapes: generator sizes; read errors (/proc/self/mem); coincident loops and curves; contradictory --target and
--block; Graphviz numerals; GraphML ids and parallel edges; truncated OctoMaps; time grids; scenario selections;
outputs to failing devices and empty names; oversized grids; /dev/zero as input; large maps (PNGs up to 16384^2)
and GraphML roadmaps (up to 1.5 M nodes); meshes through FIFOs and side files that are FIFOs; byte mutations of
every example file in data/formats and of the search data.

Usage: scripts/hostile-campaign.py [--hsig build/hsig] [--cases 2000] [--seed 1] [--timeout 20] [--cap-gib 4]
       [--only SHAPE,...] [--keep DIR]
Prints one line per failing case and a summary; exits 1 when any case is not ok.
"""
import argparse
import math
import os
import random
import re
import resource
import shutil
import struct
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "data")
RAW = re.compile(r"std::|boost::|png_image_|what\(\)|_M_range_check|basic_string|terminate called")
CRASH = re.compile(r"AddressSanitizer|runtime error:|terminate called|Segmentation fault|core dumped")


class Case:
    def __init__(self, args, invalid, names, outputs=(), files=None):
        self.args = args          # the command line after `hsig`, a list
        self.invalid = invalid    # True: exit 0 would be wrong
        self.names = names        # words one of which an exit-2 message must contain (file basenames, options)
        self.outputs = outputs    # output paths that must not exist after a failed run
        self.files = files or {}  # name -> bytes, written into the scratch folder first


def feed_fifo(path, data, deadline):
    """Writes `data` into the FIFO at `path` once a reader opens it (gives up at `deadline`)."""
    import errno
    import time
    while time.time() < deadline:
        try:
            fd = os.open(path, os.O_WRONLY | os.O_NONBLOCK)
        except OSError as e:
            if e.errno != errno.ENXIO:
                return
            time.sleep(0.01)
            continue
        os.set_blocking(fd, True)
        try:
            os.write(fd, data)
        except OSError:
            pass
        os.close(fd)
        return


def write_files(folder, files, deadline=None):
    import threading
    import time
    writers = []
    for name, data in files.items():
        path = os.path.join(folder, name)
        if isinstance(data, tuple) and data[0] == "symlink":
            os.symlink(data[1], path)
        elif isinstance(data, tuple) and data[0] == "fifo":
            # ("fifo", bytes): fed once a reader opens it; ("fifo", None): nobody writes, opening it to read blocks.
            os.mkfifo(path)
            if data[1] is not None:
                t = threading.Thread(target=feed_fifo, args=(path, data[1], deadline or time.time() + 20), daemon=True)
                t.start()
                writers.append(t)
        else:
            with open(path, "wb") as f:
                f.write(data)
    return writers


# ---- shapes ------------------------------------------------------------------------------------------------------

def generator_sizes(rng):
    kind = rng.choice(["torus", "sphere", "paper5d-torus", "paper5d-sphere", "circle", "torus-knot"])
    n, m = rng.choice([3, 64, 2048, 4096, 65536, 4194304, 4194305]), rng.choice([3, 32, 1024, 4096, 4194304])
    surface = kind in ("torus", "sphere", "paper5d-torus", "paper5d-sphere")
    invalid = n > 4194304 or m > 4194304 or (surface and n * m > 4194304)
    if not invalid and (n * m > 1 << 20 if surface else n > 1 << 20):
        n, m = 64, 32  # valid but large runs are slow, not hostile
        invalid = False
    return Case(["generate", kind, "-n", str(n), "-m", str(m), "-o", "out.json"], invalid, ["-n", "-m"], ["out.json"])


def read_errors(rng):
    ext = rng.choice(["map", "scen", "obj", "ply", "json", "txt", "yaml", "graphml", "dot", "bcc", "pgm", "time.json"])
    name = "mem." + ext
    arena = os.path.join(DATA, "external", "movingai", "arena.map")
    hopf = os.path.join(DATA, "formats", "hopf.obj")
    if ext == "scen":
        args = ["plan", "--map", arena, "--scen", name]
    elif ext in ("obj", "ply", "json", "bcc"):
        args = ["signature", "--cycle", name]
    elif ext == "txt":
        args = ["signature", "--cycle", hopf, "--compare-with", name]
    elif ext in ("graphml", "dot"):
        args = ["plan", "--map", name, "--start", "0,0", "--goal", "1,1", "--skeleton", "x.json"]
    elif ext == "time.json":
        args = ["plan", "--map", name, "--start", "0,0", "--goal", "1,1"]
    else:
        args = ["plan", "--map", name, "--start", "1,1", "--goal", "2,2"]
    return Case(args, True, [name], files={name: ("symlink", "/proc/self/mem")})


def loop_json(loops):
    comps = []
    for k, pts in enumerate(loops):
        comps.append('{"name": "loop%d", "vertices": %s, "simplices": %s}' % (
            k, [list(p) for p in pts], [[i, (i + 1) % len(pts)] for i in range(len(pts))]))
    return ('{"dimension": 3, "components": [%s]}' % ", ".join(comps)).encode()


def coincident_loops(rng):
    n = rng.choice([4, 12, 24, 48])
    pts = [(math.cos(2 * math.pi * i / n), math.sin(2 * math.pi * i / n), 0.0) for i in range(n)]
    shift = rng.randrange(n)
    other = pts[shift:] + pts[:shift]
    if rng.random() < 0.5:
        other = other[::-1]
    method = rng.choice(["barnes-hut", "exact", "closed-form"])
    return Case(["signature", "--cycle", "twice.json", "--method", method], True, ["twice.json"],
                files={"twice.json": loop_json([pts, other])})


def bcc_file(curves, kind=b"C0"):
    total = sum(len(c[1]) for c in curves)
    out = b"BCC\x44" + kind + b"\x03\x01" + struct.pack("<QQ", len(curves), total) + b"\0" * 40
    for closed, pts in curves:
        out += struct.pack("<i", -len(pts) if closed else len(pts))
        for p in pts:
            out += struct.pack("<fff", *p)
    return out


def coincident_curves(rng):
    n = rng.choice([4, 8, 16])
    pts = [(math.cos(2 * math.pi * i / n), math.sin(2 * math.pi * i / n), 0.0) for i in range(n)]
    shift = rng.randrange(n)
    return Case(["signature", "--cycle", "twice.bcc"], True, ["twice.bcc"],
                files={"twice.bcc": bcc_file([(True, pts), (True, pts[shift:] + pts[:shift])])})


def target_block(rng):
    sigs = ["%d,%d" % (rng.randint(-2, 2), rng.randint(-2, 2)) for _ in range(rng.randint(1, 3))]
    block = sigs[:] if rng.random() < 0.7 else sigs[:1]
    invalid = set(block) >= set(sigs)
    return Case(["plan", "-k", str(len(sigs)), "--target", ";".join(sigs), "--block", ";".join(block),
                 "--json", "out.json", "--max-memory", "256"], invalid, ["--block"], ["out.json"] if invalid else [])


def graphviz_numerals(rng):
    text = open(os.path.join(DATA, "formats", "roadmap.dot")).read()
    value = rng.choice(["2.5e1", "1e999", "-1.797e308", "1E3", ".5e-2", "3e", "0x10", "1.2.3", "-.5", "7"])
    quoted = rng.random() < 0.3
    text = text.replace("x=-0.157221", "x=" + ('"%s"' % value if quoted else value), 1)
    numeral = re.fullmatch(r"-?(\.[0-9]+|[0-9]+(\.[0-9]*)?)", value) is not None
    invalid = not quoted and not numeral
    return Case(["plan", "--map", "e.dot", "--skeleton", os.path.join(DATA, "search", "roadmap_points.json"),
                 "--start", "0,6", "--goal", "12,6", "--json", "out.json"], invalid, ["e.dot"],
                ["out.json"] if invalid else [], files={"e.dot": text.encode()})


def graphml_defects(rng):
    text = open(os.path.join(DATA, "search", "roadmap.graphml")).read()
    ids = re.findall(r'<node id="(n\d+)"', text)
    edges = re.findall(r"<edge [^>]*/>", text)
    kind = rng.choice(["dup-node", "dup-edge", "reversed-edge"])
    if kind == "dup-node":
        a, b = rng.sample(ids, 2)
        text = text.replace('<node id="%s"' % b, '<node id="%s"' % a, 1)
    else:
        e = rng.choice(edges)
        if kind == "reversed-edge":
            s, t = re.search(r'source="(\w+)" target="(\w+)"', e).groups()
            e2 = e.replace('source="%s" target="%s"' % (s, t), 'source="%s" target="%s"' % (t, s))
        else:
            e2 = e
        text = text.replace(e, e + "\n" + e2.replace('id="', 'id="x'), 1)
    return Case(["plan", "--map", "g.graphml", "--skeleton", os.path.join(DATA, "search", "roadmap_points.json"),
                 "--start", "0,6", "--goal", "12,6", "--json", "out.json"], True, ["g.graphml"], ["out.json"],
                files={"g.graphml": text.encode()})


def truncated_octomap(rng, cache={}):
    if "ot" not in cache:
        maker = os.path.join(ROOT, "build", "tests", "make_octomap_example")
        folder = tempfile.mkdtemp()
        subprocess.run([maker, os.path.join(folder, "r.ot")], check=True, capture_output=True)
        cache["ot"] = open(os.path.join(folder, "r.ot"), "rb").read()
        cache["bt"] = open(os.path.join(DATA, "formats", "rings.bt"), "rb").read()
        shutil.rmtree(folder)
    ext = rng.choice(["ot", "bt"])
    full = cache[ext]
    head = full.find(b"\ndata\n") + 6
    n = rng.randrange(head + 1, len(full))
    return Case(["plan", "--map", "cut." + ext, "--start", "0.25,1.6,0.25", "--goal", "3.0,1.6,0.8", "--json",
                 "out.json"], True, ["cut." + ext], ["out.json"], files={"cut." + ext: full[:n]})


def time_grids(rng):
    nx, ny, t = rng.randint(2, 8), rng.randint(2, 8), rng.randint(2, 10)
    static = [[rng.randint(-1, nx), rng.randint(-1, ny)] for _ in range(rng.randint(0, 3))]
    outside = any(not (0 <= x < nx and 0 <= y < ny) for x, y in static)
    text = '{"space": [%d, %d], "steps": %d, "static": %s}' % (nx, ny, t, static)
    return Case(["plan", "--map", "t.time.json", "--start", "0,0", "--goal", "%d,%d" % (nx - 1, ny - 1), "--json",
                 "out.json"], outside, ["t.time.json", "--start", "--goal"], ["out.json"] if outside else [],
                files={"t.time.json": text.encode()})


def scenario_ranges(rng):
    arena = os.path.join(DATA, "external", "movingai", "arena.map")
    a, b = rng.choice(["", "0", "5", "100000"]), rng.choice(["", "1", "3", "10"])
    sel = "%s:%s:%s" % (a, b, rng.choice(["", "1", "7"]))
    lo = int(a) if a else 0
    hi = int(b) if b else 10 ** 9
    invalid = lo >= hi or lo >= 100
    return Case(["plan", "--map", arena, "--scen", arena + ".scen", "--scenarios", sel, "--json", "out.json"],
                invalid, ["--scenarios"], ["out.json"] if invalid else [])


def outputs(rng):
    names = ["--json", "--svg", "--polylines"]
    bad = rng.choice(names)
    target = rng.choice(["/dev/full", "''"])
    args = ["plan", "-k", "1"]
    outs = []
    for opt in names:
        if opt == bad:
            args += [opt, target]
        elif rng.random() < 0.7:
            path = "o" + opt.strip("-") + (".json" if opt == "--json" else ".svg" if opt == "--svg" else ".ply")
            args += [opt, path]
            outs.append(path)
    if target == "''":
        args = [a if a != "''" else "" for a in args]
    return Case(args, True, [bad, "/dev/full"], outs)


def oversized_grids(rng):
    dims = rng.randint(2, 8)
    shape = [rng.choice([2, 10, 64, 1000]) for _ in range(dims)]
    cells = 1
    for s in shape:
        cells *= s
    if cells > 1 << 30:
        shape = [2] * dims
        cells = 2 ** dims
    text = '{"shape": %s, "runs": [%d, 1, %d]}' % (shape, cells // 2, cells - cells // 2 - 1)
    start, goal = ",".join("0" * 1 for _ in shape), ",".join(str(s - 1) for s in shape)
    sub = 1
    for s in shape:
        sub *= 2 * s + 1
    case = Case(["plan", "--map", "g.json", "--start", start, "--goal", goal, "--json", "out.json"], False,
                ["g.json", "--max-skeleton-cells"], [])
    case.slow_ok = sub < 1 << 24  # small ones plan, larger ones must be refused within the limits
    return case


def dev_zero(rng):
    ext = rng.choice(["json", "map", "obj", "ply", "pgm", "graphml", "time.json"])
    name = "zero." + ext
    if ext in ("obj", "ply"):
        args = ["signature", "--cycle", name]
    elif ext == "graphml":
        args = ["plan", "--map", name, "--skeleton", "x.json", "--start", "0,0", "--goal", "1,1"]
    else:
        args = ["plan", "--map", name, "--start", "0,0", "--goal", "1,1"]
    return Case(args, True, [name], files={name: ("symlink", "/dev/zero")})


def png_bytes(width, height, rows):
    import zlib

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = zlib.compress(b"".join(b"\0" + r for r in rows), 6)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)) +
            chunk(b"IDAT", raw) + chunk(b"IEND", b""))


def large_maps(rng, cache={}):
    side = rng.choice([2048, 4096, 8192, 16384])
    if side not in cache:
        free = b"\xff" * side
        block = bytearray(free)
        a, b = side // 4, side // 4 + side // 64
        block[a:b] = b"\0" * (b - a)
        block[3 * a:3 * a + b - a] = b"\0" * (b - a)
        rows = [bytes(block) if (a <= y < b or 3 * a <= y < 3 * a + b - a) else free for y in range(side)]
        cache[side] = png_bytes(side, side, rows)
    g = "%d,%d" % (side - 1, side - 1)
    args = rng.choice([["plan", "--map", "big.png", "--start", "0,0", "--goal", g, "--json", "out.json"],
                       ["plan", "--map", "big.png", "--start", "0,0", "--goal", g, "-k", "3", "--heuristic", "octile",
                        "--json", "out.json"],
                       ["skeleton", "big.png", "--json", "out.json"]])
    case = Case(args, False, ["big.png", "--max-memory", "--max-skeleton-cells"], [], {"big.png": cache[side]})
    return case


def graphml_text(n, rng):
    side = max(2, int(math.sqrt(n)))
    out = ['<?xml version="1.0"?>\n<graphml><key id="x" for="node" attr.name="x"/><key id="y" for="node" '
           'attr.name="y"/>\n<graph edgedefault="undirected">\n']
    for j in range(side):
        out.append("".join('<node id="n%d"><data key="x">%d.25</data><data key="y">%d.5</data></node>\n' %
                           (j * side + i, i, j) for i in range(side)))
    for j in range(side):
        out.append("".join('<edge source="n%d" target="n%d"/>\n' % (j * side + i, j * side + i + 1)
                           for i in range(side - 1)))
    out.append("</graph></graphml>\n")
    return "".join(out).encode()


def large_graphml(rng, cache={}):
    n = rng.choice([10000, 200000, 1500000])
    if n not in cache:
        cache[n] = graphml_text(n, rng)
    data = cache[n]
    invalid = False
    if rng.random() < 0.3:  # a defect near the end of a large file
        cut = data.rfind(b"<edge ")
        data = data[:cut] + b'<edge source="n0" target="nowhere"/>' + data[cut:]
        invalid = True
    pts = b'{"dimension": 2, "components": [{"name": "p", "vertices": [[3.7, 3.1]], "simplices": [[0]]}]}'
    return Case(["plan", "--map", "r.graphml", "--skeleton", "p.json", "--start", "0.25,0.5", "--goal", "10.25,0.5",
                 "--json", "out.json"], invalid, ["r.graphml"], ["out.json"] if invalid else [],
                {"r.graphml": data, "p.json": pts})


def fifo_meshes(rng):
    name = rng.choice(["torus.off", "torus.obj", "torus.ply", "torus.stl", "torus.glb", "torus.gltf"])
    data = open(os.path.join(DATA, "formats", name), "rb").read()
    kind = rng.choice(["mesh", "mtllib", "buffer"])
    if kind == "mesh":
        stream = rng.choice([name, "stream"])  # a FIFO with its extension, or a nameless stream as <(...) gives
        case = Case(["skeleton", stream, "--json", "out.json"], False, [stream], [], {stream: ("fifo", data)})
        case.must_succeed = True  # the file's own mesh, only through a FIFO
        return case
    if kind == "mtllib":
        text = b"mtllib side.mtl\n" + open(os.path.join(DATA, "formats", "torus.obj"), "rb").read()
        return Case(["skeleton", "m.obj", "--json", "out.json"], True, ["side.mtl"], ["out.json"],
                    {"m.obj": text, "side.mtl": ("fifo", None)})
    text = open(os.path.join(DATA, "formats", "torus.gltf"), "rb").read()
    text = re.sub(rb'"uri": "data:[^"]*"', b'"uri": "buf.bin"', text)
    return Case(["skeleton", "side.gltf", "--json", "out.json"], True, ["buf.bin"], ["out.json"],
                {"side.gltf": text, "buf.bin": ("fifo", None)})


def mutations(rng, cache={}):
    if "files" not in cache:
        files = []
        for folder in ("formats", "search"):
            for f in sorted(os.listdir(os.path.join(DATA, folder))):
                p = os.path.join(DATA, folder, f)
                if os.path.isfile(p) and not f.endswith(".md"):
                    files.append(p)
        cache["files"] = files
    path = rng.choice(cache["files"])
    data = bytearray(open(path, "rb").read())
    for _ in range(rng.randint(1, 8)):
        op = rng.random()
        if not data:
            break
        i = rng.randrange(len(data))
        if op < 0.4:
            data[i] = rng.randrange(256)
        elif op < 0.6:
            del data[i:i + rng.randint(1, 64)]
        elif op < 0.8:
            data[i:i] = bytes(rng.choice([b"9", b"-", b"e", b"\0", b"\n", b"[", b"{", b"1e308", b"nan"]))
        else:
            data = data[:i]
    name = os.path.basename(path)
    ext = name.split(".", 1)[1] if "." in name else ""
    if ext in ("obj", "ply", "bcc") and "hopf" in name:
        args = ["signature", "--cycle", name]
    elif ext in ("off", "obj", "ply", "stl", "glb", "gltf"):
        args = ["skeleton", name]
    elif name.endswith("skeleton.json") or name.endswith("points.json"):
        return mutations(rng)
    elif ext in ("json", "time.json", "map", "pgm", "png", "bt", "graphml", "dot"):
        args = ["plan", "--map", name, "--start", "0,0", "--goal", "1,1"]
    else:
        return mutations(rng)
    case = Case(args + ["--json" if args[0] == "plan" else "-o", "out.json"], False, [name, "--start", "--goal"], [],
                {name: bytes(data)})
    return case


SHAPES = [(generator_sizes, 100), (read_errors, 150), (coincident_loops, 120), (coincident_curves, 60),
          (target_block, 100), (graphviz_numerals, 150), (graphml_defects, 120), (truncated_octomap, 150),
          (time_grids, 150), (scenario_ranges, 100), (outputs, 150), (oversized_grids, 100), (dev_zero, 80),
          (large_maps, 40), (large_graphml, 30), (fifo_meshes, 80), (mutations, 800)]


def run_case(hsig, case, timeout, cap, keep=None):
    folder = tempfile.mkdtemp(prefix="hsig-campaign-")
    verdict = "ok"
    try:
        import time
        write_files(folder, case.files, time.time() + timeout)

        def limits():
            resource.setrlimit(resource.RLIMIT_AS, (cap, cap))

        try:
            p = subprocess.run([hsig] + case.args, cwd=folder, capture_output=True, timeout=timeout,
                               preexec_fn=limits, stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired:
            return "hang", "", None
        err = p.stderr.decode(errors="replace")
        if p.returncode < 0 or p.returncode > 3 or CRASH.search(err):
            return "crash", err, p.returncode
        if p.returncode == 0 and case.invalid:
            return "bad-exit-0", err, 0
        if p.returncode != 0 and getattr(case, "must_succeed", False):
            return "refused-valid", err, p.returncode
        if p.returncode != 0:
            left = [o for o in case.outputs if o and os.path.exists(os.path.join(folder, o))]
            if left:
                return "partial", "left " + ", ".join(left) + ": " + err, p.returncode
        if RAW.search(err):
            return "raw", err, p.returncode
        if p.returncode == 2 and case.names and not any(n and n in err for n in case.names):
            return "unnamed", err, 2
        return "ok", err, p.returncode
    finally:
        if keep is not None:
            # The failing case's files and command, to replay it (kept by the caller only when it failed).
            with open(os.path.join(folder, "command.txt"), "w") as f:
                f.write("hsig " + " ".join(case.args) + "\n")
            keep.append(folder)
        else:
            shutil.rmtree(folder, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hsig", default=os.path.join(ROOT, "build", "hsig"))
    ap.add_argument("--cases", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=20)
    ap.add_argument("--cap-gib", type=float, default=4)
    ap.add_argument("--keep", help="copy each failing case's folder (its files and command.txt) into this folder")
    ap.add_argument("--only", help="comma-separated shape names (e.g. large_maps,fifo_meshes): run only these")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    shapes = SHAPES
    if a.only:
        wanted = set(a.only.split(","))
        unknown = wanted - {f.__name__ for f, _ in SHAPES}
        if unknown:
            ap.error("unknown shapes: " + ", ".join(sorted(unknown)))
        shapes = [(f, w) for f, w in SHAPES if f.__name__ in wanted]
    total_weight = sum(w for _, w in shapes)
    counts, failures = {}, []
    for i in range(a.cases):
        r = rng.uniform(0, total_weight)
        for shape, w in shapes:
            r -= w
            if r <= 0:
                break
        case = shape(rng)
        kept = [] if a.keep else None
        verdict, err, status = run_case(a.hsig, case, a.timeout, int(a.cap_gib * (1 << 30)), kept)
        for folder in kept or []:
            if verdict != "ok":
                os.makedirs(a.keep, exist_ok=True)
                shutil.copytree(folder, os.path.join(a.keep, "case%05d-%s" % (i, verdict)))
            shutil.rmtree(folder, ignore_errors=True)
        key = verdict if verdict != "ok" else "exit %s" % status
        counts.setdefault(shape.__name__, {}).setdefault(key, 0)
        counts[shape.__name__][key] += 1
        if verdict != "ok":
            failures.append((verdict, shape.__name__, case.args, err.strip().splitlines()[-1:] if err else []))
            print("%s %s: hsig %s :: %s" % (verdict, shape.__name__, " ".join(case.args),
                                            (err.strip().splitlines() or [""])[-1][:200]), flush=True)
    print("\n%d cases" % a.cases)
    for name, v in sorted(counts.items()):
        print("  %-20s %s" % (name, ", ".join("%s %d" % kv for kv in sorted(v.items()))))
    bad = len(failures)
    print("%d passed, %d failed" % (a.cases - bad, bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
