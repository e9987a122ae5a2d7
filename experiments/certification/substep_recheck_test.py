#!/usr/bin/python3
"""Issue 27's bar as a test: every stored bboe solution of the shipped diff_drive, unicycle and
car scenarios (experiments/smoothing/inputs/, seeds 1-20, which
Smoothing.StoredInputsAreWhatTodaysPlanWrites keeps equal to what today's `bboe plan` writes) is
clear of obstacles at every one of 20 sub-steps per step. The re-check must also be able to
fail: three solutions planned before the continuous check, kept in tests/data/certification/,
clip obstacles between their steps; it must find each of them, and `bboe validate` must refuse
each one between two steps.

    experiments/certification/substep_recheck_test.py BBOE_BINARY
"""
import functools
import json
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from substep_recheck import ROOT, load_problem, recheck  # noqa: E402

SHIPPED = ["easy", "medium", "hard", "very_hard", "unicycle", "car_with_trailer"]
INPUTS = ROOT / "experiments" / "smoothing" / "inputs"
STEP_CHECKED = ROOT / "tests" / "data" / "certification"


@functools.lru_cache(maxsize=None)
def problem(scenario):
    return load_problem(ROOT / "experiments" / "scenarios" / f"{scenario}.yaml")


def collisions(scenario, path):
    found, _ = recheck(*problem(scenario), json.loads(path.read_text()))
    return found


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    failures = []
    for scenario in SHIPPED:
        inputs = sorted(INPUTS.glob(f"{scenario}_seed*.json"))
        if len(inputs) != 20:
            failures.append(f"{scenario}: {len(inputs)} stored inputs, expected 20 (seeds 1-20)")
        colliding = [p.name for p in inputs if collisions(scenario, p)]
        print(f"{scenario}: {len(colliding)} of {len(inputs)} solutions collide between steps")
        failures += [f"{name} collides between steps" for name in colliding]
    for path in sorted(STEP_CHECKED.glob("*_step_checked.json")):
        scenario = path.stem.rsplit("_seed", 1)[0]
        found = len(collisions(scenario, path))
        print(f"{path.name} (planned with step-only checks): {found} sub-step states collide")
        if not found:
            failures.append(f"{path.name}: the re-check no longer finds its known collision")
        verdict = subprocess.run([sys.argv[1], "validate", str(ROOT / "experiments" / "scenarios" / f"{scenario}.yaml"),
                                  str(path)], capture_output=True, text=True)
        print(f"  bboe validate: exit {verdict.returncode}: {verdict.stdout.strip()} {verdict.stderr.strip()}")
        if verdict.returncode == 0 or "collision between steps" not in verdict.stdout + verdict.stderr:
            failures.append(f"{path.name}: bboe validate does not refuse it between two steps")
    for failure in failures:
        print(f"FAIL: {failure}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
