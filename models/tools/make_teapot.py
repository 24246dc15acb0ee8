#!/usr/bin/env python3
"""Tessellate the Utah teapot (Martin Newell, 1975) into a triangle mesh.

The control data below is Newell's published teapot data set as it is
usually distributed: 32 bicubic Bezier patches (rim, body, handle, spout,
lid, bottom) over 306 control points, with 1-based point indices, Z up.
(Points 205, 206, 216 and 223 are part of the published table but are not
referenced by any patch.)

Pipeline:
  1. evaluate every patch on an (N+1) x (N+1) grid of (u, v) parameters
     (N = --resolution, the number of segments per patch side),
  2. split each grid cell into two triangles,
  3. weld coincident points across patch seams (quantised-position hash,
     tolerance --weld-tol times the bounding-box diagonal),
  4. drop degenerate triangles (repeated vertex after welding, e.g. at the
     lid knob top and the bottom centre where a whole patch row collapses
     to one point; also any with zero area),
  5. make the orientation consistent patch by patch (two patches sharing an
     edge must traverse it in opposite directions) and choose the global
     sign that gives a positive signed volume, i.e. outward normals,
  6. map Newell's Z-up frame to Y-up: (x, y, z) -> (x, z, -y) (a proper
     rotation, so orientation is preserved),
  7. write a binary little-endian PLY (float x y z; list uchar int
     vertex_indices).

Standard library only.  Usage:
  python3 models/tools/make_teapot.py [--resolution N] [-o models/teapot.ply]
"""

import argparse
import math
import os
import struct
import sys
from collections import defaultdict

# ---------------------------------------------------------------------------
# Newell's teapot data (Z up).  PATCHES: 16 one-based indices into VERTICES,
# row-major: row i (i = 0..3) holds control points P[i][0..3].
# ---------------------------------------------------------------------------

PATCHES = [
    # rim
    ("rim", [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]),
    ("rim", [4, 17, 18, 19, 8, 20, 21, 22, 12, 23, 24, 25, 16, 26, 27, 28]),
    ("rim", [19, 29, 30, 31, 22, 32, 33, 34, 25, 35, 36, 37, 28, 38, 39, 40]),
    ("rim", [31, 41, 42, 1, 34, 43, 44, 5, 37, 45, 46, 9, 40, 47, 48, 13]),
    # body (upper)
    ("body", [13, 14, 15, 16, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60]),
    ("body", [16, 26, 27, 28, 52, 61, 62, 63, 56, 64, 65, 66, 60, 67, 68, 69]),
    ("body", [28, 38, 39, 40, 63, 70, 71, 72, 66, 73, 74, 75, 69, 76, 77, 78]),
    ("body", [40, 47, 48, 13, 72, 79, 80, 49, 75, 81, 82, 53, 78, 83, 84, 57]),
    # body (lower)
    ("body", [57, 58, 59, 60, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96]),
    ("body", [60, 67, 68, 69, 88, 97, 98, 99, 92, 100, 101, 102, 96, 103, 104, 105]),
    ("body", [69, 76, 77, 78, 99, 106, 107, 108, 102, 109, 110, 111, 105, 112, 113, 114]),
    ("body", [78, 83, 84, 57, 108, 115, 116, 85, 111, 117, 118, 89, 114, 119, 120, 93]),
    # handle
    ("handle", [121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136]),
    ("handle", [124, 137, 138, 121, 128, 139, 140, 125, 132, 141, 142, 129, 136, 143, 144, 133]),
    ("handle", [133, 134, 135, 136, 145, 146, 147, 148, 149, 150, 151, 152, 69, 153, 154, 155]),
    ("handle", [136, 143, 144, 133, 148, 156, 157, 145, 152, 158, 159, 149, 155, 160, 161, 69]),
    # spout
    ("spout", [162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176, 177]),
    ("spout", [165, 178, 179, 162, 169, 180, 181, 166, 173, 182, 183, 170, 177, 184, 185, 174]),
    ("spout", [174, 175, 176, 177, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196, 197]),
    ("spout", [177, 184, 185, 174, 189, 198, 199, 186, 193, 200, 201, 190, 197, 202, 203, 194]),
    # lid (knob)
    ("lid", [204, 204, 204, 204, 207, 208, 209, 210, 211, 211, 211, 211, 212, 213, 214, 215]),
    ("lid", [204, 204, 204, 204, 210, 217, 218, 219, 211, 211, 211, 211, 215, 220, 221, 222]),
    ("lid", [204, 204, 204, 204, 219, 224, 225, 226, 211, 211, 211, 211, 222, 227, 228, 229]),
    ("lid", [204, 204, 204, 204, 226, 230, 231, 207, 211, 211, 211, 211, 229, 232, 233, 212]),
    # lid (outer)
    ("lid", [212, 213, 214, 215, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245]),
    ("lid", [215, 220, 221, 222, 237, 246, 247, 248, 241, 249, 250, 251, 245, 252, 253, 254]),
    ("lid", [222, 227, 228, 229, 248, 255, 256, 257, 251, 258, 259, 260, 254, 261, 262, 263]),
    ("lid", [229, 232, 233, 212, 257, 264, 265, 234, 260, 266, 267, 238, 263, 268, 269, 242]),
    # bottom
    ("bottom", [270, 270, 270, 270, 279, 280, 281, 282, 275, 276, 277, 278, 271, 272, 273, 274]),
    ("bottom", [270, 270, 270, 270, 282, 289, 290, 291, 278, 286, 287, 288, 274, 283, 284, 285]),
    ("bottom", [270, 270, 270, 270, 291, 298, 299, 300, 288, 295, 296, 297, 285, 292, 293, 294]),
    ("bottom", [270, 270, 270, 270, 300, 305, 306, 279, 297, 303, 304, 275, 294, 301, 302, 271]),
]

VERTICES = [
    # 1 - 48: rim
    (1.4, 0.0, 2.4), (1.4, -0.784, 2.4), (0.784, -1.4, 2.4), (0.0, -1.4, 2.4),
    (1.3375, 0.0, 2.53125), (1.3375, -0.749, 2.53125), (0.749, -1.3375, 2.53125), (0.0, -1.3375, 2.53125),
    (1.4375, 0.0, 2.53125), (1.4375, -0.805, 2.53125), (0.805, -1.4375, 2.53125), (0.0, -1.4375, 2.53125),
    (1.5, 0.0, 2.4), (1.5, -0.84, 2.4), (0.84, -1.5, 2.4), (0.0, -1.5, 2.4),
    (-0.784, -1.4, 2.4), (-1.4, -0.784, 2.4), (-1.4, 0.0, 2.4),
    (-0.749, -1.3375, 2.53125), (-1.3375, -0.749, 2.53125), (-1.3375, 0.0, 2.53125),
    (-0.805, -1.4375, 2.53125), (-1.4375, -0.805, 2.53125), (-1.4375, 0.0, 2.53125),
    (-0.84, -1.5, 2.4), (-1.5, -0.84, 2.4), (-1.5, 0.0, 2.4),
    (-1.4, 0.784, 2.4), (-0.784, 1.4, 2.4), (0.0, 1.4, 2.4),
    (-1.3375, 0.749, 2.53125), (-0.749, 1.3375, 2.53125), (0.0, 1.3375, 2.53125),
    (-1.4375, 0.805, 2.53125), (-0.805, 1.4375, 2.53125), (0.0, 1.4375, 2.53125),
    (-1.5, 0.84, 2.4), (-0.84, 1.5, 2.4), (0.0, 1.5, 2.4),
    (0.784, 1.4, 2.4), (1.4, 0.784, 2.4),
    (0.749, 1.3375, 2.53125), (1.3375, 0.749, 2.53125),
    (0.805, 1.4375, 2.53125), (1.4375, 0.805, 2.53125),
    (0.84, 1.5, 2.4), (1.5, 0.84, 2.4),
    # 49 - 120: body
    (1.75, 0.0, 1.875), (1.75, -0.98, 1.875), (0.98, -1.75, 1.875), (0.0, -1.75, 1.875),
    (2.0, 0.0, 1.35), (2.0, -1.12, 1.35), (1.12, -2.0, 1.35), (0.0, -2.0, 1.35),
    (2.0, 0.0, 0.9), (2.0, -1.12, 0.9), (1.12, -2.0, 0.9), (0.0, -2.0, 0.9),
    (-0.98, -1.75, 1.875), (-1.75, -0.98, 1.875), (-1.75, 0.0, 1.875),
    (-1.12, -2.0, 1.35), (-2.0, -1.12, 1.35), (-2.0, 0.0, 1.35),
    (-1.12, -2.0, 0.9), (-2.0, -1.12, 0.9), (-2.0, 0.0, 0.9),
    (-1.75, 0.98, 1.875), (-0.98, 1.75, 1.875), (0.0, 1.75, 1.875),
    (-2.0, 1.12, 1.35), (-1.12, 2.0, 1.35), (0.0, 2.0, 1.35),
    (-2.0, 1.12, 0.9), (-1.12, 2.0, 0.9), (0.0, 2.0, 0.9),
    (0.98, 1.75, 1.875), (1.75, 0.98, 1.875),
    (1.12, 2.0, 1.35), (2.0, 1.12, 1.35),
    (1.12, 2.0, 0.9), (2.0, 1.12, 0.9),
    (2.0, 0.0, 0.45), (2.0, -1.12, 0.45), (1.12, -2.0, 0.45), (0.0, -2.0, 0.45),
    (1.5, 0.0, 0.225), (1.5, -0.84, 0.225), (0.84, -1.5, 0.225), (0.0, -1.5, 0.225),
    (1.5, 0.0, 0.15), (1.5, -0.84, 0.15), (0.84, -1.5, 0.15), (0.0, -1.5, 0.15),
    (-1.12, -2.0, 0.45), (-2.0, -1.12, 0.45), (-2.0, 0.0, 0.45),
    (-0.84, -1.5, 0.225), (-1.5, -0.84, 0.225), (-1.5, 0.0, 0.225),
    (-0.84, -1.5, 0.15), (-1.5, -0.84, 0.15), (-1.5, 0.0, 0.15),
    (-2.0, 1.12, 0.45), (-1.12, 2.0, 0.45), (0.0, 2.0, 0.45),
    (-1.5, 0.84, 0.225), (-0.84, 1.5, 0.225), (0.0, 1.5, 0.225),
    (-1.5, 0.84, 0.15), (-0.84, 1.5, 0.15), (0.0, 1.5, 0.15),
    (1.12, 2.0, 0.45), (2.0, 1.12, 0.45),
    (0.84, 1.5, 0.225), (1.5, 0.84, 0.225),
    (0.84, 1.5, 0.15), (1.5, 0.84, 0.15),
    # 121 - 161: handle
    (-1.6, 0.0, 2.025), (-1.6, -0.3, 2.025), (-1.5, -0.3, 2.25), (-1.5, 0.0, 2.25),
    (-2.3, 0.0, 2.025), (-2.3, -0.3, 2.025), (-2.5, -0.3, 2.25), (-2.5, 0.0, 2.25),
    (-2.7, 0.0, 2.025), (-2.7, -0.3, 2.025), (-3.0, -0.3, 2.25), (-3.0, 0.0, 2.25),
    (-2.7, 0.0, 1.8), (-2.7, -0.3, 1.8), (-3.0, -0.3, 1.8), (-3.0, 0.0, 1.8),
    (-1.5, 0.3, 2.25), (-1.6, 0.3, 2.025),
    (-2.5, 0.3, 2.25), (-2.3, 0.3, 2.025),
    (-3.0, 0.3, 2.25), (-2.7, 0.3, 2.025),
    (-3.0, 0.3, 1.8), (-2.7, 0.3, 1.8),
    (-2.7, 0.0, 1.575), (-2.7, -0.3, 1.575), (-3.0, -0.3, 1.35), (-3.0, 0.0, 1.35),
    (-2.5, 0.0, 1.125), (-2.5, -0.3, 1.125), (-2.65, -0.3, 0.9375), (-2.65, 0.0, 0.9375),
    (-2.0, -0.3, 0.9), (-1.9, -0.3, 0.6), (-1.9, 0.0, 0.6),
    (-3.0, 0.3, 1.35), (-2.7, 0.3, 1.575),
    (-2.65, 0.3, 0.9375), (-2.5, 0.3, 1.125),
    (-1.9, 0.3, 0.6), (-2.0, 0.3, 0.9),
    # 162 - 203: spout
    (1.7, 0.0, 1.425), (1.7, -0.66, 1.425), (1.7, -0.66, 0.6), (1.7, 0.0, 0.6),
    (2.6, 0.0, 1.425), (2.6, -0.66, 1.425), (3.1, -0.66, 0.825), (3.1, 0.0, 0.825),
    (2.3, 0.0, 2.1), (2.3, -0.25, 2.1), (2.4, -0.25, 2.025), (2.4, 0.0, 2.025),
    (2.7, 0.0, 2.4), (2.7, -0.25, 2.4), (3.3, -0.25, 2.4), (3.3, 0.0, 2.4),
    (1.7, 0.66, 0.6), (1.7, 0.66, 1.425),
    (3.1, 0.66, 0.825), (2.6, 0.66, 1.425),
    (2.4, 0.25, 2.025), (2.3, 0.25, 2.1),
    (3.3, 0.25, 2.4), (2.7, 0.25, 2.4),
    (2.8, 0.0, 2.475), (2.8, -0.25, 2.475), (3.525, -0.25, 2.49375), (3.525, 0.0, 2.49375),
    (2.9, 0.0, 2.475), (2.9, -0.15, 2.475), (3.45, -0.15, 2.5125), (3.45, 0.0, 2.5125),
    (2.8, 0.0, 2.4), (2.8, -0.15, 2.4), (3.2, -0.15, 2.4), (3.2, 0.0, 2.4),
    (3.525, 0.25, 2.49375), (2.8, 0.25, 2.475),
    (3.45, 0.15, 2.5125), (2.9, 0.15, 2.475),
    (3.2, 0.15, 2.4), (2.8, 0.15, 2.4),
    # 204 - 269: lid
    (0.0, 0.0, 3.15), (0.0, -0.002, 3.15), (0.002, 0.0, 3.15),
    (0.8, 0.0, 3.15), (0.8, -0.45, 3.15), (0.45, -0.8, 3.15), (0.0, -0.8, 3.15),
    (0.0, 0.0, 2.85),
    (0.2, 0.0, 2.7), (0.2, -0.112, 2.7), (0.112, -0.2, 2.7), (0.0, -0.2, 2.7),
    (-0.002, 0.0, 3.15),
    (-0.45, -0.8, 3.15), (-0.8, -0.45, 3.15), (-0.8, 0.0, 3.15),
    (-0.112, -0.2, 2.7), (-0.2, -0.112, 2.7), (-0.2, 0.0, 2.7),
    (0.0, 0.002, 3.15),
    (-0.8, 0.45, 3.15), (-0.45, 0.8, 3.15), (0.0, 0.8, 3.15),
    (-0.2, 0.112, 2.7), (-0.112, 0.2, 2.7), (0.0, 0.2, 2.7),
    (0.45, 0.8, 3.15), (0.8, 0.45, 3.15),
    (0.112, 0.2, 2.7), (0.2, 0.112, 2.7),
    (0.4, 0.0, 2.55), (0.4, -0.224, 2.55), (0.224, -0.4, 2.55), (0.0, -0.4, 2.55),
    (1.3, 0.0, 2.55), (1.3, -0.728, 2.55), (0.728, -1.3, 2.55), (0.0, -1.3, 2.55),
    (1.3, 0.0, 2.4), (1.3, -0.728, 2.4), (0.728, -1.3, 2.4), (0.0, -1.3, 2.4),
    (-0.224, -0.4, 2.55), (-0.4, -0.224, 2.55), (-0.4, 0.0, 2.55),
    (-0.728, -1.3, 2.55), (-1.3, -0.728, 2.55), (-1.3, 0.0, 2.55),
    (-0.728, -1.3, 2.4), (-1.3, -0.728, 2.4), (-1.3, 0.0, 2.4),
    (-0.4, 0.224, 2.55), (-0.224, 0.4, 2.55), (0.0, 0.4, 2.55),
    (-1.3, 0.728, 2.55), (-0.728, 1.3, 2.55), (0.0, 1.3, 2.55),
    (-1.3, 0.728, 2.4), (-0.728, 1.3, 2.4), (0.0, 1.3, 2.4),
    (0.224, 0.4, 2.55), (0.4, 0.224, 2.55),
    (0.728, 1.3, 2.55), (1.3, 0.728, 2.55),
    (0.728, 1.3, 2.4), (1.3, 0.728, 2.4),
    # 270 - 306: bottom
    (0.0, 0.0, 0.0),
    (1.5, 0.0, 0.15), (1.5, 0.84, 0.15), (0.84, 1.5, 0.15), (0.0, 1.5, 0.15),
    (1.5, 0.0, 0.075), (1.5, 0.84, 0.075), (0.84, 1.5, 0.075), (0.0, 1.5, 0.075),
    (1.425, 0.0, 0.0), (1.425, 0.798, 0.0), (0.798, 1.425, 0.0), (0.0, 1.425, 0.0),
    (-0.84, 1.5, 0.15), (-1.5, 0.84, 0.15), (-1.5, 0.0, 0.15),
    (-0.84, 1.5, 0.075), (-1.5, 0.84, 0.075), (-1.5, 0.0, 0.075),
    (-0.798, 1.425, 0.0), (-1.425, 0.798, 0.0), (-1.425, 0.0, 0.0),
    (-1.5, -0.84, 0.15), (-0.84, -1.5, 0.15), (0.0, -1.5, 0.15),
    (-1.5, -0.84, 0.075), (-0.84, -1.5, 0.075), (0.0, -1.5, 0.075),
    (-1.425, -0.798, 0.0), (-0.798, -1.425, 0.0), (0.0, -1.425, 0.0),
    (0.84, -1.5, 0.15), (1.5, -0.84, 0.15),
    (0.84, -1.5, 0.075), (1.5, -0.84, 0.075),
    (0.798, -1.425, 0.0), (1.425, -0.798, 0.0),
]

assert len(PATCHES) == 32, len(PATCHES)
assert len(VERTICES) == 306, len(VERTICES)
assert all(len(p) == 16 and all(1 <= i <= 306 for i in p) for _, p in PATCHES)


# ---------------------------------------------------------------------------
# Geometry helpers
# ---------------------------------------------------------------------------

def bernstein3(t):
    s = 1.0 - t
    return (s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t)


def eval_patch(cp, bu, bv):
    """cp: 4x4 list of control points (row i, column j); bu weights rows,
    bv weights columns."""
    x = y = z = 0.0
    for i in range(4):
        for j in range(4):
            w = bu[i] * bv[j]
            p = cp[i][j]
            x += w * p[0]
            y += w * p[1]
            z += w * p[2]
    return (x, y, z)


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


class Welder:
    """Merge points closer than `tol` using a hash grid of cell size `tol`
    (the 27 neighbouring cells are searched, so no pair closer than tol is
    missed because of a cell boundary)."""

    def __init__(self, tol):
        self.tol = tol
        self.tol2 = tol * tol
        self.grid = defaultdict(list)
        self.points = []

    def add(self, p):
        t = self.tol
        kx, ky, kz = (math.floor(p[0] / t), math.floor(p[1] / t), math.floor(p[2] / t))
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for idx in self.grid.get((kx + dx, ky + dy, kz + dz), ()):
                        q = self.points[idx]
                        d = sub(p, q)
                        if dot(d, d) <= self.tol2:
                            return idx
        idx = len(self.points)
        self.points.append(p)
        self.grid[(kx, ky, kz)].append(idx)
        return idx


def edge_report(tris):
    """Directed-edge statistics of a triangle list."""
    directed = defaultdict(int)
    for a, b, c in tris:
        directed[(a, b)] += 1
        directed[(b, c)] += 1
        directed[(c, a)] += 1
    undirected = defaultdict(lambda: [0, 0])
    for (a, b), n in directed.items():
        if a < b:
            undirected[(a, b)][0] += n
        else:
            undirected[(b, a)][1] += n
    boundary = inconsistent = nonmanifold = 0
    for (fw, bw) in undirected.values():
        total = fw + bw
        if total == 1:
            boundary += 1
        elif total == 2:
            if fw != 1:
                inconsistent += 1
        else:
            nonmanifold += 1
    return {"edges": len(undirected), "boundary": boundary,
            "inconsistent": inconsistent, "nonmanifold": nonmanifold}


def signed_volume(points, tris):
    v = 0.0
    for a, b, c in tris:
        v += dot(points[a], cross(points[b], points[c]))
    return v / 6.0


# ---------------------------------------------------------------------------
# Tessellation
# ---------------------------------------------------------------------------

def tessellate(n, weld_rel):
    # bounding box of the control points bounds the surface (convex hull
    # property), so it gives a size for the weld tolerance.
    lo = [min(v[k] for v in VERTICES) for k in range(3)]
    hi = [max(v[k] for v in VERTICES) for k in range(3)]
    size = norm(sub(hi, lo))
    welder = Welder(weld_rel * size)

    params = [i / n for i in range(n + 1)]
    basis = [bernstein3(t) for t in params]

    patch_tris = []       # per patch: list of (a, b, c)
    dropped_repeat = 0
    dropped_zero_area = 0
    area_eps = (1e-12 * size) ** 2
    for _, idx in PATCHES:
        cp = [[VERTICES[idx[4 * i + j] - 1] for j in range(4)] for i in range(4)]
        grid = [[welder.add(eval_patch(cp, basis[iu], basis[iv]))
                 for iv in range(n + 1)] for iu in range(n + 1)]
        tris = []
        for iu in range(n):
            for iv in range(n):
                # winding a -> b -> c has normal dP/dv x dP/du (u = control
                # row index, v = column index); see orient_patches().
                a = grid[iu][iv]
                b = grid[iu][iv + 1]
                c = grid[iu + 1][iv + 1]
                d = grid[iu + 1][iv]
                for t in ((a, b, c), (a, c, d)):
                    if t[0] == t[1] or t[1] == t[2] or t[0] == t[2]:
                        dropped_repeat += 1
                        continue
                    p0, p1, p2 = (welder.points[k] for k in t)
                    nrm = cross(sub(p1, p0), sub(p2, p0))
                    if dot(nrm, nrm) <= area_eps:
                        dropped_zero_area += 1
                        continue
                    tris.append(t)
        patch_tris.append(tris)
    return welder.points, patch_tris, dropped_repeat, dropped_zero_area, size


def solid_angle_sum(p, points, tris):
    """Generalised winding number of the triangle soup about point p
    (sum of signed solid angles / 4 pi, Van Oosterom & Strackee)."""
    px, py, pz = p
    rel = [(q[0] - px, q[1] - py, q[2] - pz) for q in points]
    lens = [math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) for r in rel]
    total = 0.0
    for i, j, k in tris:
        a, b, c = rel[i], rel[j], rel[k]
        la, lb, lc = lens[i], lens[j], lens[k]
        det = (a[0] * (b[1] * c[2] - b[2] * c[1])
               - a[1] * (b[0] * c[2] - b[2] * c[0])
               + a[2] * (b[0] * c[1] - b[1] * c[0]))
        den = (la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la)
        total += 2.0 * math.atan2(det, den)
    return total / (4.0 * math.pi)


def outward_votes(points, patch_tris, all_tris, size, samples=4):
    """For each patch, count sample triangles whose normal points outward:
    a point just behind the triangle has a larger winding number (w.r.t.
    the whole tessellation) than a point just in front of it.  This works
    for the open teapot (handle and spout are open tubes, the lid does not
    touch the rim) where a signed-volume test would depend on the origin."""
    eps = 1e-3 * size
    votes = []
    for tris in patch_tris:
        out = inn = 0
        step = max(1, len(tris) // samples)
        for t in tris[step // 2::step][:samples]:
            p0, p1, p2 = (points[k] for k in t)
            nrm = cross(sub(p1, p0), sub(p2, p0))
            ln = norm(nrm)
            c = tuple((p0[k] + p1[k] + p2[k]) / 3.0 for k in range(3))
            front = tuple(c[k] + eps * nrm[k] / ln for k in range(3))
            back = tuple(c[k] - eps * nrm[k] / ln for k in range(3))
            dw = solid_angle_sum(back, points, all_tris) - solid_angle_sum(front, points, all_tris)
            if dw > 0.5:
                out += 1
            elif dw < -0.5:
                inn += 1
        votes.append((out, inn))
    return votes


def orient_patches(points, patch_tris, size):
    """Return (flip flags, votes, conflicts, components).

    Within one patch the grid triangulation is consistent by construction
    (checked in main).  Between patches: for each shared edge, if the two
    patches traverse it in the same direction they need opposite flips,
    otherwise equal flips.  This splits the patches into connected
    components (rim+body+bottom, handle, spout, lid); the sign of each
    component is decided by the outward votes of its patches."""
    owner = {}   # directed edge -> list of patch ids
    for p, tris in enumerate(patch_tris):
        for a, b, c in tris:
            for e in ((a, b), (b, c), (c, a)):
                owner.setdefault(e, []).append(p)
    adj = defaultdict(set)   # p -> {(q, must_differ)}
    for (a, b), ps in owner.items():
        for p in ps:
            for q in ps:
                if q != p:
                    adj[p].add((q, True))
            for q in owner.get((b, a), ()):
                if q != p:
                    adj[p].add((q, False))
    all_tris = [t for tris in patch_tris for t in tris]
    votes = outward_votes(points, patch_tris, all_tris, size)
    flip = [None] * len(patch_tris)
    conflicts = 0
    components = []
    for start in range(len(patch_tris)):
        if flip[start] is not None:
            continue
        flip[start] = False
        comp = [start]
        stack = [start]
        while stack:
            p = stack.pop()
            for q, differ in adj[p]:
                want = flip[p] ^ differ
                if flip[q] is None:
                    flip[q] = want
                    comp.append(q)
                    stack.append(q)
                elif flip[q] != want:
                    conflicts += 1
        score = 0
        for p in comp:
            out, inn = votes[p]
            score += (inn - out) if flip[p] else (out - inn)
        if score < 0:
            for p in comp:
                flip[p] = not flip[p]
        components.append(sorted(comp))
    return flip, votes, conflicts, components


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--resolution", type=int, default=16,
                    help="segments per patch side, >= 2 (default 16)")
    ap.add_argument("--weld-tol", type=float, default=1e-6,
                    help="weld tolerance relative to the bounding-box diagonal")
    ap.add_argument("-o", "--output", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "teapot.ply"))
    args = ap.parse_args()
    if args.resolution < 2:
        # with one segment per side the patches degenerate to bilinear quads
        # through their corners, which fold onto each other at the lid knob
        sys.exit("--resolution must be >= 2")

    n = args.resolution
    points, patch_tris, drop_rep, drop_zero, size = tessellate(n, args.weld_tol)
    print("patches: %d, control points: %d, resolution: %d x %d per patch"
          % (len(PATCHES), len(VERTICES), n, n))
    print("grid samples: %d, after welding: %d" % (len(PATCHES) * (n + 1) ** 2, len(points)))
    print("dropped degenerate triangles: %d with a repeated vertex, %d with zero area"
          % (drop_rep, drop_zero))

    # intra-patch consistency (should be trivially true)
    for p, tris in enumerate(patch_tris):
        r = edge_report(tris)
        if r["inconsistent"] or r["nonmanifold"]:
            sys.exit("patch %d is internally inconsistent: %r" % (p + 1, r))

    raw = [t for tris in patch_tris for t in tris]
    before = edge_report(raw)
    print("as published (uv order): edges %d, boundary %d, inconsistently oriented %d, "
          "non-manifold %d, signed volume %.6f"
          % (before["edges"], before["boundary"], before["inconsistent"],
             before["nonmanifold"], signed_volume(points, raw)))

    flip, votes, conflicts, components = orient_patches(points, patch_tris, size)
    if conflicts:
        sys.exit("orientation constraints conflict (%d): non-orientable?" % conflicts)
    for comp in components:
        print("component: patches %s (%s)" % (
            ",".join(str(p + 1) for p in comp),
            "/".join(sorted({PATCHES[p][0] for p in comp}))))
    disagree = [p + 1 for p, (o, i) in enumerate(votes) if (i > o) != flip[p]]
    print("outward test (winding number at sample triangles): %d patches vote outward, "
          "%d inward, disagreeing with the final orientation: %s"
          % (sum(1 for o, i in votes if o > i), sum(1 for o, i in votes if i > o),
             ",".join(map(str, disagree)) or "none"))
    flipped = [i + 1 for i, f in enumerate(flip) if f]
    print("patches flipped (1-based): %s"
          % (", ".join("%d(%s)" % (i, PATCHES[i - 1][0]) for i in flipped) or "none"))
    tris = []
    for p, ts in enumerate(patch_tris):
        for a, b, c in ts:
            tris.append((a, c, b) if flip[p] else (a, b, c))

    # drop unreferenced points (there are none in practice) and renumber
    used = sorted({i for t in tris for i in t})
    remap = {old: new for new, old in enumerate(used)}
    points = [points[i] for i in used]
    tris = [(remap[a], remap[b], remap[c]) for a, b, c in tris]

    after = edge_report(tris)
    vol = signed_volume(points, tris)
    keys = {tuple(sorted(t)) for t in tris}
    print("oriented: edges %d, boundary %d, inconsistently oriented %d, non-manifold %d, "
          "signed volume %.6f, duplicate faces %d"
          % (after["edges"], after["boundary"], after["inconsistent"],
             after["nonmanifold"], vol, len(tris) - len(keys)))
    if after["inconsistent"] or after["nonmanifold"] or len(keys) != len(tris) or vol <= 0:
        sys.exit("mesh check failed")

    # Z-up -> Y-up
    out = [(x, z, -y + 0.0) for (x, y, z) in points]   # + 0.0: no negative zeros
    packed = [struct.pack("<3f", *p) for p in out]
    if len(set(packed)) != len(packed):
        sys.exit("distinct vertices collapsed when rounded to float32")
    lo = [min(p[k] for p in out) for k in range(3)]
    hi = [max(p[k] for p in out) for k in range(3)]

    header = ("ply\nformat binary_little_endian 1.0\n"
              "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
              "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
              % (len(out), len(tris))).encode("ascii")
    path = os.path.normpath(args.output)
    with open(path, "wb") as f:
        f.write(header)
        f.write(b"".join(packed))
        f.write(b"".join(struct.pack("<B3i", 3, a, b, c) for a, b, c in tris))
    print("wrote %s: %d vertices, %d faces, %d boundary edges" % (path, len(out), len(tris), after["boundary"]))
    print("bounding box (Y up): min (%.6g, %.6g, %.6g) max (%.6g, %.6g, %.6g)" % (tuple(lo) + tuple(hi)))


if __name__ == "__main__":
    main()
