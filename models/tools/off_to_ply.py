#!/usr/bin/env python3
"""Convert an ASCII OFF mesh to a binary little-endian PLY triangle mesh.

Output layout (the same as models/teapot.ply):

    ply
    format binary_little_endian 1.0
    element vertex <V>
    property float x
    property float y
    property float z
    element face <F>
    property list uchar int vertex_indices
    end_header
    <V x 3 float32> <F x (uchar 3, 3 x int32)>

Vertices and faces keep the order of the OFF file.  Each coordinate is the
float32 nearest to the decimal number written in the OFF file (correctly
rounded, ties to even -- what strtof() gives), so a program that reads the
OFF file into floats sees exactly the same vertex values.  Faces with more
than 3 vertices are fan-triangulated (v0, vi, vi+1) in place.

OFF parsing: '#' starts a comment that runs to the end of the line; blank
lines are ignored; the header keyword must be exactly 'OFF' (the counts may
follow on the same line); the counts line holds V F [E]; every vertex line
holds exactly 3 numbers; every face line holds n >= 3 and n indices in
[0, V), optionally followed by up to 4 colour components (ignored, and
reported).  Anything else fails with a message naming the line.

Usage:
    off_to_ply.py INPUT.off OUTPUT.ply     convert, then re-read and verify
    off_to_ply.py --check FILE.ply [--against INPUT.off]
                                           validate a PLY (and compare it
                                           value for value with an OFF)

Standard library only.
"""

import argparse
import math
import os
import re
import struct
import sys
from collections import defaultdict
from fractions import Fraction

FLOAT_RE = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")
UINT_RE = re.compile(r"^\+?\d+$")

PLY_HEADER = ("ply\n"
              "format binary_little_endian 1.0\n"
              "element vertex {nv}\n"
              "property float x\n"
              "property float y\n"
              "property float z\n"
              "element face {nf}\n"
              "property list uchar int vertex_indices\n"
              "end_header\n")


class FormatError(Exception):
    pass


# ---------------------------------------------------------------------------
# decimal -> float32, correctly rounded
# ---------------------------------------------------------------------------

_ties_resolved = 0


def _f32_neighbour(b, away_from_zero):
    bits = struct.unpack("<I", b)[0]
    bits = bits + 1 if away_from_zero else bits - 1
    return struct.unpack("<f", struct.pack("<I", bits))[0]


def decimal_to_f32_bytes(text, where):
    """Pack the decimal string `text` as the nearest float32 (ties to even).

    float(text) is the correctly rounded double d; rounding d to float32 is
    correct unless d lands exactly on the midpoint between two float32s (a
    double-rounding hazard), in which case the exact decimal value decides."""
    global _ties_resolved
    if not FLOAT_RE.match(text):
        raise FormatError("%s: %r is not a decimal number" % (where, text))
    d = float(text)
    if not math.isfinite(d):
        raise FormatError("%s: %r is not finite" % (where, text))
    try:
        b = struct.pack("<f", d)
    except OverflowError:
        raise FormatError("%s: %r is out of float32 range" % (where, text))
    f = struct.unpack("<f", b)[0]
    if f == d:
        return b
    other = _f32_neighbour(b, abs(f) < abs(d))
    if d == (f + other) / 2.0:
        exact = Fraction(text)
        df = abs(exact - Fraction(f))
        do = abs(exact - Fraction(other))
        if do < df:
            _ties_resolved += 1
            return struct.pack("<f", other)
    return b


# ---------------------------------------------------------------------------
# OFF reader
# ---------------------------------------------------------------------------

def read_off(path):
    """Return (vertex_bytes list of 12-byte float32 triples, triangles,
    info dict)."""
    try:
        with open(path, "r", encoding="ascii") as fh:
            raw_lines = fh.read().split("\n")
    except UnicodeDecodeError:
        raise FormatError("%s: not an ASCII file" % path)

    lines = []   # (line number, tokens)
    for no, line in enumerate(raw_lines, 1):
        line = line.split("#", 1)[0].strip()
        if line:
            lines.append((no, line.split()))
    if not lines:
        raise FormatError("%s: empty file" % path)

    pos = 0
    no, toks = lines[pos]
    if toks[0] != "OFF":
        raise FormatError("%s:%d: header keyword must be 'OFF', got %r "
                          "(COFF/NOFF/binary OFF are not supported)" % (path, no, toks[0]))
    counts = toks[1:]
    pos += 1
    if not counts:
        if pos >= len(lines):
            raise FormatError("%s: missing counts line" % path)
        no, counts = lines[pos]
        pos += 1
    if len(counts) not in (2, 3) or not all(UINT_RE.match(t) for t in counts):
        raise FormatError("%s:%d: counts line must be 'V F [E]' (non-negative "
                          "integers), got %r" % (path, no, " ".join(counts)))
    nv, nf = int(counts[0]), int(counts[1])
    ne = int(counts[2]) if len(counts) == 3 else None

    if len(lines) - pos < nv + nf:
        raise FormatError("%s: header announces %d vertices and %d faces but only %d "
                          "non-empty lines follow" % (path, nv, nf, len(lines) - pos))
    verts = []
    for i in range(nv):
        no, toks = lines[pos]
        pos += 1
        if len(toks) != 3:
            raise FormatError("%s:%d: vertex %d must have exactly 3 coordinates, got %d"
                              % (path, no, i, len(toks)))
        where = "%s:%d" % (path, no)
        verts.append(b"".join(decimal_to_f32_bytes(t, where) for t in toks))

    tris = []
    polygon_faces = 0
    colour_faces = 0
    for i in range(nf):
        no, toks = lines[pos]
        pos += 1
        if not UINT_RE.match(toks[0]):
            raise FormatError("%s:%d: face %d: vertex count %r is not an integer"
                              % (path, no, i, toks[0]))
        n = int(toks[0])
        if n < 3:
            raise FormatError("%s:%d: face %d has %d vertices (need >= 3)" % (path, no, i, n))
        if len(toks) < n + 1:
            raise FormatError("%s:%d: face %d announces %d vertices but lists %d"
                              % (path, no, i, n, len(toks) - 1))
        extra = len(toks) - 1 - n
        if extra > 4:
            raise FormatError("%s:%d: face %d has %d trailing values after its %d indices"
                              % (path, no, i, extra, n))
        if extra:
            colour_faces += 1
        idx = []
        for t in toks[1:n + 1]:
            if not UINT_RE.match(t):
                raise FormatError("%s:%d: face %d: index %r is not a non-negative integer"
                                  % (path, no, i, t))
            k = int(t)
            if k >= nv:
                raise FormatError("%s:%d: face %d: index %d out of range [0, %d)"
                                  % (path, no, i, k, nv))
            idx.append(k)
        if n > 3:
            polygon_faces += 1
        for j in range(1, n - 1):
            tris.append((idx[0], idx[j], idx[j + 1]))
    if pos != len(lines):
        no, _ = lines[pos]
        raise FormatError("%s:%d: unexpected content after the last face (%d extra "
                          "non-empty lines)" % (path, no, len(lines) - pos))
    info = {"vertices": nv, "faces": nf, "edges_field": ne, "triangles": len(tris),
            "polygons_split": polygon_faces, "faces_with_colour": colour_faces}
    return verts, tris, info


# ---------------------------------------------------------------------------
# PLY writer / reader
# ---------------------------------------------------------------------------

def write_ply(path, verts, tris):
    for t in tris:
        if any(not (0 <= k < len(verts)) or k > 0x7FFFFFFF for k in t):
            raise FormatError("face index out of range while writing")
    with open(path, "wb") as fh:
        fh.write(PLY_HEADER.format(nv=len(verts), nf=len(tris)).encode("ascii"))
        fh.write(b"".join(verts))
        fh.write(b"".join(struct.pack("<B3i", 3, a, b, c) for a, b, c in tris))


def read_ply(path):
    """Strict reader for exactly the layout written above.  Returns
    (vertex_bytes list, triangles)."""
    with open(path, "rb") as fh:
        data = fh.read()
    marker = b"end_header\n"
    end = data.find(marker)
    if not data.startswith(b"ply\n") or end < 0:
        raise FormatError("%s: not a PLY file (missing 'ply' / 'end_header')" % path)
    end += len(marker)
    header = data[:end].decode("ascii", "replace")
    m = re.fullmatch(PLY_HEADER.replace("{nv}", r"(\d+)").replace("{nf}", r"(\d+)"), header)
    if not m:
        raise FormatError("%s: header differs from the expected layout:\n%s" % (path, header))
    nv, nf = int(m.group(1)), int(m.group(2))
    expect = end + 12 * nv + 13 * nf
    if len(data) != expect:
        raise FormatError("%s: size %d bytes, expected %d for %d vertices and %d faces"
                          % (path, len(data), expect, nv, nf))
    verts = [data[end + 12 * i:end + 12 * i + 12] for i in range(nv)]
    for i, v in enumerate(verts):
        if not all(math.isfinite(c) for c in struct.unpack("<3f", v)):
            raise FormatError("%s: vertex %d is not finite" % (path, i))
    tris = []
    off = end + 12 * nv
    for i in range(nf):
        n, a, b, c = struct.unpack_from("<B3i", data, off + 13 * i)
        if n != 3:
            raise FormatError("%s: face %d has %d vertices (expected 3)" % (path, i, n))
        if not (0 <= a < nv and 0 <= b < nv and 0 <= c < nv):
            raise FormatError("%s: face %d index out of range" % (path, i))
        tris.append((a, b, c))
    return verts, tris


# ---------------------------------------------------------------------------
# statistics
# ---------------------------------------------------------------------------

def mesh_stats(verts, tris):
    directed = defaultdict(int)
    degenerate = 0
    for a, b, c in tris:
        if a == b or b == c or a == c:
            degenerate += 1
        directed[(a, b)] += 1
        directed[(b, c)] += 1
        directed[(c, a)] += 1
    und = defaultdict(lambda: [0, 0])
    for (a, b), n in directed.items():
        if a == b:
            continue
        if a < b:
            und[(a, b)][0] += n
        else:
            und[(b, a)][1] += n
    boundary = inconsistent = nonmanifold = 0
    for fw, bw in und.values():
        tot = fw + bw
        if tot == 1:
            boundary += 1
        elif tot == 2:
            if fw != 1:
                inconsistent += 1
        else:
            nonmanifold += 1
    keys = {tuple(sorted(t)) for t in tris}
    used = {k for t in tris for k in t}
    pts = [struct.unpack("<3f", v) for v in verts]
    lo = [min(p[k] for p in pts) for k in range(3)] if pts else [0, 0, 0]
    hi = [max(p[k] for p in pts) for k in range(3)] if pts else [0, 0, 0]
    return {"vertices": len(verts), "faces": len(tris), "edges": len(und),
            "boundary_edges": boundary, "inconsistent_edges": inconsistent,
            "nonmanifold_edges": nonmanifold, "degenerate_faces": degenerate,
            "duplicate_faces": len(tris) - len(keys),
            "unreferenced_vertices": len(verts) - len(used),
            "duplicate_positions": len(verts) - len(set(verts)),
            "bbox_min": lo, "bbox_max": hi}


def print_stats(label, s):
    print("%s: %d vertices, %d faces, %d edges, %d boundary edges" %
          (label, s["vertices"], s["faces"], s["edges"], s["boundary_edges"]))
    print("  inconsistently oriented edges %d, non-manifold edges %d, degenerate faces %d, "
          "duplicate faces %d, unreferenced vertices %d, duplicate positions %d"
          % (s["inconsistent_edges"], s["nonmanifold_edges"], s["degenerate_faces"],
             s["duplicate_faces"], s["unreferenced_vertices"], s["duplicate_positions"]))
    print("  bounding box min (%.9g, %.9g, %.9g) max (%.9g, %.9g, %.9g)"
          % (tuple(s["bbox_min"]) + tuple(s["bbox_max"])))


def check(ply_path, off_path=None):
    verts, tris = read_ply(ply_path)
    print_stats(ply_path, mesh_stats(verts, tris))
    for i in sorted({0, 1, len(verts) // 2, len(verts) - 1}):
        if 0 <= i < len(verts):
            print("  vertex %d: %r" % (i, struct.unpack("<3f", verts[i])))
    if off_path:
        over, otris, _ = read_off(off_path)
        if len(over) != len(verts) or len(otris) != len(tris):
            raise FormatError("count mismatch: PLY %d/%d, OFF %d/%d (vertices/triangles)"
                              % (len(verts), len(tris), len(over), len(otris)))
        for i, (a, b) in enumerate(zip(verts, over)):
            if a != b:
                raise FormatError("vertex %d differs: PLY %r, OFF %r" %
                                  (i, struct.unpack("<3f", a), struct.unpack("<3f", b)))
        for i, (a, b) in enumerate(zip(tris, otris)):
            if a != b:
                raise FormatError("face %d differs: PLY %r, OFF %r" % (i, a, b))
        print("  matches %s: all %d vertices bit-identical, all %d faces identical"
              % (off_path, len(verts), len(tris)))


def main():
    ap = argparse.ArgumentParser(description="ASCII OFF -> binary little-endian PLY")
    ap.add_argument("input", nargs="?", help="input .off")
    ap.add_argument("output", nargs="?", help="output .ply")
    ap.add_argument("--check", metavar="FILE", help="validate a PLY written by this tool")
    ap.add_argument("--against", metavar="OFF", help="with --check: compare with this OFF")
    args = ap.parse_args()
    try:
        if args.check:
            if args.input or args.output:
                ap.error("--check takes no positional arguments")
            check(args.check, args.against)
            return
        if not (args.input and args.output):
            ap.error("need INPUT.off OUTPUT.ply (or --check FILE)")
        verts, tris, info = read_off(args.input)
        print("%s: OFF header V=%d F=%d E=%s; %d triangles (%d polygons fan-split), "
              "%d faces had colour values (ignored); %d float32 double-rounding ties resolved"
              % (args.input, info["vertices"], info["faces"], info["edges_field"],
                 info["triangles"], info["polygons_split"], info["faces_with_colour"],
                 _ties_resolved))
        tmp = args.output + ".tmp"
        write_ply(tmp, verts, tris)
        os.replace(tmp, args.output)
        print("wrote %s (%d bytes)" % (args.output, os.path.getsize(args.output)))
        check(args.output, args.input)
    except (FormatError, OSError) as e:
        sys.exit("error: %s" % e)


if __name__ == "__main__":
    main()
