"""pytest cases of the claims check (verdicts.py, significance.py) and of results_data.py."""

import math
import os
import sqlite3
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "official"))

from official_claims import gbrrt_row, official_claims, published_arms  # noqa: E402
from results_data import group_of, load_runs  # noqa: E402
from significance import (cmh_greater_p, hodges_lehmann_ratio, holm, less_p, mean_ci95, stratified_less_p,  # noqa: E402
                          wilson95)
from verdicts import (CONFIRMED, INCONCLUSIVE, NOT_EVALUATED, NOT_SEPARABLE, REFUTED, Arm, Claim,  # noqa: E402
                      aggregate, compare, judge, rate)


def arm(label, times, budget=10.0):
    """Runs from times; None is a run unsolved at the budget."""
    return Arm.of(label, [(t is not None, t if t is not None else budget, 1.0 + (t or 0.0)) for t in times])


def verdict_of(cell):
    return judge([Claim("test", "one cell", [cell])])[0].cells[0].verdict


def test_ceiling_is_not_separable():
    a, b = arm("a", [0.1] * 20), arm("b", [0.2] * 20)
    assert verdict_of(compare("g", "success", a, b)) == NOT_SEPARABLE
    none_a, none_b = arm("a", [None] * 20), arm("b", [None] * 20)
    assert verdict_of(compare("g", "success", none_a, none_b)) == NOT_SEPARABLE
    assert verdict_of(compare("g", "time", none_a, none_b)) == NOT_SEPARABLE


def test_clear_difference_is_confirmed():
    fast, slow = arm("fast", [0.01 * (i + 1) for i in range(20)]), arm("slow", [1.0 + 0.01 * i for i in range(20)])
    assert verdict_of(compare("g", "time", fast, slow)) == CONFIRMED
    good, bad = arm("good", [0.1] * 20), arm("bad", [0.1] * 4 + [None] * 16)
    assert verdict_of(compare("g", "success", good, bad)) == CONFIRMED


def test_reversed_difference_is_refuted():
    fast, slow = arm("fast", [0.01 * (i + 1) for i in range(20)]), arm("slow", [1.0 + 0.01 * i for i in range(20)])
    assert verdict_of(compare("g", "time", slow, fast)) == REFUTED
    good, bad = arm("good", [0.1] * 20), arm("bad", [0.1] * 4 + [None] * 16)
    assert verdict_of(compare("g", "success", bad, good)) == REFUTED


def test_small_samples_and_overlaps_are_inconclusive():
    # The 2-trial sweep that once "confirmed" BBoE faster than GBRRT from 0.05 s against 0.06 s.
    assert verdict_of(compare("g", "time", arm("bboe", [0.05, 0.05]), arm("gbrrt", [0.06, 0.06]))) == INCONCLUSIVE
    mixed_a = arm("a", [0.1, 0.3, 0.5, 0.7, 0.9] * 4)
    mixed_b = arm("b", [0.2, 0.4, 0.6, 0.8, 1.0] * 4)
    assert verdict_of(compare("g", "time", mixed_a, mixed_b)) == INCONCLUSIVE


def test_failures_count_as_slowest_not_as_missing():
    # a solves 5 of 20, each fast; b solves all 20, each slower. Over solved runs alone a would
    # look faster; censored at the budget, it is the slower one.
    a = arm("a", [0.01] * 5 + [None] * 15)
    b = arm("b", [0.5] * 20)
    assert verdict_of(compare("g", "time", a, b)) == REFUTED


def test_speed_up_factor_is_tested_as_stated():
    a = arm("a", [0.1 + 0.001 * i for i in range(20)])
    b = arm("b", [0.2 + 0.001 * i for i in range(20)])
    assert verdict_of(compare("g", "time", a, b, factor=1.0)) == CONFIRMED
    assert verdict_of(compare("g", "time", a, b, factor=4.0)) == REFUTED  # 2x, not 4x


def test_rate_threshold():
    assert verdict_of(rate("g", arm("none", [None] * 100), 0.05)) == CONFIRMED
    assert verdict_of(rate("g", arm("none", [None] * 20), 0.05)) == INCONCLUSIVE  # 0/20 cannot show < 5 %
    assert verdict_of(rate("g", arm("all", [0.1] * 20), 0.05)) == REFUTED


def test_missing_data_is_not_evaluated_and_claims_aggregate():
    assert compare("g", "time", None, arm("b", [0.1] * 20)).status == NOT_EVALUATED
    assert aggregate([CONFIRMED, NOT_SEPARABLE]) == CONFIRMED
    assert aggregate([NOT_SEPARABLE, NOT_SEPARABLE]) == NOT_SEPARABLE
    assert aggregate([CONFIRMED, REFUTED]) == REFUTED
    assert aggregate([CONFIRMED, INCONCLUSIVE]) == INCONCLUSIVE
    assert aggregate([NOT_EVALUATED]) == NOT_EVALUATED


def test_holm_against_a_worked_example():
    # Holm (1979): p = 0.01, 0.04, 0.03, 0.005 -> 0.03, 0.06, 0.06, 0.02.
    assert holm([0.01, 0.04, 0.03, 0.005]) == pytest.approx([0.03, 0.06, 0.06, 0.02])
    many = [compare("g", "time", arm("fast", [0.01 * (i + 1) for i in range(10)]),
                    arm("slow", [0.055 + 0.01 * i for i in range(10)])) for _ in range(200)]
    alone = verdict_of(compare("g", "time", arm("fast", [0.01 * (i + 1) for i in range(10)]),
                               arm("slow", [0.055 + 0.01 * i for i in range(10)])))
    together = judge([Claim("test", "200 cells", many)])[0].cells[0].verdict
    assert alone == CONFIRMED and together == INCONCLUSIVE  # the correction costs power, as it should


def test_intervals_match_known_values():
    low, high = wilson95(8, 10)  # Wilson (1927) score interval: 0.490, 0.943
    assert low == pytest.approx(0.4902, abs=1e-3) and high == pytest.approx(0.9433, abs=1e-3)
    assert mean_ci95([1.0, 2.0, 3.0]) == pytest.approx(2.4841, abs=1e-3)  # t(0.975, 2) * 1 / sqrt(3)
    assert math.isnan(mean_ci95([1.0]))
    assert less_p([math.inf] * 5, [math.inf] * 5) == 1.0


def make_db(path, rows, budget=10.0):
    con = sqlite3.connect(path)
    con.executescript(f"""
        CREATE TABLE experiments (id INTEGER PRIMARY KEY, name TEXT, timelimit REAL DEFAULT {budget});
        CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY, name TEXT, settings TEXT);
        CREATE TABLE runs (id INTEGER PRIMARY KEY, experimentid INTEGER, plannerid INTEGER, time REAL,
                           solved BOOLEAN, time_to_first_solution REAL, cost REAL, seed VARCHAR(24));""")
    for i, (experiment, config, solved, time, cost, seed) in enumerate(rows):
        con.execute("INSERT OR IGNORE INTO experiments (name) VALUES (?)", (experiment,))
        con.execute("INSERT INTO plannerConfigs (name, settings) SELECT ?, '{}' WHERE NOT EXISTS "
                    "(SELECT 1 FROM plannerConfigs WHERE name = ?)", (config, config))
        e = con.execute("SELECT id FROM experiments WHERE name = ?", (experiment,)).fetchone()[0]
        p = con.execute("SELECT id FROM plannerConfigs WHERE name = ?", (config,)).fetchone()[0]
        con.execute("INSERT INTO runs (experimentid, plannerid, time, solved, time_to_first_solution, cost, seed) "
                    "VALUES (?, ?, ?, ?, ?, ?, ?)", (e, p, 10.0 if not solved else time + 5, solved, time, cost, seed))
    con.commit()
    con.close()


def test_load_runs_merges_databases_and_counts_a_repeated_run_once(tmp_path):
    a, b = str(tmp_path / "a.db"), str(tmp_path / "b.db")
    make_db(a, [("hard", "bboe[k_bias=0.85]", 1, 0.2, 50.0, "1"), ("hard", "gbrrt", 0, None, None, "1")])
    make_db(b, [("hard", "bboe[k_bias=0.85]", 1, 0.2, 50.0, "1"), ("hard", "bboe[k_bias=0.85]", 1, 0.3, 51.0, "2")])
    runs, order = load_runs([a, b])
    assert order == ["bboe[k_bias=0.85]", "gbrrt"]
    assert len(runs) == 3
    assert all(r.budget == 10.0 for r in runs)
    unsolved = [r for r in runs if r.config == "gbrrt"][0]
    assert unsolved.time == 10.0 and unsolved.cost is None  # the wall time spent, no cost
    solved = [r for r in runs if r.seed == "2"][0]
    assert solved.time == 0.3  # the first solution's time, not the anytime run's wall time


def test_groups():
    assert group_of("random_hard_s3_04") == "random_hard"
    assert group_of("very_hard_47131") == "official_very_hard"
    assert group_of("very_hard") == "very_hard"


def test_official_claims_read_the_published_counts():
    published = published_arms()
    assert published[("very_hard", "BBoE")].solved == 50 and published[("very_hard", "BoE")].solved == 9
    claims = judge(official_claims([]))
    by_text = {c.text: c for c in claims}
    success = by_text["BBoE's success rate is the highest in every column (published counts)"]
    boe = [c for c in success.cells if c.group == "very_hard" and "BoE (published)" in c.evidence.split(";")[1]][0]
    assert boe.verdict == CONFIRMED  # 50/50 against 9/50
    assert by_text["BBoE is faster than GBRRT(-MC), the planner it extends, in every column (our rerun)"].verdict \
        == NOT_EVALUATED  # no runs given


def test_dynobench_table_reads_durations_and_the_reference(tmp_path):
    from dynobench_table import build, load, problem_of, reference
    assert problem_of("car1_v0_parallelpark_0") == "car1_v0/parallelpark_0"
    assert reference()["car1_v0/parallelpark_0"]["cost_s"] == "4.1"
    run_dir = tmp_path / "strict"
    run_dir.mkdir()
    make_db(str(run_dir / "results.db"), [("car1_v0_parallelpark_0", "bboe", 1, 0.4, 3.0, "1"),
                                          ("car1_v0_parallelpark_0", "bboe", 0, None, None, "2")])
    con = sqlite3.connect(str(run_dir / "results.db"))
    con.execute("ALTER TABLE runs ADD COLUMN travel_time REAL")
    con.execute("UPDATE runs SET travel_time = 3.5 WHERE solved = 1")
    con.commit()
    con.close()
    strict = load(str(run_dir))
    assert strict[("car1_v0/parallelpark_0", "bboe")] == [(True, 0.4, 3.5), (False, 10.0, None)]
    table = build(strict, {})
    assert "| car1_v0/parallelpark_0 | bboe | 1/2 | 0.400 | 3.5 | - | - | - | 4.1 | 3.74 |" in table


def test_first_cost_comes_from_the_progress_records(tmp_path):
    from tables import anytime_table
    path = str(tmp_path / "anytime.db")
    make_db(path, [("hard", "rrt_star[continue_after_first=true]", 1, 0.3, 50.0, "1"), ("hard", "rrt", 1, 0.1, 55.0, "1")])
    con = sqlite3.connect(path)
    con.execute("CREATE TABLE progress (runid INTEGER, time REAL, best_cost REAL)")
    con.executemany("INSERT INTO progress VALUES (?, ?, ?)", [(1, 0.3, 58.0), (1, 4.0, 52.0), (1, 9.0, 50.0)])
    con.commit()
    con.close()
    runs, _ = load_runs(path)
    star = [r for r in runs if r.planner == "rrt_star"][0]
    assert star.first_cost == 58.0 and star.cost == 50.0
    assert [r for r in runs if r.planner == "rrt"][0].first_cost is None
    table = anytime_table(runs, ["hard"])
    assert "| hard | rrt_star[continue_after_first=true] | 58.00 | 50.00 | 0.300 |" in table
    assert "| rrt |" not in table


def test_arms_under_different_budgets_meet_at_the_smaller():
    # b solved everything, but half of it after 1 s; a ran with a 1 s budget.
    a = Arm.of("a", [(True, 0.5, 1.0, 1.0)] * 20)
    b = Arm.of("b", [(True, 0.1, 1.0, 60.0)] * 10 + [(True, 30.0, 1.0, 60.0)] * 10)
    cell = compare("g", "success", a, b)
    assert "b 10/20" in cell.evidence  # b judged at a's 1 s
    assert verdict_of(compare("g", "success", a, b)) == CONFIRMED


def test_a_scaled_time_past_the_other_budget_ranks_with_its_failures():
    # a at 0.4 s, b unsolved at 1 s: "4x faster" cannot be told, 1.6 s is past b's budget.
    a = Arm.of("a", [(True, 0.4, 1.0, 1.0)] * 20)
    b = Arm.of("b", [(False, 1.0, None, 1.0)] * 20)
    assert verdict_of(compare("g", "time", a, b, factor=4.0)) == INCONCLUSIVE
    assert verdict_of(compare("g", "time", a, b)) == CONFIRMED


def test_a_claim_with_missing_cells_is_not_confirmed():
    assert aggregate([CONFIRMED, NOT_EVALUATED]) == INCONCLUSIVE
    assert aggregate([NOT_SEPARABLE, NOT_EVALUATED]) == INCONCLUSIVE


def test_the_same_trial_under_two_budgets_counts_once_at_the_smaller(tmp_path):
    # main_results (20 s) and the ablation sweep (60 s) run identical trials: one run per
    # (experiment, configuration, trial seed), kept at the smaller budget.
    short, long = str(tmp_path / "short.db"), str(tmp_path / "long.db")
    make_db(short, [("hard", "bboe[k_bias=0.85]", 1, 0.2, 50.0, "11"), ("hard", "bboe[k_bias=0.85]", 0, None, None, "12")],
            budget=20.0)
    make_db(long, [("hard", "bboe[k_bias=0.85]", 1, 0.2, 50.0, "11"), ("hard", "bboe[k_bias=0.85]", 1, 25.0, 52.0, "12"),
                   ("hard", "bboe[k_bias=0.85]", 1, 0.4, 51.0, "13")], budget=60.0)
    for paths in ([short, long], [long, short]):
        runs, _ = load_runs(paths)
        by_seed = {r.seed: r for r in runs}
        assert len(runs) == 3
        assert by_seed["11"].budget == 20.0 and by_seed["12"].budget == 20.0 and not by_seed["12"].solved
        assert by_seed["13"].budget == 60.0


def test_holm_runs_once_over_both_directions():
    # One cell at p = 0.03 one way: alone per direction it would pass; with its reverse test in
    # the same family (2 p-values) it is adjusted to 0.06.
    from verdicts import Cell
    cell = Cell("g", "time", "a faster than b", "", p_confirm=0.03, p_refute=0.97)
    claims = judge([Claim("test", "one cell", [cell])])
    assert claims[0].cells[0].adjusted[0] == pytest.approx(0.06)
    assert claims[0].cells[0].verdict == INCONCLUSIVE


def test_a_pooled_arm_is_censored_run_by_run():
    # a: 10 unsolved under a 20 s budget and 10 solved at 30 s under 60 s; b: solved at 25 s under
    # 60 s. At the common 20 s nobody solved anything: not separable, never "confirmed".
    a = Arm.of("a", [(False, 20.0, None, 20.0)] * 10 + [(True, 30.0, 1.0, 60.0)] * 10)
    b = Arm.of("b", [(True, 25.0, 1.0, 60.0)] * 20)
    assert verdict_of(compare("g", "success", a, b)) == NOT_SEPARABLE
    assert verdict_of(compare("g", "time", a, b)) == NOT_SEPARABLE


def test_fewer_than_ten_runs_in_either_arm_are_inconclusive():
    fast, slow = [0.01 * (i + 1) for i in range(9)], [1.0 + 0.01 * i for i in range(20)]
    assert verdict_of(compare("g", "time", arm("a", fast), arm("b", slow[:9]))) == INCONCLUSIVE  # both at 9
    assert verdict_of(compare("g", "time", arm("a", fast), arm("b", slow))) == INCONCLUSIVE      # one at 9
    assert verdict_of(compare("g", "time", arm("a", fast + [0.1]), arm("b", slow))) == CONFIRMED  # 10 and 20


def test_the_cost_metric_ranks_costs_not_times():
    # a is faster on every run but costlier on every run.
    a = Arm.of("a", [(True, 0.1 + 0.001 * i, 90.0 + i, 10.0) for i in range(20)])
    b = Arm.of("b", [(True, 1.0 + 0.001 * i, 50.0 + i, 10.0) for i in range(20)])
    assert verdict_of(compare("g", "time", a, b)) == CONFIRMED
    assert verdict_of(compare("g", "cost", a, b)) == REFUTED
    assert verdict_of(compare("g", "cost", b, a)) == CONFIRMED


def test_the_speed_claim_compares_with_gbrrt_mc_never_gbrrt_eb():
    arms = {("hard", "GBRRT-EB"): None, ("hard", "GBRRT-MC"): None, ("hard", "BBoE"): None, ("treaded", "GBRRT"): None}
    assert gbrrt_row(arms, "hard") == ["GBRRT-MC"]
    assert gbrrt_row(arms, "treaded") == ["GBRRT"]
    assert gbrrt_row({("hard", "GBRRT-EB"): None}, "hard") == []


def test_hodges_lehmann_ratio_against_a_worked_example():
    # a / b over all 9 pairs of (1, 2, 3) and (2, 4, 6): 1/6 1/4 1/3 1/2 1/2 1/2 3/4 1 3/2.
    estimate, low, high = hodges_lehmann_ratio([1.0, 2.0, 3.0], [2.0, 4.0, 6.0])
    assert estimate == pytest.approx(0.5)
    # 3 a side: C = floor(4.5 - 1.96 sqrt(9 * 7 / 12)) = 0, so no order statistic reaches 95 %.
    assert (low, high) == (0.0, math.inf)
    # 20 a side: C = floor(200 - 1.96 sqrt(400 * 41 / 12)) = 127, so the bounds are the 127th
    # smallest and the 127th largest of the 400 ratios (Hollander and Wolfe's Moses interval).
    a, b = [0.5 * (i + 1) for i in range(20)], [float(i + 1) for i in range(20)]
    ratios = sorted(x / y for x in a for y in b)
    estimate, low, high = hodges_lehmann_ratio(a, b)
    assert estimate == pytest.approx(0.5, rel=0.05)
    assert (low, high) == (pytest.approx(ratios[126]), pytest.approx(ratios[400 - 127]))
    assert ratios[126] != ratios[127]  # one order statistic off would show
    # Unsolved runs (+inf): every ratio against them is 0, two of them tie at 1.
    assert hodges_lehmann_ratio([1.0] * 10, [math.inf] * 10)[0] == 0.0
    assert hodges_lehmann_ratio([math.inf] * 10, [math.inf] * 10)[0] == 1.0


def test_time_and_cost_cells_carry_their_ratio():
    fast, slow = arm("fast", [0.01 * (i + 1) for i in range(20)]), arm("slow", [1.0 + 0.01 * i for i in range(20)])
    cell = compare("g", "time", fast, slow)
    estimate, low, high = (float(x) for x in cell.effect.replace("[", "").replace("]", "").replace(",", "").split())
    assert low <= estimate <= high < 1.0
    assert compare("g", "success", fast, slow).effect == "+0.00 [-0.16, +0.16]"


def test_arms_from_different_sweeps_are_not_compared():
    def arm_in(label, times, per_sweep_times):
        """An arm pooled from `times`, and as each named sweep ran it."""
        return Arm.of(label, [(True, t, 1.0, 20.0) for t in times],
                      {s: Arm.of(label, [(True, t, 1.0, 20.0) for t in ts]) for s, ts in per_sweep_times.items()})
    fast_times, slow_times = [0.01 * (i + 1) for i in range(20)], [1.0 + 0.01 * i for i in range(20)]
    fast = arm_in("a", fast_times, {"main_results": fast_times})
    slow = arm_in("b", slow_times, {"ablation_n": slow_times})
    cell = compare("g", "time", fast, slow)
    assert verdict_of(cell) == NOT_EVALUATED and "different sweeps" in cell.evidence
    same = arm_in("b", slow_times, {"main_results": slow_times})
    assert verdict_of(compare("g", "time", fast, same)) == CONFIRMED
    # Pooled, b is the slower; as the one sweep that ran both ran it, b is the faster: the cell
    # reads that sweep's copies, never the pool.
    shared = arm_in("b", slow_times, {"ablation_n": slow_times, "main_results": [t / 1000 for t in slow_times]})
    cell = compare("g", "time", fast, shared)
    assert verdict_of(cell) == REFUTED and "(sweep main_results)" in cell.evidence
    published = Arm("b (published)", 50, 10)  # counts without a sweep: compared as before
    assert compare("g", "success", fast, published).status != NOT_EVALUATED


def test_a_users_report_holds_only_the_claims_its_runs_test():
    from report import claims_for
    from results_data import Run
    runs = [Run("hard", config, config, {}, True, 0.1 + 0.01 * i, 50.0, str(i), budget=10.0, sweep="mine")
            for config in ("bboe[k_bias=0.85]", "gbrrt") for i in range(12)]
    claims, skipped = claims_for(runs)
    assert claims and all(c.verdict != NOT_EVALUATED for c in claims)
    assert not any("published" in c.text for c in claims)  # no official sweep: no Table II claims
    assert skipped.startswith("Skipped ") and "no official_table2 sweep" in skipped and "\n" not in skipped


def test_a_report_says_which_claims_it_refused_to_pool_across_sweeps():
    from report import claims_for
    from results_data import Run
    runs = [Run("hard", config, config, {}, True, 0.1 + 0.01 * i, 50.0, str(i), budget=10.0, sweep=sweep)
            for config, sweep in (("bboe_uni[k_bias=0.75]", "ablation"), ("gbrrt", "main_results")) for i in range(12)]
    claims, skipped = claims_for(runs)
    assert claims == []
    assert skipped.startswith("Skipped 25 claims of 25: 24 hold no runs here, 1 only arms that no one sweep ran together")


def test_the_cell_reads_the_shared_sweep_with_the_most_runs():
    def in_sweeps(label, **times_by_sweep):
        return Arm.of(label, [(True, 1.0, 1.0, 20.0)] * 20,
                      {s: Arm.of(label, [(True, t, 1.0, 20.0) for t in ts]) for s, ts in times_by_sweep.items()})
    few, many = [0.01 * (i + 1) for i in range(3)], [1.0 + 0.01 * i for i in range(20)]
    a = in_sweeps("a", pilot=few, main=many)
    b = in_sweeps("b", pilot=many[:3], main=few * 6 + few[:2])
    cell = compare("g", "time", a, b)
    assert "(sweep main)" in cell.evidence and verdict_of(cell) == REFUTED


def test_holm_spans_the_whole_report_not_one_claim():
    # Two one-cell claims at p = 0.02: per claim each would be adjusted to 0.04 and confirmed;
    # over the report's four p-values the smaller is adjusted to 0.08.
    from verdicts import Cell
    claims = [Claim("test", f"claim {i}", [Cell("g", "time", "a faster than b", "", p_confirm=0.02, p_refute=0.98)])
              for i in range(2)]
    judged = judge(claims)
    assert [c.cells[0].adjusted[0] for c in judged] == [pytest.approx(0.08)] * 2
    assert all(c.verdict == INCONCLUSIVE for c in judged)


def test_stratified_tests_against_worked_values():
    # One world, 5 of 5 against 0 of 5: excess 2.5, variance 25 * 25 / (100 * 9), z = 3.
    assert cmh_greater_p([(5, 5, 0, 5)]) == pytest.approx(0.0013499, rel=1e-4)
    assert cmh_greater_p([(5, 5, 5, 5)] * 4) == 1.0  # no world varies
    # One world, a = 1..5 below b = 6..10: 25 pairs a < b, mean 12.5, variance 25 * 11 / 12.
    z = 12.5 / math.sqrt(25 * 11 / 12)
    from scipy import stats
    assert stratified_less_p([([1, 2, 3, 4, 5], [6, 7, 8, 9, 10])]) == pytest.approx(stats.norm.sf(z))
    # Three such worlds: the weights cancel, z grows by sqrt(3).
    assert stratified_less_p([([1, 2, 3, 4, 5], [6, 7, 8, 9, 10])] * 3) == pytest.approx(stats.norm.sf(z * math.sqrt(3)))
    # Worlds of different sizes, with ties at +inf (unsolved runs), by hand:
    #   a = (1, 2), b = (3): 2 pairs a < b, mean 1, variance 2 * 1 / 12 * 4 = 2/3, weight 1/4;
    #   a = (1, inf), b = (2, inf, inf): 3 + 2 * 1/2 = 4 pairs, mean 3, the three infs tie
    #   (t^3 - t = 24), variance 2 * 3 / 12 * (6 - 24 / 20) = 2.4, weight 1/6.
    #   z = (1/4 + 1/6) / sqrt(2/3 / 16 + 2.4 / 36) = 1.26592, p = 0.102770.
    worlds = [([1.0, 2.0], [3.0]), ([1.0, math.inf], [2.0, math.inf, math.inf])]
    assert stratified_less_p(worlds) == pytest.approx(0.1027701, rel=1e-5)


def test_a_tier_of_worlds_is_tested_world_by_world():
    # Two worlds, 10 runs each per arm: a is faster within each world, though world w2's times
    # are ten times w1's. The cell uses the stratified test and says so.
    worlds = ["w1"] * 10 + ["w2"] * 10
    a = Arm.of("a", [(True, s * (0.1 + 0.01 * i), 1.0, 60.0) for s in (1, 10) for i in range(10)], None, worlds)
    b = Arm.of("b", [(True, s * (0.2 + 0.01 * i), 1.0, 60.0) for s in (1, 10) for i in range(10)], None, worlds)
    cell = compare("tier", "time", a, b)
    assert "stratified by world: 2" in cell.evidence
    by_world = [([x for x, w in zip(a.times, worlds) if w == v], [y for y, w in zip(b.times, worlds) if w == v])
                for v in ("w1", "w2")]
    assert cell.p_confirm == pytest.approx(stratified_less_p(by_world))
    assert verdict_of(compare("tier", "time", a, b)) == CONFIRMED
    success = compare("tier", "success", Arm.of("a", [(True, 1.0, 1.0, 60.0)] * 20, None, worlds),
                      Arm.of("b", [(True, 1.0, 1.0, 60.0)] * 10 + [(False, 60.0, None, 60.0)] * 10, None, worlds))
    assert success.p_confirm == pytest.approx(cmh_greater_p([(10, 10, 10, 10), (10, 10, 0, 10)]))


def test_a_trial_shared_by_two_sweeps_serves_comparisons_in_either(tmp_path):
    # main_results and the ablation sweep share bboe's trials; bboe_no_strategy ran in the
    # ablation sweep only, gbrrt in main_results only. Both comparisons stay within one sweep,
    # and each reads bboe's trials as that sweep ran them (slower beside main_results' load).
    from verdicts import arms_of
    main, ablation = str(tmp_path / "main.db"), str(tmp_path / "ablation.db")
    bboe = [("hard", "bboe[k_bias=0.85]", 1, 0.1 + 0.01 * i, 50.0, str(i)) for i in range(12)]
    bboe_loaded = [(e, c, s, 3.0 + t, cost, seed) for e, c, s, t, cost, seed in bboe]
    make_db(main, bboe_loaded + [("hard", "gbrrt", 1, 1.0 + 0.01 * i, 50.0, str(100 + i)) for i in range(12)],
            budget=20.0)
    make_db(ablation, bboe + [("hard", "bboe_no_strategy", 1, 1.0 + 0.01 * i, 50.0, str(200 + i)) for i in range(12)],
            budget=60.0)
    for path, name in ((main, "main_results"), (ablation, "ablation")):
        con = sqlite3.connect(path)
        con.executescript(f"CREATE TABLE bboe_sweep (key TEXT PRIMARY KEY, value TEXT);"
                          f"INSERT INTO bboe_sweep VALUES ('manifest_name', '{name}');")
        con.commit()
        con.close()
    runs, _ = load_runs([main, ablation])
    assert len(runs) == 36  # bboe's 12 trials once each
    arms = arms_of(runs)
    a = arms[("hard", "bboe[k_bias=0.85]")]
    assert list(a.per_sweep) == ["main_results", "ablation"] and a.budget == 20.0 and a.runs == 12
    assert verdict_of(compare("hard", "time", arms[("hard", "gbrrt")], a)) == CONFIRMED  # main_results' copies
    assert verdict_of(compare("hard", "time", a, arms[("hard", "bboe_no_strategy")])) == CONFIRMED  # the ablation's
    assert verdict_of(compare("hard", "time", arms[("hard", "gbrrt")], arms[("hard", "bboe_no_strategy")])) == NOT_EVALUATED


def test_shipped_reports_regenerate_byte_for_byte_and_a_changed_byte_fails(tmp_path):
    import shipped_reports
    results, paper = tmp_path / "results", tmp_path / "paper"
    (results / "tiny").mkdir(parents=True)
    make_db(str(results / "tiny" / "results.db"),
            [("hard", "bboe[k_bias=0.85]", 1, 0.1 * i, 50.0 + i, str(i)) for i in range(1, 11)]
            + [("hard", "gbrrt", 1, 0.3 * i, 52.0 + i, str(i)) for i in range(1, 11)])
    reports = [shipped_reports.Shipped("tiny_report", ("tiny",))]
    assert shipped_reports.pack(str(paper), reports, str(results)) == 0
    assert shipped_reports.missing_sweeps(str(paper), reports) == []
    assert shipped_reports.missing_sweeps(str(paper), [shipped_reports.Shipped("other", ("absent",))]) == ["absent"]
    assert shipped_reports.write_all(str(paper), reports) == 0
    summary = paper / "tiny_report" / "summary.md"
    assert "Data: tiny/results.db: 20 runs, 20 solved." in summary.read_text()
    assert shipped_reports.check_all(str(paper), reports) == 0
    stale = paper / "tiny_report" / "success_old_group.png"
    stale.write_bytes(b"a figure no report draws any more")
    assert shipped_reports.check_all(str(paper), reports) == 1
    assert shipped_reports.write_all(str(paper), reports) == 0 and not stale.exists()
    summary.write_bytes(summary.read_bytes() + b" ")
    assert shipped_reports.check_all(str(paper), reports) == 1


def test_success_and_rate_cells_carry_their_effect_with_an_interval():
    from significance import success_difference
    # Newcombe (1998), method 10, for 15/20 against 10/20: 0.25 [-0.0468, 0.4936].
    estimate, low, high = success_difference(15, 20, 10, 20)
    assert estimate == pytest.approx(0.25)
    assert (low, high) == pytest.approx((-0.046836, 0.493646), abs=1e-5)
    a = Arm.of("a", [(i < 15, 1.0 if i < 15 else None, 1.0 if i < 15 else None, 10.0) for i in range(20)])
    b = Arm.of("b", [(i < 10, 1.0 if i < 10 else None, 1.0 if i < 10 else None, 10.0) for i in range(20)])
    assert compare("hard", "success", a, b).effect == "+0.25 [-0.05, +0.49]"
    full = Arm.of("full", [(True, 1.0, 1.0, 10.0)] * 20)
    assert compare("hard", "success", full, full).effect == "+0.00 [-0.16, +0.16]"
    none = Arm.of("none", [(False, None, None, 10.0)] * 20)
    # 0 of 20: Wilson's 95 % interval is [0, 0.161].
    assert rate("hard", none, 0.05).effect == "0 [0, 0.161]"


def test_the_narrow_tier_claims_are_this_projects_not_the_papers():
    from claims import NARROW, OURS, PAPER, paper_claims
    narrow = [c for c in paper_claims({}) if {cell.group for cell in c.cells} <= set(NARROW)]
    assert len(narrow) == 2
    assert all(c.source == OURS and not c.source.startswith(PAPER) for c in narrow)


def test_paper_readme_states_the_verdicts_the_shipped_summaries_hold():
    # Every row of the claim tables ("| claim | source | verdict | ...") of paper/README.md and
    # paper/official_benchmark/README.md names a claim of a shipped summary, with its verdict.
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    verdicts = {}
    for summary in ("paper/claims/summary.md", "paper/official_benchmark/claims/summary.md"):
        with open(os.path.join(root, summary), encoding="utf-8") as f:
            for line in f:
                if line.startswith("## ") and line.rstrip().endswith("**"):
                    text, _, verdict = line[3:].rstrip().rpartition(": **")
                    verdicts[text] = verdict.rstrip("*")
    lines = []
    for page in ("paper/README.md", "paper/official_benchmark/README.md"):
        with open(os.path.join(root, page), encoding="utf-8") as f:
            lines += f.read().splitlines() + [""]
    rows, in_table = [], False
    for line in lines:
        if line.startswith("| claim | source | verdict |"):
            in_table = True
        elif not line.startswith("|"):
            in_table = False
        elif in_table and not line.startswith("|---"):
            rows.append([cell.strip() for cell in line.strip("|").split(" | ")])
    assert len(rows) >= 20
    for claim, _, verdict, *_ in rows:
        assert claim in verdicts, f"a README names a claim no shipped summary holds: {claim}"
        assert verdict.strip("*") == verdicts[claim], f"{claim}: README says {verdict}, the summary {verdicts[claim]}"
