#!/usr/bin/python3
"""side_by_side.py on made-up runs: columns, row matching, success over all trials, times
over successful ones, and the BBoE/GBRRT ratio within each implementation."""

import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "report"))
import side_by_side  # noqa: E402
from results_data import Run  # noqa: E402

BBOE = {"N": 5, "k_bias": 0.85}
GBRRT40 = {"propagations": 40}


def run(experiment, planner, params, solved, time, cost=100.0):
    return Run(experiment, planner, planner, params, solved, time, cost if solved else None)


PUBLISHED = {"from_logs": {"hard": {
    "BBoE": {"trials": 50, "successes": 50, "mean_time_s": 0.2, "median_time_s": 0.1, "mean_cost": 170.0},
    "GBRRT-MC": {"trials": 50, "successes": 49, "mean_time_s": 0.4, "median_time_s": 0.2, "mean_cost": 160.0}}}}


class SideBySideTest(unittest.TestCase):
    def test_columns_of_scenario_labels(self):
        self.assertEqual(side_by_side.column_of("unicycle"), "unicycle")
        self.assertEqual(side_by_side.column_of("very_hard_47131"), "very_hard")
        self.assertEqual(side_by_side.column_of("hard_46131"), "hard")
        self.assertIsNone(side_by_side.column_of("corridor_3"))
        self.assertEqual(side_by_side.column_of("quadrotor_narrow"), "quadrotor")

    def test_rows_tell_configurations_apart(self):
        plain = run("hard_1", "bboe", BBOE, True, 0.1)
        official = run("hard_1", "bboe_official", BBOE, True, 0.1)
        self.assertTrue(side_by_side.matches(plain, "bboe", {}))
        self.assertFalse(side_by_side.matches(official, "bboe", {}))
        self.assertTrue(side_by_side.matches(official, "bboe_official", {}))
        self.assertFalse(side_by_side.matches(run("hard_1", "gbrrt", {"propagations": 10}, True, 1), "gbrrt", GBRRT40))

    def test_table_counts_failures_in_success_only_and_gives_both_ratios(self):
        runs = [run("hard_1", "bboe", BBOE, True, 0.1), run("hard_2", "bboe", BBOE, True, 0.3),
                run("hard_1", "bboe", BBOE, False, 5.0),
                run("hard_1", "gbrrt", GBRRT40, True, 0.8), run("hard_2", "gbrrt", GBRRT40, True, 0.8)]
        text = side_by_side.build(runs, PUBLISHED)
        bboe_row = next(line for line in text.splitlines() if line.startswith("| Hard tier | BBoE | bboe |"))
        self.assertIn("67 % (2/3)", bboe_row)
        self.assertIn("0.200 / 0.200", bboe_row)  # the 5 s failure is not in the mean
        self.assertIn("100 % (50/50)", bboe_row)
        ratio_row = next(line for line in text.splitlines() if line.startswith("| Hard tier | 0."))
        self.assertIn("| 0.25 |", ratio_row)   # ours: 0.2 / 0.8
        self.assertIn("| 0.50 |", ratio_row)   # theirs: 0.2 / 0.4
        self.assertIn("| no | - |", ratio_row)  # 0.25 against 0.50: same side, 0.25 apart
        # The official code rerun here, where given, decides the verdict.
        rerun = {"from_logs": {"hard": {
            "BBoE": {"trials": 50, "successes": 50, "mean_time_s": 0.5, "median_time_s": 0.4, "mean_cost": 1.0},
            "GBRRT-MC": {"trials": 50, "successes": 50, "mean_time_s": 0.4, "median_time_s": 0.3, "mean_cost": 1.0}}}}
        text = side_by_side.build(runs, PUBLISHED, rerun)
        ratio_row = next(line for line in text.splitlines() if line.startswith("| Hard tier | 0."))
        self.assertIn("| 1.25 | no | - |", ratio_row)
        self.assertIn("| 100 % (50/50) | 0.500 / 0.400 |", next(l for l in text.splitlines() if l.startswith("| Hard tier | BBoE | bboe |")))

    def test_kinodynamic_columns_compare_with_plain_gbrrt_at_seven_trials(self):
        published = {"from_logs": {"car_with_trailer": {
            "BBoE": {"trials": 50, "successes": 50, "mean_time_s": 0.7, "median_time_s": 0.5, "mean_cost": 41.9},
            "GBRRT": {"trials": 50, "successes": 50, "mean_time_s": 1.4, "median_time_s": 0.9, "mean_cost": 50.9}}}}
        runs = [run("car_with_trailer", "bboe", BBOE, True, 0.3), run("car_with_trailer", "gbrrt", {"propagations": 7}, True, 0.1),
                run("car_with_trailer", "gbrrt", GBRRT40, True, 9.0)]  # 40 trials is not this column's GBRRT
        text = side_by_side.build(runs, published)
        self.assertIn("| Car with trailer | GBRRT | gbrrt[propagations=7] |", text)
        ratio_row = next(line for line in text.splitlines() if line.startswith("| Car with trailer | 3."))
        self.assertIn("| 0.50 | - | no | - |", ratio_row)  # ours 0.3 / 0.1 = 3.00, theirs 0.5


    def test_search_effort_compares_forward_tree_sizes_within_each_implementation(self):
        runs = [Run("treaded", "bboe_official", "bboe_official", BBOE, True, 0.2, 50.0, forward_tree_size=n) for n in (400, 500, 900)]
        runs += [Run("treaded", "gbrrt", "gbrrt", {"propagations": 7}, True, 0.1, 60.0, forward_tree_size=n) for n in (1000, 1200)]
        rerun = {"from_logs": {"treaded": {
            "BBoE": {"trials": 50, "successes": 50, "mean_time_s": 0.3, "median_time_s": 0.3, "mean_cost": 1.0, "median_forward_nodes": 450},
            "GBRRT": {"trials": 50, "successes": 50, "mean_time_s": 0.2, "median_time_s": 0.2, "mean_cost": 1.0, "median_forward_nodes": 900}}}}
        ratio_row = next(l for l in side_by_side.build(runs, {"from_logs": {}}, rerun).splitlines() if l.startswith("| Treaded vehicle | -"))
        self.assertTrue(ratio_row.rstrip().endswith("| 0.45; 0.50 |"), ratio_row)  # 500 / 1100, 450 / 900

    def test_an_official_row_we_did_not_run_still_shows(self):
        text = side_by_side.build([run("hard_1", "gbrrt", GBRRT40, True, 0.8)], PUBLISHED)
        self.assertIn("| Hard tier | BBoE | bboe not run here | - | - | - | 100 % (50/50) |", text)

    def test_agreement_needs_the_same_side_of_one_and_ratios_within_the_tolerance(self):
        self.assertEqual(side_by_side.agrees(0.60, 0.50), "yes")
        self.assertEqual(side_by_side.agrees(0.70, 0.50), "no")    # 0.20 apart
        self.assertEqual(side_by_side.agrees(1.05, 0.95), "no")    # either side of 1
        self.assertEqual(side_by_side.agrees(1.30, 1.20), "yes")   # behind alike
        self.assertEqual(side_by_side.agrees(float("nan"), 0.5), "-")

    def test_kinodynamic_costs_show_the_duration_beside_the_length(self):
        runs = [Run("treaded", "bboe", "bboe", BBOE, True, 0.2, 50.0, travel_time=30.0),
                Run("treaded", "gbrrt", "gbrrt", {"propagations": 7}, True, 0.1, 60.0, travel_time=40.0)]
        text = side_by_side.build(runs, {"from_logs": {}})
        self.assertIn("| 50.0 m, 30.0 s |", next(l for l in text.splitlines() if l.startswith("| Treaded vehicle | BBoE | bboe |")))
        # The official code rerun here, for a kinodynamic column, is read under its GBRRT row.
        rerun = {"from_logs": {"treaded": {
            "BBoE": {"trials": 50, "successes": 50, "mean_time_s": 0.3, "median_time_s": 0.3, "mean_cost": 1.0},
            "GBRRT": {"trials": 50, "successes": 50, "mean_time_s": 0.2, "median_time_s": 0.2, "mean_cost": 1.0}}}}
        ratio_row = next(l for l in side_by_side.build(runs, {"from_logs": {}}, rerun).splitlines() if l.startswith("| Treaded vehicle | 2."))
        self.assertIn("| - | 1.50 | no | - |", ratio_row)  # ours 2.00 against 1.50 here: behind alike, 0.5 apart

    def test_db_rrt_c_is_counted_at_the_meeting_and_at_the_closed_seam(self):
        params = {"goal_bias": 0.05, "theta": 0.1, "delta_disc": 1.0}
        runs = [Run("quadrotor_narrow", "db_rrt_c", "db_rrt_c", params, True, 2.0, 80.0, time_to_first_connection=1.0),
                Run("quadrotor_narrow", "db_rrt_c", "db_rrt_c", params, False, 5.0, None, time_to_first_connection=3.0),
                Run("quadrotor_narrow", "db_rrt_c", "db_rrt_c", params, False, 5.0, None)]
        published = {"from_logs": {"quadrotor": {
            "Db-RRT-C": {"trials": 50, "successes": 24, "mean_time_s": 3.074, "median_time_s": 3.095, "mean_cost": 143.079}}}}
        text = side_by_side.build(runs, published)
        row = next(l for l in text.splitlines() if l.startswith("| Quadrotor (3-D) | 67 %"))
        # Met in 2 of 3 (at 1 s and 3 s), closed and validated in 1 of 3, beside the official 24 of 50.
        self.assertEqual(row, "| Quadrotor (3-D) | 67 % (2/3) | 2.000 / 2.000 | 33 % (1/3) | 48 % (24/50) | 3.074 / 3.095 |")
        # A database written before the column existed says nothing about meetings: no rate, not 0 %.
        old = [Run("quadrotor_narrow", "db_rrt_c", "db_rrt_c", params, True, 2.0, 80.0, time_to_first_connection=float("nan"))]
        old_text = side_by_side.build(old, published)
        old_row = old_text[old_text.index("trees met (seam open)"):].splitlines()[2]
        self.assertEqual(old_row, "| Quadrotor (3-D) | - | - / - | 100 % (1/1) | 48 % (24/50) | 3.074 / 3.095 |")


if __name__ == "__main__":
    unittest.main()
