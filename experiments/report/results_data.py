"""Reading sweeps' results.db files (OMPL benchmark schema plus BBoE's columns) and summarising runs."""

import json
import math
import os
import re
import sqlite3
from dataclasses import dataclass, field

DIFFICULTIES = ["easy", "medium", "hard", "very_hard"]
VEHICLES = ["unicycle", "car_with_trailer"]
ABLATION_PLANNERS = {"bboe_uni", "bboe_no_strategy", "bboe_uni_no_strategy"}

@dataclass
class Run:
    experiment: str
    config: str
    planner: str
    params: dict
    solved: bool
    time: float  # time to the first solution when solved, else the wall time spent
    cost: float  # None when unsolved; for anytime planners the final cost
    seed: str = ""
    first_cost: float = None  # anytime planners: the cost of the first solution (progress table)
    budget: float = math.inf  # the trial's time limit (s)
    sweep: str = ""           # the manifest's name, when the database records it
    solution_file: str = ""   # its solution's path, when solved and the database records it
    travel_time: float = None  # the solution's duration (s), when solved and the database records it
    forward_tree_size: int = None  # nodes of the forward tree when the run ended, when recorded
    # Connecting searches: when the trees first met (seam open); None when they never did, NaN when
    # the database predates the column.
    time_to_first_connection: float = None
    # The trial as each sweep it was found in ran it, {manifest name: (solved, time, cost, budget)}:
    # a trial shared by two manifests ran twice, under two loads, so a comparison within one
    # sweep reads that sweep's copy. A database that names no manifest is keyed by its path.
    copies: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.sweep and not self.copies:
            self.copies = {self.sweep: self.outcome()}

    def outcome(self):
        return (self.solved, self.time, self.cost, self.budget)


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


def load_runs(db_paths):
    """Runs of one or more results.db files, and the configuration labels in first-seen order.
    A trial is one run per (experiment, configuration, trial seed): a seed is derived from those
    and the trial index alone, so a second copy (another file, or another sweep under another
    budget) is the same trial again and counts once, at the smallest budget it ran under. Each
    sweep's own copy stays beside it (Run.copies), for comparisons within that sweep."""
    if isinstance(db_paths, str):
        db_paths = [db_paths]
    by_trial, order = {}, []
    for db_path in db_paths:
        con = sqlite3.connect(f"file:{db_path}?mode=ro", uri=True)
        connection_column = "r.time_to_first_connection" if _has_column(con, "runs", "time_to_first_connection") else "'nan'"
        rows = con.execute(
            "SELECT r.id, e.name, p.name, p.settings, r.solved, r.time_to_first_solution, r.time, r.cost, r.seed, "
            f"e.timelimit, {'r.solution_file' if _has_column(con, 'runs', 'solution_file') else 'NULL'}, "
            f"{'r.travel_time' if _has_column(con, 'runs', 'travel_time') else 'NULL'}, "
            f"{'r.forward_tree_size' if _has_column(con, 'runs', 'forward_tree_size') else 'NULL'}, "
            f"{connection_column} FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id "
            f"ORDER BY {'r.run_key' if _has_column(con, 'runs', 'run_key') else 'r.id'}").fetchall()
        sweep = _manifest_name(con)
        order += [name for (name,) in con.execute("SELECT name FROM plannerConfigs ORDER BY id") if name not in order]
        first_costs = _first_costs(con)
        con.close()
        for (run_id, experiment, config, settings, solved, first, wall, cost, seed, budget, solution_file, travel_time, forward_nodes,
             first_connection) in rows:
            # A run without a seed cannot be matched to another copy of its trial: its own key.
            key = (experiment, config, seed) if seed else (experiment, config, db_path, run_id)
            budget = budget if budget is not None else math.inf
            run = Run(experiment, config, config.split("[")[0], json.loads(settings or "{}"), bool(solved),
                      first if (solved and first is not None) else wall, cost if solved else None, seed or "",
                      first_costs.get(run_id), budget, sweep,
                      os.path.join(os.path.dirname(db_path), solution_file) if solved and solution_file else "",
                      travel_time if solved else None, forward_nodes,
                      float(first_connection) if first_connection is not None else None)
            # A database that does not name its manifest is a sweep of its own, never pooled
            # into another's comparisons.
            ran_in = sweep or db_path
            run.copies = {ran_in: run.outcome()}
            kept = by_trial.get(key)
            if kept is None:
                by_trial[key] = run
                continue
            copies = dict(kept.copies)
            if ran_in not in copies or budget < copies[ran_in][3]:
                copies[ran_in] = run.outcome()
            if budget < kept.budget:
                by_trial[key] = run
            by_trial[key].copies = copies
    return list(by_trial.values()), order


def _has_column(con, table, column):
    return any(row[1] == column for row in con.execute(f"PRAGMA table_info({table})"))


def _manifest_name(con):
    if not con.execute("SELECT 1 FROM sqlite_master WHERE name = 'bboe_sweep'").fetchone():
        return ""
    row = con.execute("SELECT value FROM bboe_sweep WHERE key = 'manifest_name'").fetchone()
    return row[0] if row else ""


def _first_costs(con):
    """{run id: cost of its first solution} from the progress table, when the sweep has one."""
    if not con.execute("SELECT 1 FROM sqlite_master WHERE name = 'progress'").fetchone():
        return {}
    rows = con.execute("SELECT runid, best_cost FROM progress p WHERE time = "
                       "(SELECT MIN(time) FROM progress q WHERE q.runid = p.runid)").fetchall()
    return dict(rows)


def group_of(experiment):
    """The family a world belongs to: "random_hard_s3_04" -> "random_hard", the official tier world
    "very_hard_47131" -> "official_very_hard"; else the experiment itself."""
    tier = re.fullmatch(r"(easy|medium|hard|very_hard)_\d+", experiment)
    if tier:
        return f"official_{tier.group(1)}"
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

