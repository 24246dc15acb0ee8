#!/usr/bin/python3
"""Seeded mutation corpus: mutates the seed meshes and projects of make_seeds.py and
runs every mutant through suiboku-cli `lines` and `info` (meshes) or `info`, `preview` and `plan`
(projects). Each run must end by itself within the time limit with status 0 or 1, and a failure
must print a message naming the mutated input. Prints the counts and the slowest run; exits 1 on
any crash, hang or unnamed failure.

    tests/corpus/mutate_corpus.py SUIBOKU_CLI [--meshes N] [--projects N] [--seed S]
                                  [--limit SECONDS] [--keep DIR]
"""
import argparse
import concurrent.futures
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
EXTREMES = [b"1e999", b"-1e999", b"1e308", b"-1e308", b"2147483648", b"-2147483649", b"-1", b"0",
            b"nan", b"inf", b"1e38", b"18446744073709551616", b"3.5", b"\"x\"", b"null", b"[]"]
# A number standing alone (not inside a JSON string such as a hash or a path).
NUMBER = re.compile(rb"(?<=[\s\[,:])-?\d+(\.\d+)?([eE][-+]?\d+)?(?=[\s,\]}])")


def mutate_bytes(data, rng):
    """One to four byte-level edits: flips, inserts, deletions, duplications, a truncation."""
    data = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        if not data:
            break
        at = rng.randrange(len(data))
        op = rng.randrange(6)
        if op == 0:
            data[at] ^= 1 << rng.randrange(8)
        elif op == 1:
            data[at:at] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))
        elif op == 2:
            del data[at:at + rng.randint(1, 64)]
        elif op == 3:
            n = rng.randint(1, 256)
            data[at:at] = data[at:at + n]
        elif op == 4:
            del data[rng.randrange(len(data)):]
        else:
            data[at] = rng.choice(b"0123456789-. \n\x00\xff")
    return bytes(data)


def mutate_numbers(data, rng):
    """One to three numbers (a count, an index, a coordinate) replaced by an extreme value or
    scaled by a factor in [0.5, 1.5]."""
    spans = [m.span() for m in NUMBER.finditer(data)]
    if not spans:
        return mutate_bytes(data, rng)
    for _ in range(rng.randint(1, 3)):
        a, b = rng.choice(spans)
        if rng.random() < 0.5:  # a plausible value: the input stays valid more often than not
            value = ("%.6g" % (float(data[a:b]) * rng.uniform(0.5, 1.5))).encode()
        else:
            value = rng.choice(EXTREMES)
        data = data[:a] + value + data[b:]
        spans = [m.span() for m in NUMBER.finditer(data)]
        if not spans:
            break
    return data


def mutant(seed_bytes, rng, text):
    return mutate_numbers(seed_bytes, rng) if text and rng.random() < 0.5 else \
        mutate_bytes(seed_bytes, rng)


def run(cli, args, path, limit):
    start = time.monotonic()
    try:
        p = subprocess.run([cli] + args, capture_output=True, timeout=limit)
    except subprocess.TimeoutExpired:
        return "hang", limit
    took = time.monotonic() - start
    if p.returncode < 0 or p.returncode > 1:
        return "crash (status %d)" % p.returncode, took
    if p.returncode == 1 and path.encode() not in p.stderr:
        return "unnamed failure: " + p.stderr.decode(errors="replace")[-300:], took
    return ("ok" if p.returncode == 0 else "error"), took


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cli")
    ap.add_argument("--meshes", type=int, default=200)
    ap.add_argument("--projects", type=int, default=200)
    ap.add_argument("--seed", type=int, default=16)
    ap.add_argument("--limit", type=float, default=10.0)
    ap.add_argument("--keep", help="keep the failing mutants here")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time")
    ap.add_argument("--progress", type=int, default=0, metavar="N",
                    help="print a progress line to stderr every N runs")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    work = tempfile.mkdtemp(prefix="suiboku-corpus-")
    try:
        subprocess.run([sys.executable, os.path.join(HERE, "make_seeds.py"), work, a.cli],
                       check=True)
        meshes = sorted(os.listdir(os.path.join(work, "meshes")))
        projects = sorted(os.listdir(os.path.join(work, "projects")))
        out = os.path.join(work, "out.png")
        # The unmutated seeds must pass every command, so a mutant's error is the mutation's.
        for name in meshes:
            path = os.path.join(work, "meshes", name)
            for args in (["lines", path, "--size", "256", "-o", out], ["info", path]):
                if run(a.cli, args, path, a.limit)[0] != "ok":
                    print("seed fails: " + " ".join(args))
                    return 1
        for name in projects:
            path = os.path.join(work, "projects", name)
            for args in (["info", path], ["preview", path, "--dpi", "20", "-o", out],
                         ["plan", path, "-o", os.path.join(work, "out.json")]):
                if run(a.cli, args, path, a.limit)[0] != "ok":
                    print("seed fails: " + " ".join(args))
                    return 1
        jobs = []
        for i in range(a.meshes):
            name = meshes[i % len(meshes)]
            data = open(os.path.join(work, "meshes", name), "rb").read()
            path = os.path.join(work, "m%05d_%s" % (i, name))
            open(path, "wb").write(mutant(data, rng, "binary" not in name and
                                          not name.endswith(".stl")))
            jobs += [(path, ["lines", path, "--size", "256", "-o", out]), (path, ["info", path])]
        for i in range(a.projects):
            name = projects[i % len(projects)]
            data = open(os.path.join(work, "projects", name), "rb").read()
            path = os.path.join(work, "p%05d_%s" % (i, name))
            open(path, "wb").write(mutant(data, rng, True))
            jobs += [(path, ["info", path]), (path, ["preview", path, "--dpi", "20", "-o", out]),
                     (path, ["plan", path, "-o", os.path.join(work, "out.json")])]
        counts, bad, slowest = {}, [], (0.0, "")
        start = time.monotonic()
        verdicts = []
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
            for verdict in pool.map(lambda j: run(a.cli, j[1], j[0], a.limit), jobs):
                verdicts.append(verdict)
                if a.progress and len(verdicts) % a.progress == 0:
                    failing = sum(v[0] not in ("ok", "error") for v in verdicts)
                    print("  %d of %d runs, %.0f s, %d not ok or error" %
                          (len(verdicts), len(jobs), time.monotonic() - start, failing),
                          file=sys.stderr, flush=True)
        for (path, args), (verdict, took) in zip(jobs, verdicts):
            kind = verdict.split(":")[0].split(" ")[0]
            key = "%s %s" % (args[0], kind)
            counts[key] = counts.get(key, 0) + 1
            slowest = max(slowest, (took, " ".join(args[:1] + [os.path.basename(path)])))
            if kind not in ("ok", "error"):
                bad.append("%s: %s" % (" ".join(args), verdict))
                if a.keep:
                    os.makedirs(a.keep, exist_ok=True)
                    shutil.copy(path, a.keep)
        total = time.monotonic() - start
        print("mutation corpus: %d meshes, %d projects, %d runs in %.0f s (seed %d, %d at a "
              "time): %s; slowest %.2f s (%s)" % (a.meshes, a.projects, len(jobs), total, a.seed,
                                       a.jobs,
                                       ", ".join("%s %d" % kv for kv in sorted(counts.items())),
                                       slowest[0], slowest[1]))
        for line in bad[:20]:
            print("  " + line)
        return 1 if bad else 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
