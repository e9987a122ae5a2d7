#!/usr/bin/python3
"""The dynobench table: every planner on dynobench's nine problems beside iDb-A*'s reference.

  dynobench_table.py STRICT_DIR RELAXED_DIR --out FILE.md

STRICT_DIR and RELAXED_DIR are `bboe sweep` folders of experiments/dynobench_table.yaml (dynobench's
own goal test, distance < 3e-2) and experiments/dynobench_table_relaxed.yaml (distance < 0.3).
Cost is dynobench's unit, the trajectory's duration in seconds (the sum of the solution's
segment durations, as the sweep recorded it in travel_time); times are to the first solution. The
reference columns are tests/data/dynobench/reference_solutions.csv (iDb-A*'s stored solutions:
their cost and time stamp, measured on another machine)."""

import argparse
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from atomic_write import write  # noqa: E402
from results_data import load_runs, median  # noqa: E402

DATA = os.path.join(HERE, "..", "..", "tests", "data", "dynobench")


def problem_of(label):
    """ "unicycle1_v0_bugtrap_0" (the manifests' labels and relaxed files' stems) -> "unicycle1_v0/bugtrap_0"."""
    system, _, problem = label.partition("_v0_")
    return f"{system}_v0/{problem}"


def load(results_dir):
    """{(problem, config): [(solved, time, duration_s or None)]}."""
    runs, _ = load_runs(os.path.join(results_dir, "results.db"))
    table = {}
    for r in runs:
        # dynobench's cost: the trajectory's duration (the database's travel_time).
        table.setdefault((problem_of(r.experiment), r.config), []).append((r.solved, r.time, r.travel_time))
    return table


def reference():
    with open(os.path.join(DATA, "reference_solutions.csv"), encoding="utf-8") as f:
        rows = [r for r in csv.DictReader(f) if r["planner"] == "idbastar_v0"]
    return {f"{r['system']}/{r['problem']}": r for r in rows}


def cell(runs):
    if not runs:
        return "-", "-", "-"
    solved = [r for r in runs if r[0]]
    times = [r[1] for r in solved]
    durations = [r[2] for r in solved if r[2] is not None]
    return (f"{len(solved)}/{len(runs)}", f"{median(times):.3f}" if times else "-",
            f"{median(durations):.1f}" if durations else "-")


def build(strict, relaxed):
    ref = reference()
    problems = sorted({p for p, _ in strict} | {p for p, _ in relaxed})
    # Each planner beside its +connect variant.
    configs = sorted({c for _, c in list(strict) + list(relaxed)}, key=lambda c: (c.replace("+connect", ""), c))
    lines = ["# The dynobench table", "",
             "dynobench's nine problems (tests/data/dynobench, MIT) with dynobench's own dynamics (Euler at dt) and goal "
             "test: the whole-state distance below 3e-2 (columns \"3e-2\"), and relaxed to 0.3 (columns \"0.3\", "
             "experiments/scenarios/dynobench_relaxed). `+connect` is the labelled goal-connection step (a Ceres "
             "trajectory optimisation from a state within 0.3 to the exact goal, re-checked). Success over the seeds; "
             "median time to the first valid solution and median cost over the solved ones. Cost is dynobench's unit, "
             "the trajectory's duration in seconds. iDb-A*'s cost and time are dynobench's stored reference "
             "(reference_solutions.csv), measured on another machine with another budget.", "",
             "| problem | planner | success (3e-2) | median time (s) | median cost (s) | success (0.3) | "
             "median time (s) | median cost (s) | iDb-A* cost (s) | iDb-A* time (s) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for p in problems:
        r = ref.get(p, {})
        ref_time = f"{float(r['time_to_solution_ms']) / 1000:.2f}" if r.get("time_to_solution_ms") else "-"
        for c in configs:
            if (p, c) not in strict and (p, c) not in relaxed:
                continue
            lines.append(f"| {p} | {c} | " + " | ".join(cell(strict.get((p, c), []))) + " | "
                         + " | ".join(cell(relaxed.get((p, c), []))) + f" | {r.get('cost_s', '-')} | {ref_time} |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("strict_dir")
    parser.add_argument("relaxed_dir")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    text = build(load(args.strict_dir), load(args.relaxed_dir))
    write(args.out, text)
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
