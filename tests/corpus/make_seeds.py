#!/usr/bin/python3
"""Writes the seed inputs of the fuzzers (scripts/fuzz_core.sh) and of the mutation corpus
(tests/corpus/mutate_corpus.py): small valid meshes in every loader format, a project painted from
one of them, the shipped calibration and a program planned from the project.

    tests/corpus/make_seeds.py OUT_DIR SUIBOKU_CLI

OUT_DIR/meshes/*   OUT_DIR/projects/*.suiboku   OUT_DIR/calibration.json   OUT_DIR/program.json
and, for the fuzzers, OUT_DIR/{mesh_loader,project,calibration,program,simplifier}/ seeds.
"""
import json
import math
import os
import shutil
import struct
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def torus(nu=16, nv=8, big=1.0, small=0.35):
    verts, faces = [], []
    for i in range(nu):
        for j in range(nv):
            a, b = 2 * math.pi * i / nu, 2 * math.pi * j / nv
            r = big + small * math.cos(b)
            verts.append((r * math.cos(a), small * math.sin(b), r * math.sin(a)))
    for i in range(nu):
        for j in range(nv):
            p, q = i * nv + j, ((i + 1) % nu) * nv + j
            p1, q1 = i * nv + (j + 1) % nv, ((i + 1) % nu) * nv + (j + 1) % nv
            faces += [(p, q, q1), (p, q1, p1)]
    return verts, faces


def files(verts, faces):
    def f(x):
        return "%.6g" % x
    v_lines = ["%s %s %s" % tuple(map(f, v)) for v in verts]
    out = {}
    out["torus.off"] = ("OFF\n%d %d 0\n" % (len(verts), len(faces)) + "\n".join(v_lines) + "\n" +
                        "".join("3 %d %d %d\n" % t for t in faces)).encode()
    out["torus.obj"] = ("".join("v %s\n" % l for l in v_lines) +
                        "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in faces)).encode()
    header = ("ply\nformat %s 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
              "property float z\nelement face %d\nproperty list uchar int vertex_indices\n"
              "end_header\n")
    out["torus.ply"] = ((header % ("ascii", len(verts), len(faces))) + "\n".join(v_lines) + "\n" +
                        "".join("3 %d %d %d\n" % t for t in faces)).encode()
    body = b"".join(struct.pack("<3f", *v) for v in verts) + \
        b"".join(struct.pack("<B3i", 3, *t) for t in faces)
    out["torus_binary.ply"] = (header % ("binary_little_endian", len(verts), len(faces))).encode() + body
    stl = b"\0" * 80 + struct.pack("<I", len(faces))
    for t in faces:
        stl += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *verts[k]) for k in t) + b"\0\0"
    out["torus.stl"] = stl
    return out


def write_small_seeds(out):
    """Seeds of a few kilobytes beside the full ones: the JSON fuzzers run with a small -max_len
    (scripts/fuzz_core.sh), so every field of the format must appear in a short input."""
    with open(os.path.join(out, "projects", "torus_0.suiboku")) as f:
        project = json.load(f)
    items = project["strokes"]["items"][:2]
    for item in items:
        item["points"] = item["points"][:6]
    project["strokes"]["items"] = items
    project["polylines"] = project["polylines"][:2]
    for line in project["polylines"]:
        line["points"] = line["points"][:6]
    with open(os.path.join(out, "project", "torus_small.suiboku"), "w") as f:
        json.dump(project, f, indent=1)
    with open(os.path.join(out, "program.json")) as f:
        program = json.load(f)
    program["motions"] = program["motions"][:30]
    with open(os.path.join(out, "program", "program_small.json"), "w") as f:
        json.dump(program, f, indent=1)


def main():
    out, cli = sys.argv[1], sys.argv[2]
    for d in ("meshes", "projects", "mesh_loader", "project", "calibration", "program", "simplifier"):
        os.makedirs(os.path.join(out, d), exist_ok=True)
    selector = {".ply": 0, ".off": 1, ".obj": 2, ".stl": 3}
    for name, data in files(*torus()).items():
        with open(os.path.join(out, "meshes", name), "wb") as f:
            f.write(data)
        with open(os.path.join(out, "mesh_loader", name), "wb") as f:
            f.write(bytes([selector[os.path.splitext(name)[1]]]) + data)
    cal = os.path.join(ROOT, "resources", "calibration.json")
    shutil.copy(cal, os.path.join(out, "calibration.json"))
    shutil.copy(cal, os.path.join(out, "calibration", "calibration.json"))
    for k, (az, el) in enumerate([(30, 20), (120, 40), (250, -10)]):
        project = os.path.join(out, "projects", "torus_%d.suiboku" % k)
        subprocess.run([cli, "paint", os.path.join(out, "meshes", "torus.off"), "--simplifier",
                        "none", "--pick", "all", "--size", "192", "--azimuth", str(az),
                        "--elevation", str(el), "-o", project], check=True,
                       stdout=subprocess.DEVNULL)
        shutil.copy(project, os.path.join(out, "project"))
    program = os.path.join(out, "program.json")
    subprocess.run([cli, "plan", os.path.join(out, "projects", "torus_0.suiboku"), "-o", program],
                   check=True, stdout=subprocess.DEVNULL)
    shutil.copy(program, os.path.join(out, "program"))
    write_small_seeds(out)
    for name in ("half_size", "two_channels"):
        shutil.copy(os.path.join(ROOT, "tests", "data", "onnx", name + ".onnx"),
                    os.path.join(out, "simplifier"))


if __name__ == "__main__":
    main()
