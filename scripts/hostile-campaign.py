#!/usr/bin/env python3
"""A hostile-input campaign against the hsig command: generated cases of every shape hsig must refuse cleanly.

Each case runs `hsig` once, in a scratch folder, under a time limit and an address-space cap, and is classified:
  crash      killed by a signal, an exit status outside 0-3, or sanitizer / std::terminate text
  hang       still running at the time limit
  bad-exit-0 exit 0 on input the case knows is invalid
  partial    a failed run (exit != 0) that left one of the outputs it named
  raw        a message in a library's words (std:: / boost:: / libpng function names, what():)
  unnamed    exit 2 whose message names neither the input file nor the option the case is about
  ok         everything else
Shapes: generator sizes; read errors (/proc/self/mem); coincident loops and curves; contradictory --target and
--block; Graphviz numerals; GraphML ids and parallel edges; truncated OctoMaps; time grids; scenario selections;
outputs to failing devices and empty names; oversized grids; /dev/zero as input; byte mutations of every example
file in data/formats and of the search data.

Usage: scripts/hostile-campaign.py [--hsig build/hsig] [--cases 2000] [--seed 1] [--timeout 20] [--cap-gib 4]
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


def write_files(folder, files):
    for name, data in files.items():
        path = os.path.join(folder, name)
        if isinstance(data, tuple) and data[0] == "symlink":
            os.symlink(data[1], path)
        else:
            with open(path, "wb") as f:
                f.write(data)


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
          (mutations, 800)]


def run_case(hsig, case, timeout, cap, keep=None):
    folder = tempfile.mkdtemp(prefix="hsig-campaign-")
    verdict = "ok"
    try:
        write_files(folder, case.files)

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
    a = ap.parse_args()
    rng = random.Random(a.seed)
    total_weight = sum(w for _, w in SHAPES)
    counts, failures = {}, []
    for i in range(a.cases):
        r = rng.uniform(0, total_weight)
        for shape, w in SHAPES:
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
