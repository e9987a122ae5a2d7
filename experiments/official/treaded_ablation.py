#!/usr/bin/python3
"""The treaded column's BBoE/GBRRT ratio with each of the official code's choices on or off.

  treaded_ablation.py RESULTS_DB [--out FILE.md]

RESULTS_DB is the results.db of `bboe sweep experiments/official_treaded_ablation.yaml`. Each
row is one setting of the choices that both planners share (C: sampling, D: goal_steps_within).
Its cells give success and the mean first-solution time over solved trials, as the official
benchmark reports it, for BBoE with placed or integrated reverse edges (E), and GBRRT with our
random step (K propagations) or the official one (B: random_propagations = 1); then the
BBoE/GBRRT ratios of those means, ours and with every official choice on.
"""

import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "report"))
from atomic_write import write_or_print  # noqa: E402
from results_data import load_runs, mean  # noqa: E402

SHARED = [("uniform", 0.0), ("free_at_rest", 0.0), ("uniform", 3.0), ("free_at_rest", 3.0)]
SHARED_NAMES = {("uniform", 0.0): "none", ("free_at_rest", 0.0): "C", ("uniform", 3.0): "D", ("free_at_rest", 3.0): "C + D"}


# (column, planner, the arm's own choice)
ARMS = [("bboe", "bboe", "placed"), ("bboe + E", "bboe", "integrated"), ("bboe_official", "bboe_official", "placed"),
        ("bboe_official + E", "bboe_official", "integrated"), ("gbrrt", "gbrrt", 0), ("gbrrt + B", "gbrrt", 1)]
RATIOS = [("bboe / gbrrt", "bboe", "gbrrt"), ("bboe + E / gbrrt + B", "bboe + E", "gbrrt + B"),
          ("bboe_official + E / gbrrt + B", "bboe_official + E", "gbrrt + B")]


def arms(runs):
    """{(planner, sampling, goal_steps_within, own choice): [runs]}; the own choice is BBoE's
    reverse_propagation or GBRRT's random_propagations."""
    table = {}
    for r in runs:
        own = r.params["reverse_propagation"] if "reverse_propagation" in r.params else int(r.params.get("random_propagations", 0))
        key = (r.planner, r.params.get("sampling"), float(r.params.get("goal_steps_within", 0.0)), own)
        table.setdefault(key, []).append(r)
    return table


def cell(runs):
    solved = [r for r in runs if r.solved]
    return mean([r.time for r in solved]), len(solved), len(runs)


def table(db):
    runs, _ = load_runs(db)
    by_arm = arms(runs)
    lines = ["| choices on | " + " | ".join(name for name, _, _ in ARMS) + " | " + " | ".join(r for r, _, _ in RATIOS) + " |",
             "|---|" + "---|" * (len(ARMS) + len(RATIOS))]
    for sampling, goal in SHARED:
        cells = {name: cell(by_arm.get((planner, sampling, goal, own), [])) for name, planner, own in ARMS}
        missing = [name for name, c in cells.items() if c[2] == 0]
        if missing:
            raise SystemExit(f"{db}: no trials of {', '.join(missing)} for sampling={sampling}, goal_steps_within={goal}")
        shown = [f"{cells[name][1]}/{cells[name][2]}, {cells[name][0]:.3f} s" for name, _, _ in ARMS]
        ratios = [f"{cells[a][0] / cells[b][0]:.2f}" for _, a, b in RATIOS]
        lines.append(f"| {SHARED_NAMES[(sampling, goal)]} | " + " | ".join(shown + ratios) + " |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("db")
    parser.add_argument("--out")
    args = parser.parse_args()
    write_or_print(args.out, table(args.db))


if __name__ == "__main__":
    main()
