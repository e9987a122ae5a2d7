#!/usr/bin/python3
"""Generate the official BBoE benchmark's curated unicycle worlds as scenario YAML.

Reproduces generate_random_environment() and the curated env seeds of
trial_scripts/compare_difficulty_curated.py in brsrikrishna/bidirectional_bundle_of_edges_BBoE
(MIT, RA-L 2026; commit 9dfbbbccd7c9a635906b46b152cecffe6ea4635b): four difficulty tiers x
10 env seeds, each world drawn from numpy.random.default_rng(env_seed) in the same call order,
with the same rejection tests, so the obstacle lists match the ones the paper's planners saw.
The seeds and tier parameters below are data transcribed from that file; the code is ours.

  generate_tiers.py --out DIR     write DIR/<tier>_<seed>.yaml (40 files)
  generate_tiers.py --check DIR   exit 1 naming any file that differs from a fresh generation
"""

import argparse
import os
import sys

import numpy as np

SOURCE_REPO = "brsrikrishna/bidirectional_bundle_of_edges_BBoE"
SOURCE_FILE = "trial_scripts/compare_difficulty_curated.py"
SOURCE_COMMIT = "9dfbbbccd7c9a635906b46b152cecffe6ea4635b"

# File-name key -> (official tier name, n_circ, n_rect, circle radius range, rectangle side range).
TIERS = {
    "easy": ("Easy", 4, 3, (3, 5), (5, 8)),
    "medium": ("Medium", 22, 18, (4, 7), (7, 12)),
    "hard": ("Hard", 33, 25, (4, 6), (7, 11)),
    "very_hard": ("Very Hard", 36, 27, (4, 6), (7, 10)),
}

CURATED_ENV_SEEDS = {
    "easy": [15795, 860, 76820, 54886, 6265, 82386, 37194, 87498, 44131, 60263],
    "medium": [16795, 1861, 77820, 55886, 7265, 83386, 38194, 88499, 45131, 61265],
    "hard": [17797, 2860, 78820, 56886, 8265, 84387, 39196, 89498, 46131, 62263],
    "very_hard": [18795, 3862, 79820, 57886, 9266, 85390, 40194, 90499, 47131, 63263],
}

START = (30.0, 90.0, 0.0)
GOAL = (79.0, 5.0, 0.0)
GOAL_RADIUS = 2.0
ENV_SIZE = 100
# Negative on purpose in the official code: obstacles may stick out past the walls by up to 3 m.
MARGIN = -3.0
MAX_ATTEMPTS = 500
# SquareEnvironment(100, 100): 0.0125 * (L + B) / 2, and a fixed wall buffer.
OBSTACLE_BUFFER = 0.0125 * (ENV_SIZE + ENV_SIZE) / 2
BOUNDARY_BUFFER = 0.1


# The sums below keep the official left-to-right order (r + goal_radius + 2.0, not r + 4.0):
# a draw within an ulp of the threshold must be accepted or rejected as the official run did.
def circle_clear(cx, cy, r):
    """True when a circle keeps r + goal radius + 2 from both the start and the goal point."""
    for px, py in (START[:2], GOAL[:2]):
        if (cx - px) ** 2 + (cy - py) ** 2 < (r + GOAL_RADIUS + 2.0) ** 2:
            return False
    return True


def box_clear(cx, cy, w, h):
    """True when a rectangle keeps half its side + goal radius + 1 from start and goal on
    at least one axis (the official point_free_of_obstacles test)."""
    for px, py in (START[:2], GOAL[:2]):
        if abs(px - cx) < w / 2.0 + GOAL_RADIUS + 1.0 and \
           abs(py - cy) < h / 2.0 + GOAL_RADIUS + 1.0:
            return False
    return True


def generate(tier, env_seed):
    """Draw one world; returns (circles, boxes, circles_given_up, boxes_given_up).

    circles are (x, y, r), boxes (x, y, w, h) with (x, y) the centre. The *_given_up counts
    are the slots whose 500 attempts were all rejected; the official code silently drops
    such a slot and moves on, so a world can hold fewer obstacles than configured.
    """
    _, n_circ, n_rect, (cr_min, cr_max), (rw_min, rw_max) = TIERS[tier]
    rng = np.random.default_rng(env_seed)
    # Every attempt draws all of its numbers before any test, and the expressions for the
    # bounds are kept in the official form, so the Generator stream and the float results
    # stay bit-identical to the official run.
    circles, circles_given_up = [], 0
    for _ in range(n_circ):
        for _ in range(MAX_ATTEMPTS):
            r = rng.uniform(cr_min, cr_max)
            cx = rng.uniform(MARGIN + r, ENV_SIZE - MARGIN - r)
            cy = rng.uniform(MARGIN + r, ENV_SIZE - MARGIN - r)
            if circle_clear(cx, cy, r):
                circles.append((float(cx), float(cy), float(r)))
                break
        else:
            circles_given_up += 1
    boxes, boxes_given_up = [], 0
    for _ in range(n_rect):
        for _ in range(MAX_ATTEMPTS):
            w = rng.uniform(rw_min, rw_max)
            h = rng.uniform(rw_min, rw_max)
            cx = rng.uniform(MARGIN + w / 2, ENV_SIZE - MARGIN - w / 2)
            cy = rng.uniform(MARGIN + h / 2, ENV_SIZE - MARGIN - h / 2)
            if box_clear(cx, cy, w, h):
                boxes.append((float(cx), float(cy), float(w), float(h)))
                break
        else:
            boxes_given_up += 1
    return circles, boxes, circles_given_up, boxes_given_up


def obstacles(tier, env_seed):
    """The world's obstacles in official creation order (circles, then rectangles).

    Each is ("circle", (x, y, r)) or ("box", (x, y, w, h)).
    """
    circles, boxes, _, _ = generate(tier, env_seed)
    return [("circle", c) for c in circles] + [("box", b) for b in boxes]


def file_name(tier, env_seed):
    return "%s_%d.yaml" % (tier, env_seed)


def _num(v):
    # repr() of a Python float round-trips exactly; integral values keep their ".0".
    return repr(float(v))


def scenario_yaml(tier, env_seed):
    """The scenario file text for one (tier, env_seed)."""
    official_name = TIERS[tier][0]
    lines = [
        "# Official BBoE benchmark unicycle world, tier %s, env seed %d." % (official_name, env_seed),
        "# Reproduces generate_random_environment() with numpy default_rng(%d) from" % env_seed,
        "# %s %s" % (SOURCE_REPO, SOURCE_FILE),
        "# (commit %s, MIT licence)." % SOURCE_COMMIT,
        "# Generated by experiments/official/generate_tiers.py; do not edit by hand.",
        "# Obstacles may extend past the 0..100 walls (the official margin is -3).",
        "name: official_%s_%d" % (tier, env_seed),
        "environment:",
        "  min: [0, 0]",
        "  max: [%d, %d]" % (ENV_SIZE, ENV_SIZE),
        "  obstacle_buffer: %s" % _num(OBSTACLE_BUFFER),
        "  boundary_buffer: %s" % _num(BOUNDARY_BUFFER),
        "  obstacles:",
    ]
    for kind, v in obstacles(tier, env_seed):
        if kind == "circle":
            lines.append("    - {type: circle, center: [%s, %s], radius: %s}"
                         % (_num(v[0]), _num(v[1]), _num(v[2])))
        else:
            lines.append("    - {type: box, center: [%s, %s], size: [%s, %s]}"
                         % (_num(v[0]), _num(v[1]), _num(v[2]), _num(v[3])))
    lines += [
        "robots:",
        "  - type: official_unicycle",
        "    start: [%g, %g, %g]" % START,
        "    goal: [%g, %g, %g]" % GOAL,
        "goal_tolerance: {position: %s}" % _num(GOAL_RADIUS),
    ]
    return "\n".join(lines) + "\n"


def all_scenarios():
    """{file name: text} for every tier and curated seed."""
    return {file_name(t, s): scenario_yaml(t, s) for t in TIERS for s in CURATED_ENV_SEEDS[t]}


def write_all(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    for name, text in all_scenarios().items():
        with open(os.path.join(out_dir, name), "w", encoding="utf-8", newline="\n") as f:
            f.write(text)


def check_all(out_dir):
    """Names of files in out_dir that are missing or differ from a fresh generation."""
    bad = []
    for name, text in all_scenarios().items():
        path = os.path.join(out_dir, name)
        try:
            with open(path, encoding="utf-8", newline="") as f:
                current = f.read()
        except FileNotFoundError:
            bad.append(name + " (missing)")
            continue
        if current != text:
            bad.append(name + " (differs)")
    return bad


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--out", metavar="DIR", help="write the tier scenario files into DIR")
    group.add_argument("--check", metavar="DIR", help="verify DIR against a fresh generation")
    args = parser.parse_args(argv)
    if args.out:
        write_all(args.out)
        return 0
    bad = check_all(args.check)
    for name in bad:
        print(os.path.join(args.check, name), file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
