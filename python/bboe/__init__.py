"""BBoE from Python: plan with any registered planner, validate, and read sweep results.

    import bboe
    scenario = bboe.load_scenario("experiments/scenarios/easy.yaml")
    solution = bboe.plan(scenario, "bboe", {"k_bias": 0.9}, seed=1)
    assert bboe.validate(scenario, solution).valid
    solution.controls, solution.durations, solution.ends   # numpy arrays
    rows = bboe.read_results("out/paper/results.db")         # one dict per trial
"""
import sqlite3

from ._bboe import (InputError, Scenario, Solution, ValidationReport, load_plugin, load_scenario, load_solution,
                    plan, planner_params, planners, validate)

__all__ = ["InputError", "Scenario", "Solution", "ValidationReport", "load_plugin", "load_scenario", "load_solution",
           "plan", "planner_params", "planners", "read_results", "validate"]


def read_results(path):
    """Every trial of a sweep's results.db (OMPL's Planner Arena schema) as a dict: the runs
    columns, with the experiment (scenario) name as "scenario", the planner configuration's
    label as "planner" and its settings as "settings"."""
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        con.row_factory = sqlite3.Row
        rows = con.execute("SELECT e.name AS scenario, p.name AS planner, p.settings AS settings, r.* "
                           "FROM runs r JOIN experiments e ON r.experimentid = e.id "
                           "JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY r.run_key").fetchall()
        return [dict(row) for row in rows]
    finally:
        con.close()
