#!/usr/bin/python3
"""Where a diff_drive solution's motion collides between the steps its planner and the validator
check: each step is re-integrated in 20 sub-steps (RK4, the same constant control) and the box
footprint tested against every convex obstacle (separating axes). The smoother samples a path
at other instants than its input did, so such a stretch is why it returns an input unchanged.

    experiments/smoothing/between_steps.py SCENARIO.yaml SOLUTION.json
"""
import json
import math
import pathlib
import sys

import yaml

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from path_lower_bound import ROOT, obstacle_vertices  # noqa: E402

SUB_STEPS = 20


def footprint(x, length, width):
    c, s = math.cos(x[2]), math.sin(x[2])
    return [(x[0] + c * a - s * b, x[1] + s * a + c * b)
            for a, b in [(-length / 2, -width / 2), (length / 2, -width / 2), (length / 2, width / 2), (-length / 2, width / 2)]]


def overlap(p, q):
    """Convex polygons touch or overlap (no separating axis)."""
    for poly in (p, q):
        for i in range(len(poly)):
            (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % len(poly)]
            axis = (y0 - y1, x1 - x0)
            a = [v[0] * axis[0] + v[1] * axis[1] for v in p]
            b = [v[0] * axis[0] + v[1] * axis[1] for v in q]
            if max(a) < min(b) or max(b) < min(a):
                return False
    return True


def step(x, u, h):
    def f(y):
        return [u[0] * math.cos(y[2]), u[0] * math.sin(y[2]), u[1]]
    k1 = f(x)
    k2 = f([x[i] + h / 2 * k1[i] for i in range(3)])
    k3 = f([x[i] + h / 2 * k2[i] for i in range(3)])
    k4 = f([x[i] + h * k3[i] for i in range(3)])
    return [x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(3)]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    scenario = yaml.safe_load(pathlib.Path(sys.argv[1]).read_text())
    solution = json.loads(pathlib.Path(sys.argv[2]).read_text())
    robot = scenario["robots"][0]["type"]
    if solution["system"] != "diff_drive":
        sys.exit(f"{sys.argv[2]}: system: only diff_drive's motion is re-integrated here, not {solution['system']}")
    model = yaml.safe_load((ROOT / "systems" / "models" / f"{robot}.yaml").read_text())
    length, width = model["size"]
    obstacles = [obstacle_vertices(o).tolist() for o in scenario["environment"].get("obstacles", [])]
    dt = solution["dt"]
    x, k, found = solution["start"], 0, 0
    for index, segment in enumerate(solution["segments"]):
        for _ in range(round(segment["duration"] / dt)):
            y = list(x)
            for _ in range(SUB_STEPS - 1):
                y = step(y, segment["control"], dt / SUB_STEPS)
                if any(overlap(footprint(y, length, width), o) for o in obstacles):
                    found += 1
                    if found <= 3:
                        print(f"collides between steps {k} and {k + 1} (segment {index}) at "
                              f"({y[0]:.4f}, {y[1]:.4f}, {y[2]:.4f})")
            x = step(x, segment["control"], dt)
            k += 1
    print(f"{found} of {k * (SUB_STEPS - 1)} sub-step states collide")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
