"""Tables in the form of the paper's Table I (configuration x difficulty cells of time, success
and cost) and Table II (one row per scenario group: mean [min, max] of time and cost, success),
in Markdown and LaTeX, with medians and 95 % confidence intervals added."""

import math

from results_data import group_of, mean, median
from significance import mean_ci95 as ci95, wilson95


def _num(x, digits=2):
    return "–" if x is None or math.isnan(x) else f"{x:.{digits}f}"


def _mm(values):
    """mean [min, max] of solved runs."""
    return "–" if not values else f"{_num(mean(values))} [{_num(min(values))}, {_num(max(values))}]"


def _spread(values):
    """median, mean ± 95 % CI half-width."""
    return "–" if not values else f"{_num(median(values))}; {_num(mean(values))} ± {_num(ci95(values))}"


def _rate(s):
    low, high = wilson95(s.solved, s.runs)
    return f"{100 * s.success:.0f} ({s.solved}/{s.runs}; CI {100 * low:.0f}–{100 * high:.0f})"


def grid_table(summaries, groups, configs, caption):
    """Table I form: rows configurations, columns groups, each cell T / SR / C (means)."""
    md = [f"**{caption}** T: mean time to solution (s); SR: success rate; C: mean cost (m); solved runs only for T and C.", "",
          "| configuration | " + " | ".join(groups) + " |", "|---" * (len(groups) + 1) + "|"]
    tex = ["\\begin{tabular}{l" + "c" * len(groups) + "}", "\\toprule",
           "Configuration & " + " & ".join(g.replace("_", " ") for g in groups) + " \\\\", "\\midrule"]
    for config in configs:
        md_cells, tex_cells = [], []
        for g in groups:
            s = summaries.get((g, config))
            if s is None:
                md_cells.append("")
                tex_cells.append("")
                continue
            t, c, sr = _num(mean(s.times)), _num(mean(s.costs), 1), f"{100 * s.success:.0f}"
            md_cells.append(f"T={t} s<br>SR={sr} %<br>C={c} m")
            tex_cells.append(f"\\makecell{{T={t} s\\\\SR={sr}\\%\\\\C={c} m}}")
        md.append(f"| {config} | " + " | ".join(md_cells) + " |")
        tex.append(config.replace("_", "\\_") + " & " + " & ".join(tex_cells) + " \\\\")
    tex += ["\\bottomrule", "\\end{tabular}", f"% {caption}"]
    return "\n".join(md) + "\n", "\n".join(tex) + "\n"


def row_table(summaries, groups, config, caption):
    """Table II form for one configuration: rows groups; time and cost as mean [min, max], then
    median; mean ± 95 % CI; success with its Wilson 95 % interval."""
    md = [f"**{caption}** Each cell: mean [min, max] over solved runs; then median; mean ± 95 % CI.", "",
          "| scenario | time (s) | cost (m) | success (%) | time median; mean ± CI | cost median; mean ± CI |",
          "|---|---|---|---|---|---|"]
    tex = ["\\begin{tabular}{lccccc}", "\\toprule",
           "Scenario & Time (s) & Cost (m) & Success (\\%) & Time median; CI & Cost median; CI \\\\", "\\midrule"]
    for g in groups:
        s = summaries.get((g, config))
        if s is None:
            continue
        row = [g, _mm(s.times), _mm(s.costs), _rate(s), _spread(s.times), _spread(s.costs)]
        md.append("| " + " | ".join(row) + " |")
        tex.append(" & ".join(cell.replace("_", " ").replace("%", "\\%").replace("±", "$\\pm$").replace("–", "--") for cell in row)
                   + " \\\\")
    tex += ["\\bottomrule", "\\end{tabular}", f"% {caption}"]
    return "\n".join(md) + "\n", "\n".join(tex) + "\n"


def anytime_table(runs, groups):
    """Anytime planners (those with a progress record): first and final cost per group."""
    anytime = sorted({r.config for r in runs if r.first_cost is not None})
    if not anytime:
        return ""
    md = ["**Anytime planners: the first solution's cost and the final one at the budget** (medians over solved runs; "
          "first solution time median).", "", "| scenario | configuration | first cost | final cost | time to first (s) |",
          "|---|---|---|---|---|"]
    for g in groups:
        for config in anytime:
            mine = [r for r in runs if r.config == config and r.solved and r.first_cost is not None and group_of(r.experiment) == g]
            if mine:
                md.append(f"| {g} | {config} | {_num(median([r.first_cost for r in mine]))} | "
                          f"{_num(median([r.cost for r in mine]))} | {_num(median([r.time for r in mine]), 3)} |")
    return "\n".join(md) + "\n"

