#!/usr/bin/python3
"""Each planner configuration of one sweep against a reference configuration, over its worlds:
success, median time and iterations (unsolved runs count at the budget, +inf for iterations),
and the geometric mean over worlds of the ratio of median times to the reference's. Only
configurations of the same sweep are compared, so every arm shared the machine alike.

    experiments/tuning/compare_arms.py RESULTS.db [--reference gbrrt] [--per-world]
"""
import argparse
import math
import sqlite3
import statistics
import sys
from collections import defaultdict


def load(db):
    connection = sqlite3.connect(db)
    budget = connection.execute("SELECT timelimit FROM experiments").fetchone()[0]
    rows = connection.execute(
        "SELECT e.name, p.name, r.solved, r.time, r.iterations FROM runs r "
        "JOIN experiments e ON e.id = r.experimentid JOIN plannerConfigs p ON p.id = r.plannerid")
    runs = defaultdict(list)  # (config, world) -> [(solved, time, iterations)]
    for world, config, solved, time, iterations in rows:
        runs[(config, world)].append((bool(solved), time if solved else budget, iterations if solved else math.inf))
    return runs, budget


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("db")
    parser.add_argument("--reference", default="gbrrt")
    parser.add_argument("--per-world", action="store_true")
    args = parser.parse_args()
    runs, budget = load(args.db)
    configs = sorted({c for c, _ in runs}, key=lambda c: (c != args.reference, c))
    worlds = sorted({w for _, w in runs})
    if args.reference not in configs:
        sys.exit(f"{args.db}: no configuration named {args.reference} (have: {', '.join(configs)})")
    median_time = {k: statistics.median(t for _, t, _ in v) for k, v in runs.items()}
    print(f"{len(worlds)} worlds, budget {budget:g} s; times in seconds, unsolved runs at the budget\n")
    print(f"| configuration | success | median of world medians (s) | median iterations | geo-mean time / {args.reference} "
          f"| worlds slower than {args.reference} |")
    print("|---|---|---|---|---|---|")
    for config in configs:
        cells = [runs[(config, w)] for w in worlds if (config, w) in runs]
        solved = sum(s for cell in cells for s, _, _ in cell)
        total = sum(len(cell) for cell in cells)
        ratios = [median_time[(config, w)] / median_time[(args.reference, w)] for w in worlds
                  if (config, w) in runs and (args.reference, w) in runs]
        geo = math.exp(statistics.fmean(math.log(r) for r in ratios)) if ratios else float("nan")
        iterations = statistics.median(i for cell in cells for _, _, i in cell)
        slower = sum(r > 1.0 for r in ratios)
        print(f"| {config} | {solved}/{total} | {statistics.median(median_time[(config, w)] for w in worlds if (config, w) in runs):.3f} "
              f"| {iterations:g} | {geo:.2f} | {slower}/{len(ratios)} |")
    if args.per_world:
        print("\n| world | " + " | ".join(configs) + " |")
        print("|---|" + "---|" * len(configs))
        for w in worlds:
            print(f"| {w} | " + " | ".join(f"{median_time.get((c, w), float('nan')):.3f}" for c in configs) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
