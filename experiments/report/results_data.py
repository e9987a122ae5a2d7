"""Reading a sweep's results.db (OMPL benchmark schema plus BBoE's columns) and summarising runs."""

import json
import math
import sqlite3
from dataclasses import dataclass, field

DIFFICULTIES = ["easy", "medium", "hard", "very_hard"]
VEHICLES = ["unicycle", "car_with_trailer"]
ABLATION_PLANNERS = {"bboe_uni", "bboe_no_strategy", "bboe_uni_no_strategy"}

# Two-sided 95 % Student t quantiles by degrees of freedom; beyond 30 the normal 1.96 is close.
_T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
        2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


@dataclass
class Run:
    experiment: str
    config: str
    planner: str
    params: dict
    solved: bool
    time: float  # time to the first solution when solved, else the wall time spent
    cost: float  # None when unsolved


@dataclass
class Summary:
    """One (experiment group, configuration): success over all runs, time and cost over solved ones."""
    runs: int
    solved: int
    times: list = field(default_factory=list)
    costs: list = field(default_factory=list)

    @property
    def success(self):
        return self.solved / self.runs if self.runs else 0.0


def load_runs(db_path):
    con = sqlite3.connect(f"file:{db_path}?mode=ro", uri=True)
    rows = con.execute(
        "SELECT e.name, p.name, p.settings, r.solved, r.time_to_first_solution, r.time, r.cost "
        "FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id").fetchall()
    order = [name for (name,) in con.execute("SELECT name FROM plannerConfigs ORDER BY id")]
    con.close()
    runs = []
    for experiment, config, settings, solved, first, wall, cost in rows:
        runs.append(Run(experiment, config, config.split("[")[0], json.loads(settings or "{}"), bool(solved),
                        first if (solved and first is not None) else wall, cost if solved else None))
    return runs, order


def group_of(experiment):
    """The difficulty a randomized world belongs to ("random_hard_s3_04" -> "random_hard"), else the experiment."""
    if experiment.startswith("random_"):
        for d in sorted(DIFFICULTIES, key=len, reverse=True):
            if experiment.startswith(f"random_{d}_"):
                return f"random_{d}"
    return experiment


def summarise(runs):
    """{(group, config): Summary}."""
    table = {}
    for r in runs:
        s = table.setdefault((group_of(r.experiment), r.config), Summary(0, 0))
        s.runs += 1
        if r.solved:
            s.solved += 1
            s.times.append(r.time)
            s.costs.append(r.cost)
    return table


def mean(values):
    return sum(values) / len(values) if values else math.nan


def median(values):
    if not values:
        return math.nan
    v = sorted(values)
    mid = len(v) // 2
    return v[mid] if len(v) % 2 else 0.5 * (v[mid - 1] + v[mid])


def ci95(values):
    """Half-width of the 95 % confidence interval of the mean (Student t); nan below two values."""
    n = len(values)
    if n < 2:
        return math.nan
    m = mean(values)
    sd = math.sqrt(sum((x - m) ** 2 for x in values) / (n - 1))
    t = _T95[n - 2] if n - 2 < len(_T95) else 1.96
    return t * sd / math.sqrt(n)


def wilson95(solved, runs):
    """95 % Wilson score interval of a success rate, as (low, high)."""
    if runs == 0:
        return (math.nan, math.nan)
    z = 1.96
    p = solved / runs
    centre = (p + z * z / (2 * runs)) / (1 + z * z / runs)
    half = z * math.sqrt(p * (1 - p) / runs + z * z / (4 * runs * runs)) / (1 + z * z / runs)
    return (max(0.0, centre - half), min(1.0, centre + half))
