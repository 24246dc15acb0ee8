#!/usr/bin/python3
"""The painter's table and gallery (docs/painter-strokes.md, docs/gallery/).

For the shipped bunny, teapot and elephant and the simplifier card's test split (cow,
triceratops, bull, mech-holes-shark from Debian's libcgal-demo data), at three views each (the
default three-quarter view first):
`suiboku-cli paint` at --detail 0, 0.5 and 1 (and, given --before-cli, the default `paint` of an
older build), `suiboku-cli info` for the painter's statistics, `suiboku-cli preview` for the
painting. Writes the tables as Markdown and one gallery image per mesh (strokes above, painting
below; before, detail 0, 0.5, 1 from left to right).

    /usr/bin/python3 scripts/painter_gallery.py [--cli build/app/suiboku-cli]
        [--before-cli OLD/suiboku-cli | --keep-before] [--work /tmp/suiboku-gallery] [--out docs]
        [--no-gallery]

--keep-before reuses the "before" projects and pictures an earlier --before-cli run left in
--work (so the older build need not be kept), and stops when one is missing.
"""
import argparse
import os
import re
import subprocess
import sys

import cv2
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "models", "tools"))
from mesh_names import resolve_mesh  # noqa: E402
MESHES = [("bunny", "models/bunny.ply"), ("teapot", "models/teapot.ply"),
          ("elephant", "models/elephant.ply"), ("cow", "cgal:cow.off"),
          ("triceratops", "cgal:triceratops.off"), ("bull", "cgal:bull.off"),
          ("mech-holes-shark", "cgal:mech-holes-shark.off")]
GALLERY = ["bunny", "teapot", "elephant", "cow", "triceratops", "bull"]
VIEWS = [(30, 15), (0, 0), (60, 20)]  # the first is the default view (the gallery's)
DETAILS = [0.0, 0.5, 1.0]
MODEL = os.path.join(ROOT, "models", "simplifier.onnx")


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{r.stderr}")
    return r.stdout


def stats(cli, project):
    text = run([cli, "info", project])
    m = re.search(r"painter\s+(\d+) picked \((\d+) outside, (\d+) inside\)", text)
    l = re.search(r"length\s+median ([\d.e+-]+) mm, total ([\d.e+-]+) mm, ([\d.e+-]+) % shorter", text)
    o = re.search(r"overlap\s+(\d+) side-by-side", text)
    return {"picked": int(m[1]), "outside": int(m[2]), "inside": int(m[3]), "median": float(l[1]),
            "total": float(l[2]), "short": float(l[3]), "pairs": int(o[1])}


def paint(cli, mesh, az, el, stem, extra):
    project = stem + ".suiboku"
    run([cli, "paint", mesh, "--azimuth", str(az), "--elevation", str(el), "--model", MODEL,
         "-o", project, "--preview", stem + "_strokes.png"] + extra)
    run([cli, "preview", project, "-o", stem + "_painting.png", "--dpi", "100"])
    return project


def tile(path, size=320):
    img = cv2.imread(path)
    return cv2.resize(img, (size, size), interpolation=cv2.INTER_AREA)


def label(img, text):
    out = img.copy()
    cv2.putText(out, text, (8, 22), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (40, 40, 40), 1, cv2.LINE_AA)
    return out


def table(rows, title):
    lines = [f"### {title}", "",
             "| mesh | view (az, el) | picked | outside | inside | median mm | total mm | < 10 mm | side-by-side |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for (mesh, (az, el)), s in rows:
        lines.append(f"| {mesh} | {az}, {el} | {s['picked']} | {s['outside']} | {s['inside']} | "
                     f"{s['median']:.1f} | {s['total']:.0f} | {s['short']:.0f} % | {s['pairs']} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", default=os.path.join(ROOT, "build/app/suiboku-cli"))
    ap.add_argument("--before-cli", help="an older build whose default paint is the 'before'")
    ap.add_argument("--keep-before", action="store_true",
                    help="reuse the 'before' runs an earlier --before-cli run left in --work")
    ap.add_argument("--work", default="/tmp/suiboku-gallery")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs"))
    ap.add_argument("--no-gallery", action="store_true", help="the tables only")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    os.makedirs(os.path.join(args.out, "gallery"), exist_ok=True)
    runs = {key: [] for key in ["before"] + DETAILS}
    for mesh, name in MESHES:
        path = resolve_mesh(name, args.work)
        for az, el in VIEWS:
            base = os.path.join(args.work, f"{mesh}_a{az}_e{el}")
            variants = []
            if args.before_cli or args.keep_before:
                if args.before_cli:
                    p = paint(args.before_cli, path, az, el, base + "_before", [])
                else:
                    p = base + "_before.suiboku"
                    for f in [p, base + "_before_strokes.png", base + "_before_painting.png"]:
                        if not os.path.exists(f):
                            sys.exit(f"--keep-before: {f} is missing (run once with --before-cli)")
                runs["before"].append(((mesh, (az, el)), stats(args.cli, p)))
                variants.append(("before", base + "_before"))
            for d in DETAILS:
                stem = f"{base}_d{d:g}"
                p = paint(args.cli, path, az, el, stem, ["--detail", str(d)])
                runs[d].append(((mesh, (az, el)), stats(args.cli, p)))
                variants.append((f"detail {d:g}", stem))
            if mesh in GALLERY and (az, el) == VIEWS[0] and not args.no_gallery:
                top = np.hstack([label(tile(s + "_strokes.png"), t) for t, s in variants])
                bottom = np.hstack([tile(s + "_painting.png") for _, s in variants])
                cv2.imwrite(os.path.join(args.out, "gallery", f"{mesh}.png"), np.vstack([top, bottom]),
                            [cv2.IMWRITE_PNG_COMPRESSION, 9])
            print(mesh, az, el, flush=True)
    text = []
    if args.before_cli or args.keep_before:
        text.append(table(runs["before"], "Before: the default `paint` of the older build"))
    for d in DETAILS:
        text.append(table(runs[d], f"`paint --detail {d:g}`"))
    with open(os.path.join(args.work, "tables.md"), "w") as f:
        f.write("\n".join(text))
    print("\n".join(text))


if __name__ == "__main__":
    main()
