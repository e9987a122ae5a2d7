#!/usr/bin/python3
"""A lower bound on any valid path's length in a scenario: the shortest path of a disc of the
robot's inner radius (inside every footprint placed at (x, y)) among the obstacles, minus the
goal's position tolerance.

Each convex obstacle is grown by a regular 16-gon inscribed in that disc (a subset of the true
grown obstacle, so the bound stays a bound); the shortest path is then a visibility-graph path
through the grown polygons' corners (scipy's Dijkstra). The world's bounds are ignored, which
only lowers it.

    experiments/smoothing/path_lower_bound.py SCENARIO.yaml [...]
"""
import math
import pathlib
import sys

import numpy as np
import yaml
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import ConvexHull

ROOT = pathlib.Path(__file__).resolve().parents[2]
SIDES = 16
EPS = 1e-9


def obstacle_vertices(obstacle):
    kind = obstacle["type"]
    if kind == "box":
        (cx, cy), (w, h) = obstacle["center"], obstacle["size"]
        return np.array([[cx - w / 2, cy - h / 2], [cx + w / 2, cy - h / 2], [cx + w / 2, cy + h / 2], [cx - w / 2, cy + h / 2]])
    if kind == "polygon":
        return np.array(obstacle["vertices"], dtype=float)
    if kind == "circle":
        (cx, cy), r = obstacle["center"], obstacle["radius"]
        a = np.linspace(0, 2 * math.pi, SIDES, endpoint=False)
        return np.c_[cx + r * np.cos(a), cy + r * np.sin(a)]  # inscribed: inside the circle
    raise SystemExit(f"unknown obstacle type {kind}")


def inner_radius(robot_type):
    model = yaml.safe_load((ROOT / "systems" / "models" / f"{robot_type}.yaml").read_text())
    if model.get("shape") == "circle":
        return float(model["radius"])
    return min(model["size"]) / 2.0


def grown(vertices, radius):
    """Convex hull of the obstacle's hull grown by an inscribed regular polygon, counter-clockwise."""
    a = np.linspace(0, 2 * math.pi, SIDES, endpoint=False)
    disc = radius * np.c_[np.cos(a), np.sin(a)]
    points = (vertices[:, None, :] + disc[None, :, :]).reshape(-1, 2)
    hull = ConvexHull(points)
    return points[hull.vertices]  # scipy orders 2-D hull vertices counter-clockwise


def crosses_interior(a, b, polygon):
    """For segments a[i]-b[i]: does each pass through the open interior of the convex polygon?"""
    edges = np.roll(polygon, -1, axis=0) - polygon
    normals = np.c_[edges[:, 1], -edges[:, 0]]  # outward for counter-clockwise order
    offsets = np.einsum("ij,ij->i", normals, polygon)
    d = b - a
    num = offsets[None, :] - a @ normals.T  # inside: n.(a + t d) < c  <=>  t (n.d) < c - n.a
    den = d @ normals.T
    t_low = np.zeros(len(a))
    t_high = np.ones(len(a))
    with np.errstate(divide="ignore", invalid="ignore"):
        t = num / den
    entering = den < -EPS
    leaving = den > EPS
    parallel_outside = (np.abs(den) <= EPS) & (num <= EPS)
    t_low = np.maximum(t_low, np.where(entering, t, -np.inf).max(axis=1))
    t_high = np.minimum(t_high, np.where(leaving, t, np.inf).min(axis=1))
    return (t_high - t_low > 1e-7) & ~parallel_outside.any(axis=1)


def lower_bound(scenario_path):
    scenario = yaml.safe_load(pathlib.Path(scenario_path).read_text())
    robot = scenario["robots"][0]
    radius = inner_radius(robot["type"])
    polygons = [grown(obstacle_vertices(o), radius) for o in scenario["environment"].get("obstacles", [])]
    start, goal = np.array(robot["start"][:2], float), np.array(robot["goal"][:2], float)
    nodes = [start, goal] + [v for p in polygons for v in p]
    nodes = np.array(nodes)
    # Corners inside another grown obstacle are never on a shortest path.
    free = np.ones(len(nodes), bool)
    for p in polygons:
        edges = np.roll(p, -1, axis=0) - p
        normals = np.c_[edges[:, 1], -edges[:, 0]]
        inside = (nodes @ normals.T < np.einsum("ij,ij->i", normals, p)[None, :] - 1e-9).all(axis=1)
        free &= ~inside
    index = np.flatnonzero(free)
    i, j = np.triu_indices(len(index), k=1)
    a, b = nodes[index[i]], nodes[index[j]]
    visible = np.ones(len(i), bool)
    for p in polygons:
        visible &= ~crosses_interior(a, b, p)
    length = np.linalg.norm(b - a, axis=1)
    n = len(index)
    graph = csr_matrix((np.r_[length[visible], length[visible]], (np.r_[i[visible], j[visible]], np.r_[j[visible], i[visible]])), shape=(n, n))
    distance = dijkstra(graph, indices=0)[1]  # start and goal are nodes 0 and 1 (always free)
    tolerance = float((scenario.get("goal_tolerance") or {}).get("position", 0.0))
    return max(0.0, distance - tolerance), distance, radius


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| scenario | inner radius m | shortest disc path m | lower bound (minus goal tolerance) m |")
    print("|---|---|---|---|")
    for path in sys.argv[1:]:
        bound, distance, radius = lower_bound(path)
        print(f"| {pathlib.Path(path).stem} | {radius:g} | {distance:.2f} | {bound:.2f} |")


if __name__ == "__main__":
    main()
