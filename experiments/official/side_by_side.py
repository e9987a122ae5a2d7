#!/usr/bin/python3
"""Our rerun of the official BBoE benchmark beside its published numbers.

  side_by_side.py RESULTS_DB... [--published FILE] [--same-machine FILE] [--out FILE.md]

Each RESULTS_DB is the results.db of a `bboe sweep experiments/official_table2*.yaml`. The published
numbers are experiments/official/published_results.yaml, transcribed from the official
repository's README and logs (its header names the source); same_machine_results.yaml holds
the official code's BBoE and GBRRT-MC rerun on this machine, the fairest time comparison (its
header says how). Times are those of the first
solution over successful trials, as the official logs and tools/summarize_log.py report them,
so a planner that solves fewer trials is not credited for the hard ones it missed.
"""

import argparse
import os
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "report"))
from atomic_write import write_or_print  # noqa: E402
from results_data import load_runs, mean, median  # noqa: E402

COLUMNS = ["unicycle", "easy", "medium", "hard", "very_hard", "car_with_trailer", "treaded", "quadrotor"]
COLUMN_TITLES = {"unicycle": "Unicycle (fixed world)", "easy": "Easy tier", "medium": "Medium tier", "hard": "Hard tier",
                 "very_hard": "Very hard tier", "car_with_trailer": "Car with trailer", "treaded": "Treaded vehicle",
                 "quadrotor": "Quadrotor (3-D)"}
# The unicycle columns run the official "-MC"/"-EB" variants with 40 extension trials; the car,
# treaded and quadrotor columns its plain RRT and GBRRT with 7 (N_B), and no -EB rows.
KINODYNAMIC = {"car_with_trailer", "treaded", "quadrotor"}
# Our scenario labels of the fixed worlds, by column.
FIXED_WORLDS = {"unicycle": "unicycle", "car_with_trailer": "car_with_trailer", "treaded": "treaded",
                "quadrotor_narrow": "quadrotor"}

# (official row on the unicycle columns, on the kinodynamic ones), our planner, the parameters
# that tell our rows apart ("N_B": the column's extension trials; None: absent).
ROWS = [
    (("BBoE", "BBoE"), "bboe", {}),
    (("BBoE", "BBoE"), "bboe_official", {}),
    ((None, None), "bboe_table", {}),
    (("GBRRT-MC", "GBRRT"), "gbrrt", {"propagations": "N_B"}),
    ((None, None), "gbrrt", {"propagations": 20}),
    ((None, None), "gbrrt", {"propagations": 10}),
    (("GBRRT-EB", None), "gbrrt_eb", {}),
    (("RRT-MC", "RRT"), "rrt", {}),
    (("RRT-EB", None), "rrt_eb", {}),
    (("SST-MC", "SST"), "sst", {}),
    (("SST-EB", None), "sst_eb", {}),
    ((None, None), "boe", {}),
    (("BoE", "BoE"), "boe_official", {"witness_radius": "W"}),
    (("Db-RRT-F", "Db-RRT-F"), "db_rrt", {}),
    (("Db-RRT-C", "Db-RRT-C"), "db_rrt_c", {}),
    ((None, None), "ompl.rrt", {}),
]


def extension_trials(column):
    return 7 if column in KINODYNAMIC else 40


def official_row(names, column):
    return names[1] if column in KINODYNAMIC else names[0]


def witness_radius(column):
    """The official BoE's min_spacing: 2.0 m on the fixed unicycle world, 0.5 m on the tiers, 1.0 elsewhere."""
    return 1.0 if column in KINODYNAMIC else 2.0 if column == "unicycle" else 0.5


def row_params(params, column):
    symbols = {"N_B": extension_trials(column), "W": witness_radius(column)}
    return {k: symbols.get(v, v) if isinstance(v, str) else v for k, v in params.items()}


def column_of(experiment):
    """The official column of one of our scenario labels: a fixed world or a tier ("very_hard_47131")."""
    if experiment in FIXED_WORLDS:
        return FIXED_WORLDS[experiment]
    tier = experiment.rsplit("_", 1)[0]
    return tier if tier in COLUMNS else None


def matches(run, planner, params):
    if run.planner != planner:
        return False
    return all(run.params.get(key) == value for key, value in params.items())


def summary(runs):
    times = [r.time for r in runs if r.solved]
    costs = [r.cost for r in runs if r.solved]
    durations = [r.travel_time for r in runs if r.solved and r.travel_time is not None]
    nodes = [r.forward_tree_size for r in runs if r.forward_tree_size is not None]
    return {"trials": len(runs), "successes": len(times), "mean": mean(times), "median": median(times),
            "cost": mean(costs), "duration": mean(durations), "forward_nodes": median(nodes) if nodes else float("nan")}


def our_cost(mine, column):
    """Path length; on the car, treaded and quadrotor columns also the duration, the official cost there."""
    if mine["cost"] != mine["cost"]:
        return "-"
    if column in KINODYNAMIC and mine["duration"] == mine["duration"]:
        return f"{mine['cost']:.1f} m, {mine['duration']:.1f} s"
    return f"{mine['cost']:.1f}"


# The test of agreement: BBoE ahead (ratio below 1) or behind alike, ratios within 0.15.
AGREEMENT_TOLERANCE = 0.15


def agrees(ours, reference):
    if ours != ours or reference != reference:
        return "-"
    alike = (ours < 1) == (reference < 1) and abs(ours - reference) <= AGREEMENT_TOLERANCE
    return "yes" if alike else "no"


def fmt_time(x):
    return "-" if x != x else f"{x:.3f}"


def fmt_rate(s):
    return "-" if not s["trials"] else f"{100.0 * s['successes'] / s['trials']:.0f} % ({s['successes']}/{s['trials']})"


def config_label(planner, params):
    shown = {k: v for k, v in params.items() if v is not None}
    return planner + ("[" + ", ".join(f"{k}={v}" for k, v in shown.items()) + "]" if shown else "")


def ratio(a, b):
    return "-" if a != a or b != b or b == 0 else f"{a / b:.2f}"


def cell(theirs):
    if not theirs:
        return "-", "-", "-"
    rate = f"{100.0 * theirs['successes'] / theirs['trials']:.0f} % ({theirs['successes']}/{theirs['trials']})"
    time = f"{fmt_time(theirs['mean_time_s'])} / {fmt_time(theirs['median_time_s'])}" if theirs["mean_time_s"] is not None else "-"
    cost = f"{theirs['mean_cost']:.1f}" if theirs["mean_cost"] is not None else "-"
    return rate, time, cost


def build(runs, published, same_machine=None):
    by_column = {c: [r for r in runs if column_of(r.experiment) == c] for c in COLUMNS}
    out = []
    rerun = (same_machine or {}).get("from_logs", {})
    out.append("| column | official row | ours | ours: success | ours: mean / median time (s) | ours: mean cost (car, treaded, quadrotor: length, duration) "
               "| official: success | official: mean / median time (s) | official: mean cost | official here: success | official here: mean / median time (s) |")
    out.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for column in COLUMNS:
        if not by_column[column]:
            continue
        logged = published["from_logs"].get(column, {})
        for names, planner, params in ROWS:
            mine = summary([r for r in by_column[column] if matches(r, planner, row_params(params, column))])
            official = official_row(names, column)
            if not mine["trials"]:
                # An official row we did not run shows, so that the gap does.
                if official and official in logged:
                    rate, time, cost = cell(logged[official])
                    out.append(f"| {COLUMN_TITLES[column]} | {official} | {planner} not run here | - | - | - | {rate} | {time} | {cost} | - | - |")
                continue
            rate, time, cost = cell(logged.get(official) if official else None)
            here_rate, here_time, _ = cell(rerun.get(column, {}).get(official) if official else None)
            cost_here = our_cost(mine, column)
            out.append(f"| {COLUMN_TITLES[column]} | {official or '(ours only)'} | {config_label(planner, row_params(params, column))} | "
                       f"{fmt_rate(mine)} | {fmt_time(mine['mean'])} / {fmt_time(mine['median'])} | {cost_here} | "
                       f"{rate} | {time} | {cost} | {here_rate} | {here_time} |")

    out.append("")
    out.append("BBoE against GBRRT within each implementation (mean time of the first solution, successful "
               "trials; below 1: BBoE is faster; GBRRT-MC with 40 trials on the unicycle columns, GBRRT with 7 on the others). "
               "A ratio of ours agrees when it is on the same side of 1 as the official code's and within "
               f"{AGREEMENT_TOLERANCE} of it (the official code run here where it was, else the published one):")
    out.append("")
    out.append("| column | ours: bboe / gbrrt | ours: bboe_official / gbrrt | official: BBoE / GBRRT | official here: BBoE / GBRRT | "
               "bboe agrees? | bboe_official agrees? | search effort, forward nodes (medians): ours bboe_official / gbrrt; official here |")
    out.append("|---|---|---|---|---|---|---|---|")
    for column in COLUMNS:
        if not by_column[column]:
            continue
        bboe = summary([r for r in by_column[column] if matches(r, "bboe", {})])
        tried = summary([r for r in by_column[column] if matches(r, "bboe_official", {})])
        gbrrt = summary([r for r in by_column[column] if matches(r, "gbrrt", {"propagations": extension_trials(column)})])
        logged = published["from_logs"].get(column, {})
        gbrrt_row = official_row(("GBRRT-MC", "GBRRT"), column)
        theirs = (logged["BBoE"]["mean_time_s"] / logged[gbrrt_row]["mean_time_s"]) if "BBoE" in logged and gbrrt_row in logged else float("nan")
        valid = gbrrt["mean"] == gbrrt["mean"] and gbrrt["mean"] > 0
        ours = bboe["mean"] / gbrrt["mean"] if valid else float("nan")
        ours_official = tried["mean"] / gbrrt["mean"] if valid else float("nan")
        here = rerun.get(column, {})
        theirs_here = (here["BBoE"]["mean_time_s"] / here[gbrrt_row]["mean_time_s"]) if "BBoE" in here and gbrrt_row in here else float("nan")
        reference = theirs_here if theirs_here == theirs_here else theirs
        effort_here = (here["BBoE"]["median_forward_nodes"] / here[gbrrt_row]["median_forward_nodes"]
                       if "median_forward_nodes" in here.get("BBoE", {}) and "median_forward_nodes" in here.get(gbrrt_row, {}) else float("nan"))
        out.append(f"| {COLUMN_TITLES[column]} | {ratio(bboe['mean'], gbrrt['mean'])} | {ratio(tried['mean'], gbrrt['mean'])} | "
                   f"{'-' if theirs != theirs else f'{theirs:.2f}'} | {'-' if theirs_here != theirs_here else f'{theirs_here:.2f}'} | "
                   f"{agrees(ours, reference)} | {agrees(ours_official, reference)} | "
                   f"{ratio(tried['forward_nodes'], gbrrt['forward_nodes'])}; {'-' if effort_here != effort_here else f'{effort_here:.2f}'} |")
    out += seam_counted(by_column, published)
    return "\n".join(out) + "\n"


def seam_summary(runs):
    """Db-RRT-C counted as the official code counts it: a trial succeeds when its trees first meet
    within delta_disc, the seam left open; the time is that meeting's."""
    recorded = [r for r in runs if r.time_to_first_connection is None or r.time_to_first_connection == r.time_to_first_connection]
    met = [r.time_to_first_connection for r in recorded if r.time_to_first_connection is not None]
    return {"trials": len(recorded), "successes": len(met), "mean": mean(met), "median": median(met) if met else float("nan")}


def seam_counted(by_column, published):
    rows = []
    for column in COLUMNS:
        runs = [r for r in by_column[column] if matches(r, "db_rrt_c", {})]
        if not runs:
            continue
        met = seam_summary(runs)
        closed = summary(runs)
        rate, time, _ = cell(published["from_logs"].get(column, {}).get("Db-RRT-C"))
        rows.append(f"| {COLUMN_TITLES[column]} | {fmt_rate(met)} | {fmt_time(met['mean'])} / {fmt_time(met['median'])} | "
                    f"{fmt_rate(closed)} | {rate} | {time} |")
    if not rows:
        return []
    return ["", "Db-RRT-C counted both ways: the official code succeeds when its trees first meet within delta_disc and leaves "
            "the seam open; `db_rrt_c` closes it with a steer and re-checks the whole path, so only closed seams count as "
            "its success above.", "",
            "| column | ours: trees met (seam open) | ours: mean / median time to meet (s) | ours: seam closed, validated | "
            "official: success | official: mean / median time (s) |",
            "|---|---|---|---|---|---|"] + rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("db", nargs="+", help="results.db of official_table2*.yaml sweeps")
    parser.add_argument("--published", default=os.path.join(HERE, "published_results.yaml"))
    parser.add_argument("--same-machine", default=os.path.join(HERE, "same_machine_results.yaml"),
                        help="the official code rerun on this machine (optional: skipped when the file is absent)")
    parser.add_argument("--out")
    args = parser.parse_args()
    for path, what in [(db, "results database") for db in args.db] + [(args.published, "published results")]:
        if not os.path.isfile(path):
            print(f"{path}: no such {what}", file=sys.stderr)
            return 2
    runs = load_runs(args.db)[0]  # one call: a trial in several databases counts once
    with open(args.published) as f:
        published = yaml.safe_load(f)
    same_machine = None
    if os.path.isfile(args.same_machine):
        with open(args.same_machine) as f:
            same_machine = yaml.safe_load(f)
    text = build(runs, published, same_machine)
    write_or_print(args.out, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
