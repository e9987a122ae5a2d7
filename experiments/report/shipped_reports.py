#!/usr/bin/env python3
"""The shipped reports and tables under paper/ and the raw per-trial data they are made from.

Each sweep's results.db is committed xz-compressed as paper/raw/<sweep>.db.xz (the runs, the
progress rows and the manifest; solution files are not kept). Every report and table listed in
SHIPPED is made from those files alone, so anyone can re-derive a verdict:

  shipped_reports.py pack RESULTS_ROOT   compress RESULTS_ROOT/<sweep>/results.db for every sweep
  shipped_reports.py write               regenerate every shipped report and table from paper/raw
  shipped_reports.py check               regenerate into a scratch folder and require every text
                                         file byte-identical and a report's files the same set

The scripts always run with the sweeps unpacked side by side in a scratch folder and named by
relative paths, so what they write is the same on every machine."""

import argparse
import lzma
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PAPER = os.path.join(ROOT, "paper")
REPORT = os.path.join(HERE, "report.py")
TEXT_SUFFIXES = (".md", ".tex")
# Each compressed file stays under this (issue 28: under 2 MiB a file).
MAX_PACKED_BYTES = 2 * 1024 * 1024


@dataclass(frozen=True)
class Shipped:
    """One shipped output (a report folder or a table file, relative to paper/), the sweeps it
    reads, and how it is made: report.py over the sweep folders, or a table script."""
    path: str
    sweeps: tuple
    script: str = REPORT
    # How the table script takes its data: "dirs" (sweep folders) or "dbs" (their results.db).
    inputs: str = "dirs"

    @property
    def is_report(self):
        return self.script == REPORT


CLAIMS_SWEEPS = ("main_results", "main_results_generated", "unicycle_car", "ablation_directionality_strategy",
                 "ablation_n", "narrow_tier")
OFFICIAL_SWEEPS = ("official_table2", "official_table2_car_with_trailer", "official_table2_treaded",
                   "official_table2_quadrotor")
SHIPPED = ([Shipped(name, (name,)) for name in CLAIMS_SWEEPS + ("main_results_short", "randomized", "bundle_planners",
                                                                 "beyond_paper", "ompl_peers")]
           + [Shipped("claims", CLAIMS_SWEEPS),
              Shipped("official_benchmark/claims", OFFICIAL_SWEEPS),
              Shipped("official_benchmark/side_by_side.md", OFFICIAL_SWEEPS,
                      os.path.join(ROOT, "experiments", "official", "side_by_side.py"), "dbs"),
              Shipped("dynobench_table.md", ("dynobench_table", "dynobench_table_relaxed"),
                      os.path.join(HERE, "dynobench_table.py"))])


def raw_path(paper, sweep):
    return os.path.join(paper, "raw", f"{sweep}.db.xz")


def missing_sweeps(paper, shipped):
    return sorted({s for item in shipped for s in item.sweeps if not os.path.isfile(raw_path(paper, s))})


def pack(paper, shipped, results_root):
    os.makedirs(os.path.join(paper, "raw"), exist_ok=True)
    for sweep in sorted({s for item in shipped for s in item.sweeps}):
        db = os.path.join(results_root, sweep, "results.db")
        if not os.path.isfile(db):
            print(f"skipped {sweep}: no {db}")
            continue
        with open(db, "rb") as f:
            packed = lzma.compress(f.read(), preset=9 | lzma.PRESET_EXTREME)
        if len(packed) > MAX_PACKED_BYTES:
            print(f"error: {db}: {len(packed)} bytes compressed, over the {MAX_PACKED_BYTES} limit", file=sys.stderr)
            return 2
        target = raw_path(paper, sweep)
        tmp = f"{target}.tmp{os.getpid()}"
        with open(tmp, "wb") as f:
            f.write(packed)
        os.replace(tmp, target)
        print(f"{target}: {len(packed)} bytes")
    return 0


def regenerate(paper, item, out, scratch):
    """Makes `item` at `out` (a folder for a report, a file for a table) from the unpacked
    sweeps; returns the script's exit code."""
    for sweep in item.sweeps:
        folder = os.path.join(scratch, sweep)
        if not os.path.isdir(folder):
            os.makedirs(folder)
            with lzma.open(raw_path(paper, sweep), "rb") as src, open(os.path.join(folder, "results.db"), "wb") as dst:
                shutil.copyfileobj(src, dst)
    inputs = [os.path.join(s, "results.db") if item.inputs == "dbs" else s for s in item.sweeps]
    os.makedirs(os.path.dirname(out), exist_ok=True)
    return subprocess.run([sys.executable, item.script, *inputs, "--out", out], cwd=scratch,
                          env=dict(os.environ, MPLBACKEND="Agg"), stdout=subprocess.DEVNULL).returncode


def files_of(path, is_report):
    """{name: path} of what an output consists of."""
    if not is_report:
        return {os.path.basename(path): path} if os.path.isfile(path) else {}
    if not os.path.isdir(path):
        return {}
    return {name: os.path.join(path, name) for name in sorted(os.listdir(path)) if os.path.isfile(os.path.join(path, name))}


def write_all(paper, shipped):
    with tempfile.TemporaryDirectory() as scratch:
        for item in shipped:
            staged = os.path.join(scratch, "out", item.path)
            if regenerate(paper, item, staged, scratch) != 0:
                print(f"error: {item.path}: {os.path.basename(item.script)} failed", file=sys.stderr)
                return 1
            target = os.path.join(paper, item.path)
            if item.is_report:
                os.makedirs(target, exist_ok=True)
                fresh = files_of(staged, True)
                for name, old in files_of(target, True).items():
                    if name not in fresh:
                        os.remove(old)  # a figure today's report no longer draws
                for name, new in fresh.items():
                    os.replace(new, os.path.join(target, name))
            else:
                os.makedirs(os.path.dirname(target), exist_ok=True)
                os.replace(staged, target)
            print(target)
    return 0


def check_all(paper, shipped):
    differing = []
    with tempfile.TemporaryDirectory() as scratch:
        for item in shipped:
            staged = os.path.join(scratch, "out", item.path)
            if regenerate(paper, item, staged, scratch) != 0:
                differing.append(f"{item.path}: {os.path.basename(item.script)} failed")
                continue
            fresh, kept = files_of(staged, item.is_report), files_of(os.path.join(paper, item.path), item.is_report)
            for name in sorted(set(fresh) ^ set(kept)):
                differing.append(f"{item.path}: {name} is {'not shipped' if name in fresh else 'shipped but no longer made'}")
            for name in sorted(set(fresh) & set(kept)):
                if not name.endswith(TEXT_SUFFIXES):
                    continue
                with open(fresh[name], "rb") as a, open(kept[name], "rb") as b:
                    if a.read() != b.read():
                        differing.append(f"{item.path}: {name} differs from what raw/ regenerates")
    for line in differing:
        print(line, file=sys.stderr)
    return 1 if differing else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--paper", default=PAPER, help="the folder holding the shipped outputs and raw/ (default: paper/)")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("pack").add_argument("results_root")
    sub.add_parser("write")
    sub.add_parser("check")
    args = parser.parse_args()
    if args.command == "pack":
        return pack(args.paper, SHIPPED, args.results_root)
    missing = missing_sweeps(args.paper, SHIPPED)
    if missing:
        print(f"error: {os.path.join(args.paper, 'raw')}: no raw data for sweep(s) {', '.join(missing)}", file=sys.stderr)
        return 2
    return (write_all if args.command == "write" else check_all)(args.paper, SHIPPED)


if __name__ == "__main__":
    sys.exit(main())
