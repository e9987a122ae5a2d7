"""The Python bindings (run by ctest with PYTHONPATH at the build's python folder)."""
import os
import pathlib
import subprocess

import numpy as np
import pytest

import bboe

SOURCE = pathlib.Path(os.environ.get("BBOE_SOURCE_DIR", pathlib.Path(__file__).resolve().parent.parent))
EASY = str(SOURCE / "experiments" / "scenarios" / "easy.yaml")


@pytest.fixture(scope="module")
def easy():
    return bboe.load_scenario(EASY)


@pytest.mark.parametrize("planner", ["bboe", "rrt"])
def test_plans_easy_and_the_solution_validates(easy, planner):
    solution = bboe.plan(easy, planner, seed=1, time_limit=60.0, max_iterations=200000)
    assert solution.solved
    report = bboe.validate(easy, solution)
    assert report.valid, report.verdict
    assert report.recomputed_cost == pytest.approx(solution.cost, rel=1e-6)
    assert solution.statistics["validated"] is True
    n = len(solution.durations)
    assert n > 0
    assert solution.controls.shape == (n, 2)
    assert solution.ends.shape == (n, 3)
    np.testing.assert_allclose(solution.start, easy.start)
    assert np.all(solution.durations > 0)


def test_parameters_are_set_from_python_values(easy):
    solution = bboe.plan(easy, "bboe", {"k_bias": 0.9, "N": 250, "skip_tried": True}, seed=2, max_iterations=200000)
    assert solution.params["k_bias"] == 0.9
    assert solution.params["N"] == 250
    assert solution.params["skip_tried"] is True
    assert "k_bias" in [p["name"] for p in bboe.planner_params("bboe")]
    assert {"bboe", "rrt", "gbrrt"} <= set(bboe.planners())


def test_bad_input_raises_input_error(easy, tmp_path):
    with pytest.raises(bboe.InputError, match="K"):
        bboe.plan(easy, "bboe", {"K": 3})
    with pytest.raises(bboe.InputError, match="unknown planner"):
        bboe.plan(easy, "no_such_planner")
    with pytest.raises(bboe.InputError):
        bboe.load_scenario(str(tmp_path / "missing.yaml"))


def test_a_saved_solution_loads_back_and_validates(easy, tmp_path):
    solution = bboe.plan(easy, "rrt", seed=3, max_iterations=200000)
    path = str(tmp_path / "solution.json")
    solution.save(path)
    loaded = bboe.load_solution(path)
    np.testing.assert_allclose(loaded.controls, solution.controls)
    assert bboe.validate(easy, loaded).valid


def test_reads_a_sweeps_results_into_rows(tmp_path):
    manifest = tmp_path / "tiny.yaml"
    manifest.write_text(f"name: tiny\nscenarios: [{EASY}]\nplanners:\n  - {{name: bboe}}\n  - {{name: rrt}}\n"
                        "trials: 2\ntime_limit_s: 30\nmax_iterations: 200000\nseed: 5\n")
    out = tmp_path / "out"
    subprocess.run([os.environ["BBOE_EXECUTABLE"], "sweep", str(manifest), "--out", str(out)], check=True,
                   capture_output=True)
    rows = bboe.read_results(str(out / "results.db"))
    assert len(rows) == 4
    assert sorted({row["planner"] for row in rows}) == ["bboe", "rrt"]
    assert all(row["scenario"] == "easy" and row["solved"] == 1 and row["validated"] == 1 for row in rows)
