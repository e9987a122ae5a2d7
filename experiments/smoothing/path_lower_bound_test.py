"""Checks of the disc lower bound against worlds whose shortest paths are known."""
import math
import pathlib
import sys

import yaml

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import path_lower_bound  # noqa: E402


def scenario(tmp_path, obstacles, start=(1.0, 5.0), goal=(9.0, 5.0), tolerance=0.0):
    text = {"environment": {"min": [0, 0], "max": [10, 10], "obstacles": obstacles},
            "robots": [{"type": "diff_drive", "start": [*start, 0.0], "goal": [*goal, 0.0]}],
            "goal_tolerance": {"position": tolerance}}
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(text))
    return path


def test_an_empty_world_gives_the_straight_line_minus_the_tolerance(tmp_path):
    bound, distance, radius = path_lower_bound.lower_bound(scenario(tmp_path, [], tolerance=0.5))
    assert radius == 0.125  # diff_drive's 0.5 x 0.25 box
    assert math.isclose(distance, 8.0)
    assert math.isclose(bound, 7.5)


def test_a_wall_is_passed_around_its_grown_corner(tmp_path):
    # A 0.2 m thick wall from y = 2 to 8 at x = 5: the disc passes a corner grown by 0.125 m.
    wall = {"type": "box", "center": [5, 5], "size": [0.2, 6]}
    _, distance, radius = path_lower_bound.lower_bound(scenario(tmp_path, [wall]))
    # The true shortest path: tangent from the start to the circle of radius r about the corner
    # (4.9, 8), along it to its top, across, and the mirror image down to the goal. The inscribed
    # 16-gon can only make it shorter, by well under 1 %.
    d = math.hypot(3.9, 3.0)
    tangent = math.sqrt(d * d - radius * radius)
    touch = math.atan2(-3.0, -3.9) - math.acos(radius / d) + 2 * math.pi  # the upper-left tangent point
    exact = 2 * (tangent + radius * (touch - math.pi / 2)) + 0.2
    assert exact * 0.99 < distance <= exact + 1e-9


def test_a_bound_is_never_longer_than_a_valid_path(tmp_path):
    # Two offset walls force a zigzag; a hand-made valid route bounds the shortest from above.
    walls = [{"type": "box", "center": [3, 3.5], "size": [0.2, 7]},
             {"type": "box", "center": [7, 6.5], "size": [0.2, 7]}]
    bound, distance, _ = path_lower_bound.lower_bound(scenario(tmp_path, walls, start=(1, 1), goal=(9, 9)))
    route = [(1, 1), (3, 7.5), (7, 2.5), (9, 9)]
    assert distance <= sum(math.dist(a, b) for a, b in zip(route, route[1:]))
    assert distance > math.dist((1, 1), (9, 9))
