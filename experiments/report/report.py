#!/usr/bin/python3
"""bboe report DIR [DIR...] --out OUTDIR: figures and tables of one or more sweeps (their
DIR/results.db, a run repeated across them counted once), and the check of the seed paper's and
the official Table II's claims. For whatever planners the sweeps hold, per scenario group:

  success_<group>.png                     success against time (Planner Arena's curves)
  distributions_<group>.png               time and cost of the solved runs

and the paper's figures where their planners are present:

  fig5_time_success.png, fig5_cost.png    the four difficulties, main planners (paper Fig. 5)
  fig6_unicycle_car.png                   unicycle / car-with-trailer panels   (paper Fig. 6)
  fig7_ablation_time_success.png,
  fig7_ablation_cost.png                  the ablation planners, with BBoE     (paper Fig. 7)
  tables.md, tables.tex                   Table I and Table II forms, with medians and 95 % CIs
  summary.md                              every claim with its verdict, test and numbers
"""

import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "official"))

from claims import paper_claims  # noqa: E402
from figures import bubble_chart, cost_chart, distributions, success_over_time, vehicle_panels  # noqa: E402
from verdicts import ACROSS_SWEEPS, NOT_EVALUATED, arms_of, judge, markdown  # noqa: E402
from results_data import ABLATION_PLANNERS, DIFFICULTIES, VEHICLES, group_of, load_runs, summarise  # noqa: E402
from tables import anytime_table, grid_table, row_table  # noqa: E402
from official_claims import official_claims  # noqa: E402
from atomic_write import write  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results_dirs", nargs="+")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    dbs = [os.path.join(d, "results.db") for d in args.results_dirs]
    for db in dbs:
        if not os.path.isfile(db):
            print(f"error: {db}: no results database", file=sys.stderr)
            return 2
    os.makedirs(args.out, exist_ok=True)
    runs, config_order = load_runs(dbs)
    if not runs:
        print(f"error: {', '.join(dbs)}: no finished runs yet", file=sys.stderr)
        return 1
    summaries = summarise(runs)
    present_groups = {group_of(r.experiment) for r in runs}
    configs = [c for c in config_order if any(k[1] == c for k in summaries)]
    difficulties = [d for d in DIFFICULTIES if d in present_groups]
    vehicles = [v for v in VEHICLES if v in present_groups]
    randomized = [f"random_{d}" for d in DIFFICULTIES if f"random_{d}" in present_groups]
    main_configs = [c for c in configs if c.split("[")[0] not in ABLATION_PLANNERS]
    ablation_configs = [c for c in configs if c.split("[")[0] in ABLATION_PLANNERS or c.split("[")[0] == "bboe"]
    written = []

    def figure(name, draw, *draw_args):
        path = os.path.join(args.out, name)
        draw(*draw_args, path)
        written.append(name)

    if difficulties and main_configs:
        figure("fig5_time_success.png", bubble_chart, summaries, difficulties, main_configs, "Time and success per difficulty")
        figure("fig5_cost.png", cost_chart, summaries, difficulties, main_configs, "Solution cost per difficulty")
    if vehicles:
        figure("fig6_unicycle_car.png", vehicle_panels, summaries, vehicles, configs)
    if difficulties and any(c.split("[")[0] in ABLATION_PLANNERS for c in configs):
        figure("fig7_ablation_time_success.png", bubble_chart, summaries, difficulties, ablation_configs, "Ablations: time and success")
        figure("fig7_ablation_cost.png", cost_chart, summaries, difficulties, ablation_configs, "Ablations: solution cost")

    for group in sorted(present_groups):
        in_group = [r for r in runs if group_of(r.experiment) == group]
        group_configs = [c for c in configs if any(r.config == c for r in in_group)]
        figure(f"success_{group}.png", success_over_time, in_group, group, group_configs)
        figure(f"distributions_{group}.png", distributions, in_group, group, group_configs)

    md, tex = [f"# Tables for {', '.join(args.results_dirs)}", ""], []
    if difficulties:
        m, t = grid_table(summaries, difficulties, configs, "Per difficulty (Table I form).")
        md += [m, ""]
        tex += [t]
    n_configs = [c for c in configs if c.startswith("bboe[") and "N=" in c]
    if len(n_configs) >= 2 and difficulties:
        m, t = grid_table(summaries, difficulties, n_configs, "Ablation over the skip N (paper Table I).")
        md += [m, ""]
        tex += [t]
    groups = difficulties + vehicles + randomized + sorted(present_groups - set(difficulties + vehicles + randomized))
    for c in configs:
        caption = f"{c}{', randomized worlds (paper Table II)' if randomized else ''}."
        m, t = row_table(summaries, groups, c, caption)
        md += [m, ""]
        tex += [t]
    anytime = anytime_table(runs, groups)
    if anytime:
        md += [anytime, ""]
    write(os.path.join(args.out, "tables.md"), "\n".join(md))
    write(os.path.join(args.out, "tables.tex"), "\n".join(tex))
    written += ["tables.md", "tables.tex"]

    curves = [name for name in written if name.startswith("success_")]
    figures_md = "\n".join(f"![{name}]({name})" for name in written if name.endswith(".png") and name not in curves)
    claims, skipped = claims_for(runs)
    title, verdicts = markdown(claims, "The seed paper's and the official Table II's claims against these results").split("\n", 1)
    curves_md = "\n".join(f"![{name}]({name})" for name in curves)
    write(os.path.join(args.out, "summary.md"),
          f"{title}\n\nSuccess over time per scenario group comes first: the verdicts below test cut-offs of it.\n\n"
          f"{curves_md}\n{verdicts}"
          + f"\n{skipped}\n\nData: {', '.join(dbs)}: {len(runs)} runs, {sum(r.solved for r in runs)} solved. "
          f"Tables: [tables.md](tables.md), [tables.tex](tables.tex).\n\n{figures_md}\n")
    written.append("summary.md")
    for name in written:
        print(os.path.join(args.out, name))
    return 0


def claims_for(runs):
    """The claims these runs test, judged (Holm over them alone), and one line naming how many
    were skipped. The official Table II's claims join only when an official_table2 sweep is
    among the runs: its published counts are no test of a user's own sweep."""
    official = official_claims(runs) if any(r.sweep.startswith("official_table2") for r in runs) else []
    judged = judge(paper_claims(arms_of(runs)) + official)
    tested = [c for c in judged if c.verdict != NOT_EVALUATED]
    untested = [c for c in judged if c.verdict == NOT_EVALUATED]
    across = sum(any(cell.evidence.startswith(ACROSS_SWEEPS) for cell in c.cells) for c in untested)
    line = (f"Skipped {len(untested)} claims of {len(judged)}: {len(untested) - across} hold no runs here, {across} only arms "
            f"that no one sweep ran together (never pooled across sweeps); the official Table II's "
            f"{'included' if official else 'left out: no official_table2 sweep'}.")
    return tested, line


if __name__ == "__main__":
    sys.exit(main())
