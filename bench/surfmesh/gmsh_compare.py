#!/usr/bin/env python3
"""Compare hexloom's Pave scheme with Gmsh's quad meshing on the issue's test faces.

Usage: bench/surfmesh/gmsh_compare.py [path/to/surfmesh_quality_cases]
Runs our quality-case program (same faces and sizes as tests/surfmesh/geometry_test.cpp) and Gmsh
(Debian package `gmsh`, OpenCASCADE kernel, Frontal-Delaunay + Blossom full-quad recombination),
measures the quad scaled Jacobian of both against the analytic surface normal, and prints a Markdown table.
"""
import math
import os
import subprocess
import sys
import tempfile
import time

ALGORITHM = 6  # Frontal-Delaunay; algorithm 8 segfaults in the Debian gmsh 4.8.4 build

CASES = {
    # name: (geo body, size, predicate on node, normal function)
    "plate_3_holes": ("""Rectangle(1) = {-10,-10,0, 20,20};
Disk(2) = {-5,-5,0,2}; Disk(3) = {5,-4,0,2}; Disk(4) = {0,5,0,2};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2,3,4}; Delete; }""", 0.5,
                      lambda p: True, lambda p: (0.0, 0.0, 1.0)),
    "disk": ("Disk(1) = {0,0,0,5};", 0.4, lambda p: True, lambda p: (0.0, 0.0, 1.0)),
    "cylinder_side": ("Cylinder(1) = {0,0,-3, 0,0,6, 2};", 0.4,
                      lambda p: abs(math.hypot(p[0], p[1]) - 2) < 1e-6,
                      lambda p: (p[0] / math.hypot(p[0], p[1]), p[1] / math.hypot(p[0], p[1]), 0.0)),
    "hemisphere": ("Sphere(1) = {0,0,0,3, 0, Pi/2, 2*Pi};", 0.3,
                   lambda p: abs(math.sqrt(p[0]**2 + p[1]**2 + p[2]**2) - 3) < 1e-6 and p[2] > -1e-9,
                   lambda p: tuple(c / 3.0 for c in p)),
    "torus": ("Torus(1) = {0,0,0, 5, 1.5};", 0.5, lambda p: True,
              lambda p: torus_normal(p)),
}


def torus_normal(p):
    r = math.hypot(p[0], p[1])
    c = (5 * p[0] / r, 5 * p[1] / r, 0.0)
    d = (p[0] - c[0], p[1] - c[1], p[2])
    l = math.sqrt(sum(x * x for x in d))
    return tuple(x / l for x in d)


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def scaled_jacobian(q, n):
    m = 1.0
    for c in range(4):
        a = sub(q[(c + 1) % 4], q[c])
        b = sub(q[(c + 3) % 4], q[c])
        la, lb = math.sqrt(dot(a, a)), math.sqrt(dot(b, b))
        if la == 0 or lb == 0:
            return 0.0
        m = min(m, dot(cross(a, b), n) / (la * lb))
    return m


def read_msh22(path):
    nodes, quads, tris = {}, [], 0
    with open(path) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        if lines[i] == "$Nodes":
            n = int(lines[i + 1])
            for k in range(n):
                t = lines[i + 2 + k].split()
                nodes[int(t[0])] = tuple(float(x) for x in t[1:4])
            i += n + 2
        elif lines[i] == "$Elements":
            n = int(lines[i + 1])
            for k in range(n):
                t = [int(x) for x in lines[i + 2 + k].split()]
                if t[1] == 3:
                    quads.append(t[3 + t[2]:])
                elif t[1] == 2:
                    tris += 1
            i += n + 2
        else:
            i += 1
    return nodes, quads, tris


def gmsh_case(name, body, size, keep, normal, workdir):
    """Blossom full-quad recombination; where Gmsh refuses it (periodic faces), Blossom recombination
    followed by the all-quad subdivision at twice the size (the subdivision halves the edges)."""
    geo = os.path.join(workdir, name + ".geo")
    msh = os.path.join(workdir, name + ".msh")
    for recomb, subdiv, h in ((3, 0, size), (1, 1, 2 * size)):
        with open(geo, "w") as f:
            f.write('SetFactory("OpenCASCADE");\n' + body + "\n")
            f.write("Mesh.Algorithm = %d;\nMesh.RecombineAll = 1;\nMesh.RecombinationAlgorithm = %d;\n" % (ALGORITHM, recomb))
            f.write("Mesh.SubdivisionAlgorithm = %d;\n" % subdiv)
            f.write("Mesh.CharacteristicLengthMin = %g;\nMesh.CharacteristicLengthMax = %g;\n" % (h, h))
            f.write("Mesh.CharacteristicLengthFromCurvature = 0;\nMesh.CharacteristicLengthExtendFromBoundary = 1;\n")
        t0 = time.time()
        rc = subprocess.run(["gmsh", geo, "-2", "-format", "msh22", "-o", msh, "-v", "0"]).returncode
        sec = time.time() - t0
        if rc == 0:
            break
    mode = "full-quad" if recomb == 3 else "blossom+subdivision"
    nodes, quads, tris = read_msh22(msh)
    sel = [q for q in quads if all(keep(nodes[v]) for v in q)]
    sj = []
    for q in sel:
        pts = [nodes[v] for v in q]
        c = tuple(sum(p[k] for p in pts) / 4 for k in range(3))
        sj.append(scaled_jacobian(pts, normal(c)))
    if sum(sj) < 0:  # Gmsh orients the face its own way
        sj = [-s for s in sj]
    valence = {}
    for q in sel:
        for v in q:
            valence[v] = valence.get(v, 0) + 1
    return len(sel), min(sj), sum(sj) / len(sj), tris, sec, mode


def main():
    ours_exe = sys.argv[1] if len(sys.argv) > 1 else "build/surfmesh/bench/surfmesh/surfmesh_quality_cases"
    out = subprocess.run([ours_exe], check=True, capture_output=True, text=True).stdout.strip().split("\n")
    ours = {}
    for line in out[1:]:
        t = line.split(",")
        ours[t[0]] = (int(t[1]), float(t[2]), float(t[3]), int(t[4]), float(t[5]))
    ver = subprocess.run(["gmsh", "--version"], capture_output=True, text=True)
    print("Gmsh %s (Frontal-Delaunay (Mesh.Algorithm 6; 8, Frontal-Delaunay for quads, crashes in Debian 4.8.4) + Blossom full-quad recombination)\n" % (ver.stdout or ver.stderr).strip())
    print("| face | size | hexloom quads | hexloom min SJ | hexloom mean SJ | hexloom s | Gmsh quads | Gmsh min SJ | Gmsh mean SJ | Gmsh triangles left | Gmsh s (whole run) | Gmsh mode |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as wd:
        for name, (body, size, keep, normal) in CASES.items():
            g = gmsh_case(name, body, size, keep, normal, wd)
            o = ours[name]
            print("| %s | %g | %d | %.3f | %.3f | %.3f | %d | %.3f | %.3f | %d | %.2f | %s |" %
                  (name, size, o[0], o[1], o[2], o[4], g[0], g[1], g[2], g[3], g[4], g[5]))


if __name__ == "__main__":
    main()
