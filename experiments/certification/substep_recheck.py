#!/usr/bin/python3
"""An independent re-check of solutions between their steps: each step is re-integrated in
SUB_STEPS RK4 sub-steps of the same constant control (the exact flow, up to RK4's error), and the
footprint tested at every sub-step against every obstacle and the world's bounds. A model that
integrates with Euler (dynobench's types) defines its states only: between two, each state
component moves linearly in time, so there the sub-steps interpolate the two states. It shares no
code with the planners or the validator: the dynamics, footprints and geometry are written
here again from the model files, in plain floating point.

    experiments/certification/substep_recheck.py SCENARIO.yaml SOLUTION.json [SOLUTION.json ...]

Prints one line per solution and exits 1 when any sub-step state collides. Systems:
diff_drive, unicycle and car_with_trailer (and their dynobench types).
"""
import json
import math
import pathlib
import sys

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
SUB_STEPS = 20
DYNOBENCH_TYPES = {"unicycle1_v0": "diff_drive", "unicycle2_v0": "unicycle", "car1_v0": "car_with_trailer"}


def box(cx, cy, yaw, length, width):
    c, s = math.cos(yaw), math.sin(yaw)
    return [(cx + c * a - s * b, cy + s * a + c * b)
            for a, b in [(-length / 2, -width / 2), (length / 2, -width / 2), (length / 2, width / 2), (-length / 2, width / 2)]]


class Robot:
    """Dynamics x' = f(x, u) and the footprint's convex bodies, from the model file."""

    def __init__(self, name, model):
        self.name = name
        self.model = model
        self.length, self.width = model["size"]
        if name == "car_with_trailer":
            self.trailer_length, self.trailer_width = model["size_trailer"]
            self.wheelbase = model["l"]
            self.hitch = model["hitch_lengths"][0]

    def derivative(self, x, u):
        if self.name == "diff_drive":
            return [u[0] * math.cos(x[2]), u[0] * math.sin(x[2]), u[1]]
        if self.name == "unicycle":
            return [x[3] * math.cos(x[2]), x[3] * math.sin(x[2]), x[4], u[0], u[1]]
        v = u[0]
        return [v * math.cos(x[2]), v * math.sin(x[2]), v / self.wheelbase * math.tan(u[1]),
                v / self.hitch * math.sin(x[2] - x[3])]

    def bodies(self, x):
        car = box(x[0], x[1], x[2], self.length, self.width)
        if self.name != "car_with_trailer":
            return [car]
        tx, ty = x[0] - self.hitch * math.cos(x[3]), x[1] - self.hitch * math.sin(x[3])
        return [car, box(tx, ty, x[3], self.trailer_length, self.trailer_width)]


def step(robot, x, u, h, euler):
    def add(a, b, k):
        return [a[i] + k * b[i] for i in range(len(a))]
    k1 = robot.derivative(x, u)
    if euler:
        return add(x, k1, h)
    k2 = robot.derivative(add(x, k1, h / 2), u)
    k3 = robot.derivative(add(x, k2, h / 2), u)
    k4 = robot.derivative(add(x, k3, h), u)
    return [x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(len(x))]


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def segments_meet(p, q, r, s):
    d1, d2, d3, d4 = cross(r, s, p), cross(r, s, q), cross(p, q, r), cross(p, q, s)
    if ((d1 > 0) != (d2 > 0) or d1 == 0 or d2 == 0) and ((d3 > 0) != (d4 > 0) or d3 == 0 or d4 == 0):
        if d1 == d2 == 0:  # collinear: overlap of the projections
            return (min(p[0], q[0]) <= max(r[0], s[0]) and min(r[0], s[0]) <= max(p[0], q[0]) and
                    min(p[1], q[1]) <= max(r[1], s[1]) and min(r[1], s[1]) <= max(p[1], q[1]))
        return True
    return False


def inside_polygon(point, polygon):
    """Even-odd ray cast; points on the boundary are caught by the edge test instead."""
    x, y = point
    inside = False
    for i in range(len(polygon)):
        (x0, y0), (x1, y1) = polygon[i], polygon[(i + 1) % len(polygon)]
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            inside = not inside
    return inside


def polygon_hits_body(polygon, body):
    n, m = len(polygon), len(body)
    if any(segments_meet(polygon[i], polygon[(i + 1) % n], body[j], body[(j + 1) % m]) for i in range(n) for j in range(m)):
        return True
    return inside_polygon(body[0], polygon) or inside_polygon(polygon[0], body)


def circle_hits_body(center, radius, body):
    if inside_polygon(center, body):
        return True
    for j in range(len(body)):
        (ax, ay), (bx, by) = body[j], body[(j + 1) % len(body)]
        dx, dy = bx - ax, by - ay
        t = max(0.0, min(1.0, ((center[0] - ax) * dx + (center[1] - ay) * dy) / (dx * dx + dy * dy)))
        if math.hypot(ax + t * dx - center[0], ay + t * dy - center[1]) <= radius:
            return True
    return False


class World:
    def __init__(self, environment):
        self.min = environment["min"]
        self.max = environment["max"]
        self.polygons, self.circles = [], []
        for o in environment.get("obstacles") or []:
            if o["type"] == "box":
                (cx, cy), (w, h) = o["center"], o["size"]
                self.polygons.append(box(cx, cy, 0.0, w, h))
            elif o["type"] == "polygon":
                self.polygons.append([tuple(v) for v in o["vertices"]])
            elif o["type"] == "circle":
                self.circles.append((tuple(o["center"]), o["radius"]))
            else:
                sys.exit(f"obstacle type {o['type']}: not re-checked here")

        self.boxes = [bounding_box(p) for p in self.polygons]
        self.circle_boxes = [(c[0] - r, c[1] - r, c[0] + r, c[1] + r) for c, r in self.circles]

    def collides(self, body):
        if any(not (self.min[0] <= x <= self.max[0] and self.min[1] <= y <= self.max[1]) for x, y in body):
            return True
        near = bounding_box(body)
        return (any(overlap(near, b) and polygon_hits_body(p, body) for p, b in zip(self.polygons, self.boxes)) or
                any(overlap(near, b) and circle_hits_body(c, r, body) for (c, r), b in zip(self.circles, self.circle_boxes)))


def bounding_box(points):
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    return min(xs), min(ys), max(xs), max(ys)


def overlap(a, b):
    return a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]


def load_problem(scenario_path):
    scenario = yaml.safe_load(pathlib.Path(scenario_path).read_text())
    robot_type = scenario["robots"][0]["type"]
    name = DYNOBENCH_TYPES.get(robot_type, robot_type)
    if name not in ("diff_drive", "unicycle", "car_with_trailer"):
        sys.exit(f"{scenario_path}: robots[0].type: {robot_type} is not re-checked here")
    model = yaml.safe_load((ROOT / "systems" / "models" / f"{name}.yaml").read_text())
    euler = robot_type in DYNOBENCH_TYPES or model.get("integrator") == "euler"
    return Robot(name, model), World(scenario["environment"]), euler


def recheck(robot, world, euler, solution):
    """The sub-step states that collide, as (segment, step, state), and the steps re-checked."""
    dt = solution["dt"]
    x, k, found = list(solution["start"]), 0, []
    for index, segment in enumerate(solution["segments"]):
        u = segment["control"]
        for _ in range(round(segment["duration"] / dt)):
            end = step(robot, x, u, dt, euler)
            y = list(x)
            for j in range(1, SUB_STEPS):
                if euler:
                    y = [a + j / SUB_STEPS * (b - a) for a, b in zip(x, end)]
                else:
                    y = step(robot, y, u, dt / SUB_STEPS, False)
                if any(world.collides(b) for b in robot.bodies(y)):
                    found.append((index, k, y))
            x = end
            k += 1
    return found, k


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    robot, world, euler = load_problem(sys.argv[1])
    failed = 0
    for path in sys.argv[2:]:
        solution = json.loads(pathlib.Path(path).read_text())
        if not solution.get("solved"):
            print(f"{path}: not solved, nothing to re-check")
            continue
        found, steps = recheck(robot, world, euler, solution)
        failed += bool(found)
        where = ""
        if found:
            segment, k, y = found[0]
            where = f", first between steps {k} and {k + 1} (segment {segment}) at ({y[0]:.4f}, {y[1]:.4f})"
        print(f"{path}: {len(found)} of {steps * (SUB_STEPS - 1)} sub-step states collide{where}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
