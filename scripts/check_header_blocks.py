#!/usr/bin/python3
"""Checks that the largest headers state their Inputs, Outputs and Errors in their top comment.

The headers are `core/**/*.hpp` and `dobot/*.hpp` under the root; the N largest by line count
(ties by path) must each have, in the run of `//` lines that opens the file, before `#pragma once`,
lines starting with `// Inputs `, `// Outputs ` and `// Errors `, in that order:

  //
  // Inputs   what the module's main functions take: types, shapes, units, frames
  // Outputs  what they return
  // Errors   what they throw (suiboku::Error, naming what), or that they do not throw

  check_header_blocks.py [--root DIR] [--count N]    exit 1, one line per offender, when any lacks
  check_header_blocks.py --self-test
"""
import argparse
import os
import subprocess
import sys
import tempfile

LABELS = ("// Inputs ", "// Outputs ", "// Errors ")
PRAGMA = "#pragma once"


def headers(root):
    """Paths relative to `root` (with `/`) of core/**/*.hpp and dobot/*.hpp, sorted."""
    found = []
    core = os.path.join(root, "core")
    for d, dirs, files in os.walk(core):
        dirs[:] = sorted(x for x in dirs if x not in ("build", ".git"))
        found += [os.path.join(d, f) for f in files if f.endswith(".hpp")]
    dobot = os.path.join(root, "dobot")
    if os.path.isdir(dobot):
        found += [os.path.join(dobot, f) for f in os.listdir(dobot)
                  if f.endswith(".hpp") and os.path.isfile(os.path.join(dobot, f))]
    return sorted(os.path.relpath(p, root).replace(os.sep, "/") for p in found)


def line_count(path):
    with open(path, encoding="utf-8") as f:
        return sum(1 for _ in f)


def largest(root, count):
    """The `count` largest headers, largest first (ties by path)."""
    sized = [(-line_count(os.path.join(root, p)), p) for p in headers(root)]
    return [p for _, p in sorted(sized)[:count]]


def missing_labels(text):
    """What the top comment lacks: the labels not found in order (or `#pragma once` itself)."""
    lines = text.splitlines()
    if not any(line.strip() == PRAGMA for line in lines):
        return [PRAGMA]
    comment = []
    for line in lines:
        if not line.startswith("//"):
            break
        comment.append(line)
    missing, at = [], 0
    for label in LABELS:
        hit = next((i for i in range(at, len(comment)) if comment[i].startswith(label)), None)
        if hit is None:
            elsewhere = any(c.startswith(label) for c in comment)
            missing.append("'%s'%s" % (label.rstrip(), " (out of order)" if elsewhere else ""))
        else:
            at = hit + 1
    return missing


def offenders(root, count):
    """(checked header paths, one report line per header that fails)."""
    checked = largest(root, count)
    bad = []
    for rel in checked:
        with open(os.path.join(root, rel), encoding="utf-8") as f:
            missing = missing_labels(f.read())
        if missing:
            bad.append("%s: top comment before %s lacks %s" % (rel, PRAGMA, ", ".join(missing)))
    return checked, bad


def self_test():
    good_block = "//\n// Inputs   a\n//          b\n// Outputs  c\n// Errors   none\n"
    filler = "".join("int f%d();\n" % k for k in range(40))
    tree = {
        "core/a/good.hpp": "// Good.\n" + good_block + PRAGMA + "\n" + filler,
        "core/b/no_errors.hpp": "// No errors.\n//\n// Inputs   a\n// Outputs  b\n" + PRAGMA + "\n"
        + filler,
        "core/b/c/order.hpp": "// Order.\n// Outputs  b\n// Inputs   a\n// Errors   c\n" + PRAGMA
        + "\n" + filler,
        "dobot/after.hpp": "// After.\n" + PRAGMA + "\n" + good_block + filler,
        "dobot/small.hpp": "// Small and bad.\n" + PRAGMA + "\n",
        "dobot/sub/deep.hpp": "// Not dobot/*.hpp.\n" + PRAGMA + "\n" + filler * 2,
        "core/a/big.cpp": "// Not a header.\n" + filler * 2,
        "other/huge.hpp": "// Not core or dobot.\n" + PRAGMA + "\n" + filler * 3,
    }
    want = [
        "core/b/c/order.hpp: top comment before #pragma once lacks '// Outputs' (out of order)",
        "core/b/no_errors.hpp: top comment before #pragma once lacks '// Errors'",
        "dobot/after.hpp: top comment before #pragma once lacks '// Inputs', '// Outputs', "
        "'// Errors'",
    ]
    failures = []
    with tempfile.TemporaryDirectory() as root:
        for rel, text in tree.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w", encoding="utf-8") as f:
                f.write(text)
        checked, bad = offenders(root, 4)
        if sorted(checked) != ["core/a/good.hpp", "core/b/c/order.hpp", "core/b/no_errors.hpp",
                               "dobot/after.hpp"]:
            failures.append("checked %r" % checked)
        if sorted(bad) != want:
            failures.append("verdicts %r, want %r" % (sorted(bad), want))
        # The command line: a failing tree exits 1 naming each offender; a passing one (the bad
        # small header left out by --count) prints one line.
        run = [sys.executable, os.path.abspath(__file__), "--root", root]
        r = subprocess.run(run + ["--count", "4"], capture_output=True, text=True)
        if r.returncode != 1 or sorted(r.stdout.splitlines()) != want:
            failures.append("bad tree: exit %d, output %r" % (r.returncode, r.stdout))
        for rel in ("core/b/no_errors.hpp", "core/b/c/order.hpp", "dobot/after.hpp"):
            os.remove(os.path.join(root, rel))
        r = subprocess.run(run + ["--count", "1"], capture_output=True, text=True)
        if r.returncode != 0 or r.stdout != "check_header_blocks: 1 headers ok\n":
            failures.append("good tree: exit %d, output %r" % (r.returncode, r.stdout))
    for f in failures:
        print("self-test failed: " + f)
    if failures:
        return 1
    print("check_header_blocks: self-test passed")
    return 0


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", default=os.path.dirname(here), help="the repository root")
    ap.add_argument("--count", type=int, default=12, help="how many of the largest headers")
    ap.add_argument("--self-test", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    checked, bad = offenders(args.root, args.count)
    if not checked:
        print("check_header_blocks: no core/**/*.hpp or dobot/*.hpp under %s" % args.root)
        return 1
    for b in bad:
        print(b)
    if bad:
        return 1
    print("check_header_blocks: %d headers ok" % len(checked))
    return 0


if __name__ == "__main__":
    sys.exit(main())
