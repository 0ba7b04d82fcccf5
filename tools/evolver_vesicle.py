#!/usr/bin/env python3
"""The red blood cell side by side with Surface Evolver.

The same start (data/oblate-062.off unless --input), the same energy
(circle_willmore, W_bobenko = W / 2), the same constraints (a body of fixed
volume and a fixed total area quantity), the same iteration count: Evolver
runs conjugate gradient (`U`, then `g 1` steps), willmore runs `minimize
--keep_area --keep_volume`.  Prints one row a tool: W_bobenko, area,
volume, iterations and seconds (Evolver's own clock around its loop; ours
is the report's solve time).

    tools/evolver_vesicle.py [--input=F] [--iterations=300] [--revolution]

With --revolution (a start of revolution, such as
data/oblate-062-revolution.off) a third row runs `minimize
--symmetry=revolution --keep_area --keep_volume` on it.

Needs Debian's evolver-nox (tools/evolver_benchmark.sh installs it) and
build/willmore.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF", f"{path}: not an OFF file"
    n, m = int(words[1]), int(words[2])
    at = 4
    V = [tuple(map(float, words[at + 3 * i:at + 3 * i + 3])) for i in range(n)]
    at += 3 * n
    F = []
    for _ in range(m):
        assert words[at] == "3", f"{path}: not a triangle mesh"
        F.append(tuple(int(w) for w in words[at + 1:at + 4]))
        at += 4
    return V, F


def measures(V, F):
    area = volume = 0.0
    for a, b, c in F:
        p, q, r = V[a], V[b], V[c]
        u = [q[i] - p[i] for i in range(3)]
        w = [r[i] - p[i] for i in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
             u[0] * w[1] - u[1] * w[0]]
        area += 0.5 * sum(x * x for x in n) ** 0.5
        volume += (p[0] * (q[1] * r[2] - q[2] * r[1]) -
                   p[1] * (q[0] * r[2] - q[2] * r[0]) +
                   p[2] * (q[0] * r[1] - q[1] * r[0])) / 6
    return area, volume


def datafile(V, F, area):
    lines = ["// written by tools/evolver_vesicle.py",
             "quantity willmore energy method circle_willmore global",
             f"quantity area_held fixed = {area:.17g} method facet_area global",
             "", "vertices"]
    lines += [f"{i + 1} {x:.17g} {y:.17g} {z:.17g}"
              for i, (x, y, z) in enumerate(V)]
    edge_of, edges, faces = {}, ["", "edges"], ["", "faces"]
    for t, tri in enumerate(F):
        signed = []
        for c in range(3):
            a, b = tri[c], tri[(c + 1) % 3]
            key = (min(a, b), max(a, b))
            if key not in edge_of:
                edge_of[key] = len(edge_of) + 1
                edges.append(f"{edge_of[key]} {a + 1} {b + 1}")
                signed.append(edge_of[key])
            else:
                signed.append(-edge_of[key])
        faces.append(f"{t + 1} {signed[0]} {signed[1]} {signed[2]}")
    _, volume = measures(V, F)
    bodies = ["", "bodies",
              "1 " + " ".join(str(t + 1) for t in range(len(F))) +
              f" volume {volume:.17g}"]
    return "\n".join(lines + edges + faces + bodies +
                     ["", "read", "set facet tension 0", ""])


def run_evolver(V, F, iterations, evolver):
    area, _ = measures(V, F)
    with tempfile.TemporaryDirectory(prefix="willmore-evolver-") as folder:
        data = os.path.join(folder, "rbc.fe")
        commands = os.path.join(folder, "commands.txt")
        open(data, "w").write(datafile(V, F, area))
        open(commands, "w").write(
            "quiet on\nprintf \"START %.17g\\n\", willmore.value\nU\n"
            "t0 := clock\n"
            f"g {iterations}\n"
            "printf \"RESULT %.6f %.17g %.17g %.17g\\n\", clock - t0, "
            "willmore.value, total_area, body[1].volume\nq\n")
        out = subprocess.run([evolver, "-f", commands, data],
                             capture_output=True, text=True).stdout
    found = re.search(r"RESULT (\S+) (\S+) (\S+) (\S+)", out)
    if not found and "START (NaN)" in out:
        # circle_willmore divides by sin beta: on a start whose diamonds
        # are cocircular (a grid of revolution) it is NaN from the outset.
        print("Surface Evolver: circle_willmore is NaN at the start "
              "(cocircular diamonds); no Evolver row")
        return None
    if not found:
        sys.exit("evolver printed no result:\n" + out[-2000:])
    seconds, w, a, v = map(float, found.groups())
    return {"W_bobenko": w, "area": a, "volume": v, "seconds": seconds}


def run_willmore(path, iterations, extra=()):
    with tempfile.TemporaryDirectory(prefix="willmore-rbc-") as folder:
        report = os.path.join(folder, "report.json")
        subprocess.run([os.path.join(ROOT, "build", "willmore"), "minimize",
                        f"--input={path}", f"--output={folder}/rbc.off",
                        "--keep_area", "--keep_volume",
                        f"--max_iterations={iterations}",
                        f"--report={report}", *extra],
                       check=True, capture_output=True)
        r = json.load(open(report))
    c = r["constraints"]
    return {"W_bobenko": r["result_energy"]["W_bobenko"], "area": c["area"],
            "volume": c["volume"], "seconds": r["timings"]["total"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--input",
                        default=os.path.join(ROOT, "data", "oblate-062.off"))
    parser.add_argument("--iterations", type=int, default=300)
    parser.add_argument("--evolver", default="evolver-nox-d")
    parser.add_argument("--revolution", action="store_true")
    args = parser.parse_args()
    V, F = read_off(args.input)
    area, volume = measures(V, F)
    print(f"start: area {area:.10g}, volume {volume:.10g}")
    print("| tool | W_bobenko | area | volume | iterations | seconds |")
    print("|---|---|---|---|---|---|")
    rows = [("Surface Evolver (g, conjugate gradient)",
             run_evolver(V, F, args.iterations, args.evolver)),
            ("willmore minimize --keep_area --keep_volume",
             run_willmore(args.input, args.iterations))]
    if args.revolution:
        rows.append(("willmore minimize --symmetry=revolution --keep_area "
                     "--keep_volume",
                     run_willmore(args.input, args.iterations,
                                  ["--symmetry=revolution"])))
    for name, row in [(n, r) for n, r in rows if r is not None]:
        print(f"| {name} | {row['W_bobenko']:.6f} | {row['area']:.10g} | "
              f"{row['volume']:.10g} | {args.iterations} | "
              f"{row['seconds']:.3f} |")


if __name__ == "__main__":
    main()
