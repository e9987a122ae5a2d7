#!/usr/bin/python3
"""Tests for generate_tiers.py: the golden world, the committed tier files, counts, clearances."""

import contextlib
import io
import os
import re
import shutil
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import generate_tiers as gt  # noqa: E402

SCENARIOS = os.path.join(HERE, "..", "scenarios", "official")
TIERS_DIR = os.path.join(SCENARIOS, "tiers")
UNICYCLE_WORLD = os.path.join(SCENARIOS, "unicycle.yaml")

_NUM = r"(-?[0-9][0-9.eE+-]*)"
_CIRCLE = re.compile(r"^\s*- \{type: circle, center: \[%s, %s\], radius: %s\}\s*$" % (_NUM, _NUM, _NUM))
_BOX = re.compile(r"^\s*- \{type: box, center: \[%s, %s\], size: \[%s, %s\]\}\s*$"
                  % (_NUM, _NUM, _NUM, _NUM))
_START = re.compile(r"^\s*start: \[%s, %s, %s\]\s*$" % (_NUM, _NUM, _NUM))
_GOAL = re.compile(r"^\s*goal: \[%s, %s, %s\]\s*$" % (_NUM, _NUM, _NUM))
_TOL = re.compile(r"^goal_tolerance: \{position: %s\}\s*$" % _NUM)


def parse_scenario(path):
    """Obstacles (as gt.obstacles() returns them), start, goal and goal radius of a file.

    Any line under 'obstacles:' that is neither form fails, so a format drift cannot hide.
    """
    obstacles, start, goal, tol = [], None, None, None
    in_obstacles = False
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if line.lstrip().startswith("#"):
                continue
            if line.strip() == "obstacles:":
                in_obstacles = True
                continue
            if in_obstacles and line.lstrip().startswith("- {type:"):
                m = _CIRCLE.match(line)
                if m:
                    obstacles.append(("circle", tuple(float(g) for g in m.groups())))
                    continue
                m = _BOX.match(line)
                if m:
                    obstacles.append(("box", tuple(float(g) for g in m.groups())))
                    continue
                raise ValueError("%s: unparsed obstacle line %r" % (path, line))
            in_obstacles = False
            for rx, key in ((_START, "start"), (_GOAL, "goal"), (_TOL, "tol")):
                m = rx.match(line)
                if m:
                    vals = tuple(float(g) for g in m.groups())
                    if key == "start":
                        start = vals
                    elif key == "goal":
                        goal = vals
                    else:
                        tol = vals[0]
    return obstacles, start, goal, tol


def tier_files():
    for tier in gt.TIERS:
        for seed in gt.CURATED_ENV_SEEDS[tier]:
            yield tier, seed, os.path.join(TIERS_DIR, gt.file_name(tier, seed))


def matches_rounded(generated, transcribed, places):
    """True if generated, rounded as the source printed it, equals transcribed to 1e-9."""
    if len(generated) != len(transcribed):
        return False
    for (gk, gv), (tk, tv) in zip(generated, transcribed):
        if gk != tk or len(gv) != len(tv):
            return False
        if any(abs(round(a, places) - b) > 1e-9 for a, b in zip(gv, tv)):
            return False
    return True


class GoldenTest(unittest.TestCase):
    """compare_unicycle.py says its fixed world is Hard at env seed 46131."""

    # compare_unicycle.py prints every obstacle number with 4 decimals.
    PLACES = 4

    def setUp(self):
        self.world, self.start, self.goal, self.tol = parse_scenario(UNICYCLE_WORLD)

    def test_hard_46131_is_the_fixed_unicycle_world(self):
        generated = gt.obstacles("hard", 46131)
        self.assertEqual(len(self.world), 58)
        self.assertEqual([k for k, _ in generated], [k for k, _ in self.world])
        for i, ((_, gv), (_, tv)) in enumerate(zip(generated, self.world)):
            for a, b in zip(gv, tv):
                self.assertAlmostEqual(round(a, self.PLACES), b, delta=1e-9,
                                       msg="obstacle %d: %r vs %r" % (i, gv, tv))

    def test_golden_comparison_discriminates(self):
        # A neighbouring seed or another tier must not pass the same comparison.
        self.assertTrue(matches_rounded(gt.obstacles("hard", 46131), self.world, self.PLACES))
        self.assertFalse(matches_rounded(gt.obstacles("hard", 46130), self.world, self.PLACES))
        self.assertFalse(matches_rounded(gt.obstacles("very_hard", 47131), self.world, self.PLACES))

    def test_start_goal_tolerance_are_the_tiers(self):
        self.assertEqual(self.start, gt.START)
        self.assertEqual(self.goal, gt.GOAL)
        self.assertEqual(self.tol, gt.GOAL_RADIUS)


class CommittedFilesTest(unittest.TestCase):

    def test_committed_files_equal_fresh_generation(self):
        self.assertEqual(gt.check_all(TIERS_DIR), [])
        self.assertEqual(gt.main(["--check", TIERS_DIR]), 0)

    def test_check_reports_changed_and_missing_files(self):
        tmp = tempfile.mkdtemp()
        try:
            gt.write_all(tmp)
            self.assertEqual(gt.check_all(tmp), [])
            changed = os.path.join(tmp, gt.file_name("medium", 1861))
            with open(changed, encoding="utf-8") as f:
                text = f.read()
            with open(changed, "w", encoding="utf-8") as f:
                f.write(text.replace("radius: ", "radius: 1", 1))
            os.remove(os.path.join(tmp, gt.file_name("easy", 860)))
            bad = gt.check_all(tmp)
            self.assertEqual(sorted(bad), ["easy_860.yaml (missing)", "medium_1861.yaml (differs)"])
            with contextlib.redirect_stderr(io.StringIO()) as err:
                self.assertEqual(gt.main(["--check", tmp]), 1)
            self.assertIn("medium_1861.yaml", err.getvalue())
        finally:
            shutil.rmtree(tmp)

    def test_committed_files_parse_to_generated_values(self):
        for tier, seed, path in tier_files():
            parsed, start, goal, tol = parse_scenario(path)
            self.assertEqual(parsed, gt.obstacles(tier, seed), path)
            self.assertEqual((start, goal, tol), (gt.START, gt.GOAL, gt.GOAL_RADIUS), path)


class CountsTest(unittest.TestCase):

    def test_counts_within_configuration(self):
        for tier, seed, path in tier_files():
            _, n_circ, n_rect, _, _ = gt.TIERS[tier]
            parsed, _, _, _ = parse_scenario(path)
            circles = sum(1 for k, _ in parsed if k == "circle")
            boxes = sum(1 for k, _ in parsed if k == "box")
            self.assertEqual(len(parsed), circles + boxes)
            # Official creation order: every circle before every rectangle.
            self.assertEqual([k for k, _ in parsed], ["circle"] * circles + ["box"] * boxes, path)
            _, _, circles_given_up, boxes_given_up = gt.generate(tier, seed)
            # A shortfall is allowed only for slots whose 500 attempts all failed.
            self.assertEqual(circles + circles_given_up, n_circ, path)
            self.assertEqual(boxes + boxes_given_up, n_rect, path)

    def test_sizes_and_centres_within_draw_ranges(self):
        for tier, seed, path in tier_files():
            _, _, _, (cr_min, cr_max), (rw_min, rw_max) = gt.TIERS[tier]
            lo, hi = gt.MARGIN, gt.ENV_SIZE - gt.MARGIN
            for kind, v in parse_scenario(path)[0]:
                if kind == "circle":
                    x, y, r = v
                    self.assertTrue(cr_min <= r <= cr_max, (path, v))
                    self.assertTrue(lo + r <= x <= hi - r and lo + r <= y <= hi - r, (path, v))
                else:
                    x, y, w, h = v
                    self.assertTrue(rw_min <= w <= rw_max and rw_min <= h <= rw_max, (path, v))
                    self.assertTrue(lo + w / 2 <= x <= hi - w / 2, (path, v))
                    self.assertTrue(lo + h / 2 <= y <= hi - h / 2, (path, v))


class ClearanceTest(unittest.TestCase):

    def assert_clear(self, path):
        sx, sy = gt.START[:2]
        ux, uy = gt.GOAL[:2]
        for kind, v in parse_scenario(path)[0]:
            for px, py in ((sx, sy), (ux, uy)):
                if kind == "circle":
                    x, y, r = v
                    # r + goal radius + 2 from the start or goal point.
                    self.assertGreaterEqual((x - px) ** 2 + (y - py) ** 2, (r + 4.0) ** 2, (path, v))
                else:
                    x, y, w, h = v
                    # Half side + goal radius + 1 on at least one axis.
                    self.assertTrue(abs(px - x) >= w / 2 + 3.0 or abs(py - y) >= h / 2 + 3.0,
                                    (path, v))

    def test_tier_files_respect_clearance(self):
        for _, _, path in tier_files():
            self.assert_clear(path)

    def test_unicycle_world_respects_clearance(self):
        self.assert_clear(UNICYCLE_WORLD)

    def test_clearance_predicates_reject_blocking_obstacles(self):
        self.assertFalse(gt.circle_clear(30.0, 90.0 - 7.9, 4.0))
        self.assertTrue(gt.circle_clear(30.0, 90.0 - 8.0, 4.0))
        self.assertFalse(gt.box_clear(79.0 + 6.9, 5.0, 8.0, 8.0))
        self.assertTrue(gt.box_clear(79.0 + 7.0, 5.0, 8.0, 8.0))


if __name__ == "__main__":
    unittest.main()
