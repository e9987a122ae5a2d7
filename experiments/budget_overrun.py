#!/usr/bin/python3
"""How far past its time limit each planner returns: `bboe plan` on every shipped scenario at
each budget, seed 1; the overrun of a run is its recorded planning time (solution time_s, the
planner's own clock from the start of the budget) minus the budget, for the runs the budget
stopped. Prints a markdown table: worst overrun per planner and budget.

    experiments/budget_overrun.py BBOE_BINARY [--budgets 0.2 1] [--seeds 1]
"""
import argparse
import json
import pathlib
import subprocess
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENARIOS = ["easy", "medium", "hard", "very_hard", "unicycle", "car_with_trailer"]
# Planners that solve these scenes but for the budget: the dynobench-goal and official-world
# variants (+connect, *_official) are budget-bound the same way and included.
PLANNERS = ["bboe", "bboe_official", "bboe_directed", "bboe_table", "bboe_uni", "db_rrt", "boe", "boe_official",
            "bboe_no_strategy", "bboe_uni_no_strategy", "gbrrt", "rrt", "gbrrt_eb", "rrt_eb", "sst", "sst_eb",
            "rrt_star", "bboe+connect", "gbrrt+connect", "rrt+connect", "sst+connect",
            "ompl.rrt", "ompl.sst", "ompl.kpiece1", "ompl.pdst", "ompl.est"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("--budgets", type=float, nargs="+", default=[0.2, 1.0])
    parser.add_argument("--seeds", type=int, default=1)
    args = parser.parse_args()
    worst = {}
    with tempfile.TemporaryDirectory() as tmp:
        for planner in PLANNERS:
            for budget in args.budgets:
                for scenario in SCENARIOS:
                    for seed in range(1, args.seeds + 1):
                        out = pathlib.Path(tmp) / "solution.json"
                        run = subprocess.run([args.binary, "plan", str(ROOT / "experiments" / "scenarios" / f"{scenario}.yaml"),
                                              "--planner", planner, "--seed", str(seed), "--time-limit", str(budget),
                                              "--out", str(out)], capture_output=True, text=True)
                        if run.returncode == 2:
                            raise SystemExit(f"{planner} on {scenario}: {run.stderr.strip()}")
                        solution = json.loads(out.read_text())
                        if solution["solved"] and solution["time_s"] < budget:
                            continue
                        overrun = solution["time_s"] - budget
                        key = (planner, budget)
                        if key not in worst or overrun > worst[key][0]:
                            worst[key] = (overrun, scenario, seed)
    print("| planner | " + " | ".join(f"worst overrun at {b:g} s" for b in args.budgets) + " |")
    print("|---|" + "---|" * len(args.budgets))
    for planner in PLANNERS:
        cells = []
        for budget in args.budgets:
            if (planner, budget) in worst:
                overrun, scenario, seed = worst[(planner, budget)]
                cells.append(f"{overrun * 1e3:.1f} ms ({scenario}, seed {seed})")
            else:
                cells.append("every run solved first")
        print(f"| {planner} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
