#!/usr/bin/python3
"""bboe report DIR --out OUTDIR: the paper's figures and tables, and the check of its claims,
from a sweep's DIR/results.db. Figures are drawn only for the data present:

  fig5_time_success.png, fig5_cost.png    the four difficulties, main planners (paper Fig. 5)
  fig6_unicycle_car.png                   unicycle / car-with-trailer panels   (paper Fig. 6)
  fig7_ablation_time_success.png,
  fig7_ablation_cost.png                  the ablation planners, with BBoE     (paper Fig. 7)
  tables.md, tables.tex                   Table I and Table II forms, with medians and 95 % CIs
  summary.md                              the claims, confirmed or not, with the numbers
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from claims import claims_markdown  # noqa: E402
from figures import bubble_chart, cost_chart, vehicle_panels  # noqa: E402
from results_data import ABLATION_PLANNERS, DIFFICULTIES, VEHICLES, group_of, load_runs, summarise  # noqa: E402
from tables import grid_table, row_table  # noqa: E402


def write(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results_dir")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    db = os.path.join(args.results_dir, "results.db")
    if not os.path.isfile(db):
        print(f"error: {db}: no results database", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    runs, config_order = load_runs(db)
    if not runs:
        print(f"error: {db}: no finished runs yet", file=sys.stderr)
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

    md, tex = [f"# Tables for {args.results_dir}", ""], []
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
    write(os.path.join(args.out, "tables.md"), "\n".join(md))
    write(os.path.join(args.out, "tables.tex"), "\n".join(tex))
    written += ["tables.md", "tables.tex"]

    figures_md = "\n".join(f"![{name}]({name})" for name in written if name.endswith(".png"))
    write(os.path.join(args.out, "summary.md"),
          claims_markdown(summaries) + f"\n{len(runs)} runs, {sum(r.solved for r in runs)} solved. "
          f"Tables: [tables.md](tables.md), [tables.tex](tables.tex).\n\n{figures_md}\n")
    written.append("summary.md")
    for name in written:
        print(os.path.join(args.out, name))
    return 0


if __name__ == "__main__":
    sys.exit(main())
