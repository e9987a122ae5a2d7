#!/usr/bin/python3
"""Our rerun of the official BBoE benchmark beside its published numbers.

  side_by_side.py RESULTS_DB [--published FILE] [--out FILE.md]

RESULTS_DB is the results.db of `bboe sweep experiments/official_table2.yaml`. The published
numbers are experiments/official/published_results.yaml, transcribed from the official
repository's README and logs (its header names the source). Times are those of the first
solution over successful trials, as the official logs and tools/summarize_log.py report them,
so a planner that solves fewer trials is not credited for the hard ones it missed.
"""

import argparse
import os
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "report"))
from results_data import load_runs, mean, median  # noqa: E402

COLUMNS = ["unicycle", "easy", "medium", "hard", "very_hard"]
COLUMN_TITLES = {"unicycle": "Unicycle (fixed world)", "easy": "Easy tier", "medium": "Medium tier", "hard": "Hard tier",
                 "very_hard": "Very hard tier"}

# Our configuration (planner and the parameters that tell rows apart) -> the official row it reruns.
ROWS = [
    ("BBoE", "bboe", {"skip_tried": None}),
    ("BBoE", "bboe", {"skip_tried": True}),
    (None, "bboe_table", {}),
    ("GBRRT-MC", "gbrrt", {"propagations": 40}),
    (None, "gbrrt", {"propagations": 20}),
    (None, "gbrrt", {"propagations": 10}),
    ("GBRRT-EB", "gbrrt_eb", {}),
    ("RRT-MC", "rrt", {}),
    ("RRT-EB", "rrt_eb", {}),
    ("BoE", "boe", {}),
    (None, "ompl.rrt", {}),
]
# Official rows with no counterpart here yet, listed so that the gaps show.
UNMATCHED_OFFICIAL = ["SST-MC", "SST-EB", "Db-RRT-F", "Db-RRT-C"]


def column_of(experiment):
    """The official column of one of our scenario labels: "unicycle" or a tier ("very_hard_47131")."""
    if experiment == "unicycle":
        return "unicycle"
    tier = experiment.rsplit("_", 1)[0]
    return tier if tier in COLUMNS else None


def matches(run, planner, params):
    if run.planner != planner:
        return False
    return all(run.params.get(key) == value for key, value in params.items())


def summary(runs):
    times = [r.time for r in runs if r.solved]
    costs = [r.cost for r in runs if r.solved]
    return {"trials": len(runs), "successes": len(times), "mean": mean(times), "median": median(times),
            "cost": mean(costs)}


def fmt_time(x):
    return "-" if x != x else f"{x:.3f}"


def fmt_rate(s):
    return "-" if not s["trials"] else f"{100.0 * s['successes'] / s['trials']:.0f} % ({s['successes']}/{s['trials']})"


def config_label(planner, params):
    shown = {k: v for k, v in params.items() if v is not None}
    return planner + ("[" + ", ".join(f"{k}={v}" for k, v in shown.items()) + "]" if shown else "")


def ratio(a, b):
    return "-" if a != a or b != b or b == 0 else f"{a / b:.2f}"


def build(runs, published):
    by_column = {c: [r for r in runs if column_of(r.experiment) == c] for c in COLUMNS}
    out = []
    out.append("| column | official row | ours | ours: success | ours: mean / median time (s) | ours: mean cost "
               "| official: success | official: mean / median time (s) | official: mean cost |")
    out.append("|---|---|---|---|---|---|---|---|---|")
    ours_by_row = {}
    for column in COLUMNS:
        logged = published["from_logs"].get(column, {})
        for official, planner, params in ROWS:
            mine = summary([r for r in by_column[column] if matches(r, planner, params)])
            if not mine["trials"]:
                continue
            ours_by_row[(column, planner, tuple(sorted(params.items(), key=str)))] = mine
            theirs = logged.get(official) if official else None
            their_rate = (f"{100.0 * theirs['successes'] / theirs['trials']:.0f} % ({theirs['successes']}/{theirs['trials']})"
                          if theirs else "-")
            their_time = (f"{fmt_time(theirs['mean_time_s'])} / {fmt_time(theirs['median_time_s'])}" if theirs and
                          theirs["mean_time_s"] is not None else "-")
            their_cost = f"{theirs['mean_cost']:.1f}" if theirs and theirs["mean_cost"] is not None else "-"
            our_cost = "-" if mine["cost"] != mine["cost"] else f"{mine['cost']:.1f}"
            out.append(f"| {COLUMN_TITLES[column]} | {official or '(ours only)'} | {config_label(planner, params)} | "
                       f"{fmt_rate(mine)} | {fmt_time(mine['mean'])} / {fmt_time(mine['median'])} | {our_cost} | "
                       f"{their_rate} | {their_time} | {their_cost} |")
        for official in UNMATCHED_OFFICIAL:
            theirs = logged.get(official)
            if theirs:
                out.append(f"| {COLUMN_TITLES[column]} | {official} | not built here | - | - | - | "
                           f"{100.0 * theirs['successes'] / theirs['trials']:.0f} % ({theirs['successes']}/{theirs['trials']}) | "
                           f"{fmt_time(theirs['mean_time_s'])} / {fmt_time(theirs['median_time_s'])} | {theirs['mean_cost']:.1f} |")

    out.append("")
    out.append("BBoE against GBRRT-MC within each implementation (mean time of the first solution, successful "
               "trials; below 1: BBoE is faster):")
    out.append("")
    out.append("| column | ours: bboe / gbrrt[propagations=40] | ours: bboe[skip_tried] / gbrrt[propagations=40] "
               "| official: BBoE / GBRRT-MC | BBoE leads in both? |")
    out.append("|---|---|---|---|---|")
    for column in COLUMNS:
        bboe = summary([r for r in by_column[column] if matches(r, "bboe", {"skip_tried": None})])
        tried = summary([r for r in by_column[column] if matches(r, "bboe", {"skip_tried": True})])
        gbrrt = summary([r for r in by_column[column] if matches(r, "gbrrt", {"propagations": 40})])
        logged = published["from_logs"].get(column, {})
        theirs = (logged["BBoE"]["mean_time_s"] / logged["GBRRT-MC"]["mean_time_s"]) if "BBoE" in logged and "GBRRT-MC" in logged else float("nan")
        ours = bboe["mean"] / gbrrt["mean"] if gbrrt["mean"] == gbrrt["mean"] and gbrrt["mean"] > 0 else float("nan")
        both = "-" if ours != ours or theirs != theirs else ("yes" if ours < 1 and theirs < 1 else "no")
        out.append(f"| {COLUMN_TITLES[column]} | {ratio(bboe['mean'], gbrrt['mean'])} | {ratio(tried['mean'], gbrrt['mean'])} | "
                   f"{'-' if theirs != theirs else f'{theirs:.2f}'} | {both} |")
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("db")
    parser.add_argument("--published", default=os.path.join(HERE, "published_results.yaml"))
    parser.add_argument("--out")
    args = parser.parse_args()
    for path, what in ((args.db, "results database"), (args.published, "published results")):
        if not os.path.isfile(path):
            print(f"{path}: no such {what}", file=sys.stderr)
            return 2
    runs, _ = load_runs(args.db)
    with open(args.published) as f:
        published = yaml.safe_load(f)
    text = build(runs, published)
    if args.out:
        tmp = args.out + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, args.out)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
