#!/usr/bin/env python3
"""Cuts holes with a known truth into a closed mesh, for tools/compare_fill_cgal.sh.

    tools/cut_holes.py INPUT OUTPUT.off [--holes=8] [--rings=2] [--seed=1]

Each hole removes the faces at the vertices within rings - 1 rings of a
random centre vertex (so a hole's border is about the centre's (rings)-ring),
the holes kept at least three rings apart so that every hole is a disc with a
simple border; a centre whose hole would touch itself at a vertex (two fans
of faces left there, which no manifold reader takes) is drawn again.  Vertices left without a face are dropped.  The input (OBJ or
OFF, triangles) is the truth the fills are measured against.
"""

import argparse
import random
import sys


def read_mesh(path):
    """Positions and faces (0-based) of an OFF or OBJ file."""
    with open(path) as f:
        text = f.read()
    if path.endswith(".off"):
        tokens = text.split()
        if not tokens or tokens[0] != "OFF":
            sys.exit(f"cut_holes: {path}: not an OFF file")
        nv, nf = int(tokens[1]), int(tokens[2])
        at = 4
        positions = [tuple(map(float, tokens[at + 3 * v:at + 3 * v + 3]))
                     for v in range(nv)]
        at += 3 * nv
        faces = []
        for _ in range(nf):
            k = int(tokens[at])
            faces.append([int(x) for x in tokens[at + 1:at + 1 + k]])
            at += 1 + k
        return positions, faces
    positions, faces = [], []
    for line in text.splitlines():
        words = line.split()
        if not words:
            continue
        if words[0] == "v":
            positions.append(tuple(map(float, words[1:4])))
        elif words[0] == "f":
            faces.append([int(w.split("/")[0]) - 1 for w in words[1:]])
    return positions, faces


def grow(region, neighbours, rings):
    for _ in range(rings):
        region = region | {w for v in region for w in neighbours[v]}
    return region


def pinches(region, faces, faces_at):
    """True when cutting the faces at `region` leaves a vertex whose kept
    faces form more than one fan (the hole touches itself there, and the
    mesh would not be a manifold)."""
    cut = {i for v in region for i in faces_at[v]}
    border = {a for i in cut for a in faces[i]} - set(region)
    for v in border:
        kept = [i for i in faces_at[v] if i not in cut]
        if not kept:
            continue
        # Fans: kept faces at v joined across their edges at v.
        seen, stack = {kept[0]}, [kept[0]]
        while stack:
            i = stack.pop()
            for j in kept:
                if j not in seen and len(set(faces[i]) & set(faces[j])) >= 2:
                    seen.add(j)
                    stack.append(j)
        if len(seen) < len(kept):
            return True
    return False


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--holes", type=int, default=8)
    parser.add_argument("--rings", type=int, default=2)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    positions, faces = read_mesh(args.input)
    neighbours = [set() for _ in positions]
    faces_at = [[] for _ in positions]
    for index, face in enumerate(faces):
        for a in face:
            faces_at[a].append(index)
            neighbours[a].update(b for b in face if b != a)
    rng = random.Random(args.seed)
    removed, taken = set(), set()
    holes = 0
    for _ in range(1000):
        if holes == args.holes:
            break
        centre = rng.randrange(len(positions))
        region = grow({centre}, neighbours, args.rings - 1)
        guard = grow(region, neighbours, 4)
        if guard & taken or pinches(region, faces, faces_at):
            continue
        taken |= guard
        for v in region:
            removed.update(faces_at[v])
        holes += 1
    if holes < args.holes:
        sys.exit(f"cut_holes: {args.input}: room for {holes} holes only")
    kept = [f for i, f in enumerate(faces) if i not in removed]
    used = sorted({v for f in kept for v in f})
    index = {v: i for i, v in enumerate(used)}
    with open(args.output, "w") as out:
        out.write(f"OFF\n{len(used)} {len(kept)} 0\n")
        for v in used:
            out.write("%.17g %.17g %.17g\n" % positions[v])
        for f in kept:
            out.write(f"{len(f)} " + " ".join(str(index[v]) for v in f) + "\n")
    print(f"{args.output}: {holes} holes, {len(removed)} faces removed")


if __name__ == "__main__":
    main()
