#!/usr/bin/python3
"""Writes the smoothing benchmark's fixed inputs, experiments/smoothing/inputs/, with the binary
under test: `bboe plan SCENARIO --planner bboe --seed K --time-limit 30` for seeds 1-20 of each
shipped scenario, exactly the files a user's `bboe plan --out` gives (travel_time_s included).
bench_smoothing.py re-plans them and refuses inputs that today's binary would not write.

    experiments/smoothing/make_inputs.py BBOE_BINARY            # (re)write them
    experiments/smoothing/make_inputs.py BBOE_BINARY --check    # exit 1 naming any stale input
"""
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
INPUTS = ROOT / "experiments" / "smoothing" / "inputs"
SCENARIOS = ROOT / "experiments" / "scenarios"
SHIPPED = ["easy", "medium", "hard", "very_hard", "unicycle", "car_with_trailer"]
SEEDS = range(1, 21)


def plan_input(binary, scenario, seed, out):
    run = subprocess.run([binary, "plan", str(SCENARIOS / f"{scenario}.yaml"), "--planner", "bboe", "--seed", str(seed),
                          "--time-limit", "30", "--out", str(out)], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"bboe plan {scenario} --seed {seed} failed ({run.returncode}): {run.stdout.strip()} {run.stderr.strip()}")


def path_of(solution):
    """What a re-plan must reproduce: the path and its recorded figures, not the timings."""
    return {k: solution.get(k) for k in ("scenario", "system", "seed", "start", "segments", "cost", "travel_time_s")}


def stale_inputs(binary):
    """The inputs today's binary would not write, by name."""
    stale = []
    with tempfile.TemporaryDirectory() as tmp:
        for stored in sorted(INPUTS.glob("*.json")):
            scenario, seed = stored.stem.rsplit("_seed", 1)
            fresh = pathlib.Path(tmp) / stored.name
            plan_input(binary, scenario, int(seed), fresh)
            if path_of(json.loads(fresh.read_text())) != path_of(json.loads(stored.read_text())):
                stale.append(stored.name)
    return stale


def main():
    binary = sys.argv[1]
    if sys.argv[2:] == ["--check"]:
        stale = stale_inputs(binary)
        if stale:
            print(f"{len(stale)} inputs are not what {binary} plans: {', '.join(stale)}; rerun {sys.argv[0]} {binary}")
            return 1
        print(f"every input of {INPUTS} is what {binary} plans")
        return 0
    INPUTS.mkdir(parents=True, exist_ok=True)
    for old in INPUTS.glob("*.json"):
        old.unlink()
    for scenario in SHIPPED:
        for seed in SEEDS:
            plan_input(binary, scenario, seed, INPUTS / f"{scenario}_seed{seed}.json")
    print(f"{len(SHIPPED) * len(SEEDS)} inputs in {INPUTS}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
