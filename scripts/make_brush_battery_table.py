#!/usr/bin/python3
"""The brush battery's table for docs/calibration.md ("On brushes of other kinds"): runs the CLI
tests' hidden-brush battery (tests/cli/test_cli_brush_battery.cpp), each brush calibrated on
dobot-sim as a user would and the bunny painted, and prints one Markdown row per brush from the
figures the test prints. Never builds: run scripts/build.sh first.

  scripts/make_brush_battery_table.py [BUILD_DIR]
"""
import pathlib
import re
import subprocess
import sys

NAMES = {"linear": "linear", "saturating": "saturating", "s_shaped": "S-shaped",
         "dead_zone": "dead zone", "convex": "convex", "two_stage": "two-stage"}
LINE = re.compile(
    r"^brush (\S+)\s*: table (\d+) rows from ([\d.]+) mm; ink IoU paper/plan-preview ([\d.]+), "
    r"paper/physical ([\d.]+); strokes within 0.5 mm of the plan preview (\d+) of (\d+) "
    r"\(p90 ([\d.]+) mm\), of the physical preview (\d+) of (\d+)$")


def main() -> int:
    root = pathlib.Path(__file__).resolve().parent.parent
    build = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else root / "build"
    tests = build / "tests" / "suiboku_cli_tests"
    if not tests.is_file():
        print(f"make_brush_battery_table: no {tests}: build first (scripts/build.sh)",
              file=sys.stderr)
        return 1
    run = subprocess.run([str(tests), "--gtest_filter=Hidden/BrushBattery.*"],
                         capture_output=True, text=True, check=False)
    rows = [m for m in (LINE.match(l) for l in run.stdout.splitlines()) if m]
    if run.returncode != 0 or len(rows) < 6:
        print(run.stdout[-4000:], file=sys.stderr)
        print(f"make_brush_battery_table: the battery failed or printed {len(rows)} brushes",
              file=sys.stderr)
        return 1
    print("| brush | table from | IoU paper / `plan --preview` | IoU paper / `preview --physical` "
          "| strokes within 0.5 mm (plan, physical) |")
    print("|---|---:|---:|---:|---:|")
    for m in rows:
        name, _, first, iou_plan, iou_phys, w, n, _, wp, np_ = m.groups()
        print(f"| {NAMES.get(name, name)} | {first} mm | {iou_plan} | {iou_phys} | "
              f"{w} / {n}, {wp} / {np_} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
