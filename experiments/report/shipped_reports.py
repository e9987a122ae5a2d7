#!/usr/bin/env python3
"""The shipped reports under paper/ and the raw per-trial data they are made from.

Each sweep's results.db is committed xz-compressed as paper/raw/<sweep>.db.xz (the runs, the
progress rows and the manifest; solution files are not kept). Every report listed in REPORTS is
made by report.py from those files alone, so anyone can re-derive a verdict:

  shipped_reports.py pack RESULTS_ROOT   compress RESULTS_ROOT/<sweep>/results.db for every sweep
  shipped_reports.py write               regenerate paper/<report>/ from paper/raw
  shipped_reports.py check               regenerate into a scratch folder and require every text
                                         file (summary.md, tables.md, tables.tex) byte-identical

The report is always run with the sweeps unpacked side by side in a scratch folder and named by
relative paths, so its "Data:" line is the same on every machine."""

import argparse
import lzma
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PAPER = os.path.join(ROOT, "paper")
# Each shipped report (a folder of paper/) and the sweeps it reads, in the order report.py gets them.
CLAIMS_SWEEPS = ["main_results", "main_results_generated", "unicycle_car", "ablation_directionality_strategy",
                 "ablation_n", "narrow_tier"]
REPORTS = {name: [name] for name in CLAIMS_SWEEPS + ["main_results_short", "randomized", "bundle_planners", "beyond_paper", "ompl_peers"]}
REPORTS["claims"] = CLAIMS_SWEEPS
REPORTS["official_benchmark/claims"] = ["official_table2", "official_table2_car_with_trailer", "official_table2_treaded"]
TEXT_FILES = ("summary.md", "tables.md", "tables.tex")
# Each compressed file stays under this (issue 28: under 2 MiB a file).
MAX_PACKED_BYTES = 2 * 1024 * 1024


def raw_path(paper, sweep):
    return os.path.join(paper, "raw", f"{sweep}.db.xz")


def missing_sweeps(paper, reports):
    return sorted({s for sweeps in reports.values() for s in sweeps if not os.path.isfile(raw_path(paper, s))})


def pack(paper, reports, results_root):
    os.makedirs(os.path.join(paper, "raw"), exist_ok=True)
    sweeps = sorted({s for sweeps in reports.values() for s in sweeps})
    for sweep in sweeps:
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


def regenerate(paper, sweeps, out_dir, scratch):
    """Runs report.py over the unpacked sweeps into out_dir; returns its exit code."""
    for sweep in sweeps:
        folder = os.path.join(scratch, sweep)
        if not os.path.isdir(folder):
            os.makedirs(folder)
            with lzma.open(raw_path(paper, sweep), "rb") as src, open(os.path.join(folder, "results.db"), "wb") as dst:
                shutil.copyfileobj(src, dst)
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, os.path.join(HERE, "report.py"), *sweeps, "--out", out_dir],
                          cwd=scratch, env=env, stdout=subprocess.DEVNULL).returncode


def write_all(paper, reports):
    with tempfile.TemporaryDirectory() as scratch:
        for report, sweeps in reports.items():
            staged = os.path.join(scratch, "out", report)
            if regenerate(paper, sweeps, staged, scratch) != 0:
                print(f"error: report {report} failed", file=sys.stderr)
                return 1
            target = os.path.join(paper, report)
            os.makedirs(target, exist_ok=True)
            for name in os.listdir(staged):
                os.replace(os.path.join(staged, name), os.path.join(target, name))
            print(target)
    return 0


def check_all(paper, reports):
    differing = []
    with tempfile.TemporaryDirectory() as scratch:
        for report, sweeps in reports.items():
            staged = os.path.join(scratch, "out", report)
            if regenerate(paper, sweeps, staged, scratch) != 0:
                differing.append(f"{report}: report.py failed")
                continue
            for name in TEXT_FILES:
                shipped = os.path.join(paper, report, name)
                with open(os.path.join(staged, name), "rb") as f:
                    fresh = f.read()
                if not os.path.isfile(shipped):
                    differing.append(f"{report}/{name}: not shipped")
                    continue
                with open(shipped, "rb") as f:
                    if f.read() != fresh:
                        differing.append(f"{report}/{name}: differs from what raw/ regenerates")
    for line in differing:
        print(line, file=sys.stderr)
    return 1 if differing else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--paper", default=PAPER, help="the folder holding the reports and raw/ (default: the repository's paper/)")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("pack").add_argument("results_root")
    sub.add_parser("write")
    sub.add_parser("check")
    args = parser.parse_args()
    if args.command == "pack":
        return pack(args.paper, REPORTS, args.results_root)
    missing = missing_sweeps(args.paper, REPORTS)
    if missing:
        print(f"error: {os.path.join(args.paper, 'raw')}: no raw data for sweep(s) {', '.join(missing)}", file=sys.stderr)
        return 2
    return (write_all if args.command == "write" else check_all)(args.paper, REPORTS)


if __name__ == "__main__":
    sys.exit(main())
