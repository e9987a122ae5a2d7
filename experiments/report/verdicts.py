"""Claims as families of one-sided tests, each cell judged after Holm's correction.

A cell compares two arms (or one arm with a threshold) on one metric:
  success  Fisher's exact test on solved/unsolved counts;
  time     Mann-Whitney U on times, unsolved runs ranked as +inf (censored at the budget);
           "a is f times faster than b" compares f * time(a) with time(b);
  cost     Mann-Whitney U on path costs, runs without a path ranked as +inf;
  rate     an exact binomial test of one arm's success rate against a threshold.
Each cell is tested in both directions at ALPHA. Holm's step-down correction runs once over
all 2m p-values of one report (both directions of every tested cell), which bounds the
family-wise error by ALPHA; correcting each direction apart bounds it by 2 ALPHA. A cell is
  confirmed       when its confirming test survives the correction;
  refuted         when the reverse test does;
  inconclusive    when neither does, or an arm has fewer than MIN_TRIALS runs;
  not separable   when both arms solved every run, or neither solved any (success), or
                  neither solved any (time, cost): no test can tell them apart.
A claim over several cells is refuted when any cell is; confirmed when every separable cell is
(and one is) and none lacks its data; not separable when no cell is separable; not evaluated
when no cell has data; else inconclusive. A group of several worlds (the official tiers, the
randomized groups) is tested world by world: Cochran-Mantel-Haenszel for success, van Elteren's
stratified rank test for time and cost. Arms are compared within one sweep (manifest), on that
sweep's own copies of their runs; arms no sweep ran together are not compared: the cell is not
evaluated, and says why. Arms run under different time limits are compared
at the smaller one, run by run: a run solved after it counts as unsolved, whatever its own
budget was."""

import math
from dataclasses import dataclass, field

from significance import (ALPHA, MIN_TRIALS, cmh_greater_p, hodges_lehmann_ratio, holm, less_p, rate_above_p,
                          rate_below_p, stratified_less_p, success_difference, success_greater_p, wilson95)
from results_data import group_of, median

CONFIRMED, REFUTED, INCONCLUSIVE, NOT_SEPARABLE, NOT_EVALUATED = (
    "confirmed", "refuted", "inconclusive", "not separable", "not evaluated")
# How a cell whose arms no one sweep ran begins its evidence.
ACROSS_SWEEPS = "not compared: arms from different sweeps"


@dataclass
class Arm:
    """One configuration's runs on one scenario group: (solved, time, cost[, budget]) per run; time
    and cost are None when unsolved. Published data may hold counts only (times None)."""
    label: str
    runs: int
    solved: int
    times: list = None   # per run, None when unsolved
    costs: list = None
    budget: float = math.inf  # the smallest time limit among its runs
    # {sweep (manifest): this arm as that sweep ran it}, in the order the sweeps were read; None
    # when unknown (published data, databases that do not name their manifest).
    per_sweep: dict = None
    strata: list = None  # per run, the world it ran in; None when unknown

    @classmethod
    def of(cls, label, outcomes, per_sweep=None, strata=None):
        outcomes = [tuple(o) + (math.inf,) * (4 - len(o)) for o in outcomes]
        return cls(label, len(outcomes), sum(1 for s, _, _, _ in outcomes if s),
                   [t if s else None for s, t, _, _ in outcomes], [c if s else None for s, _, c, _ in outcomes],
                   min((b for _, _, _, b in outcomes), default=math.inf), per_sweep,
                   list(strata) if strata is not None else None)

    @classmethod
    def of_runs(cls, label, runs):
        """An arm of loaded runs (results_data.Run): pooled, one run per trial, and as each sweep
        that ran some of them ran them (each trial's copy in that sweep)."""
        by_sweep = {}
        for r in runs:
            for sweep, outcome in r.copies.items():
                outcomes, worlds = by_sweep.setdefault(sweep, ([], []))
                outcomes.append(outcome)
                worlds.append(r.experiment)
        per_sweep = ({sweep: cls.of(label, outcomes, None, worlds) for sweep, (outcomes, worlds) in by_sweep.items()}
                     if runs and all(r.copies for r in runs) else None)
        return cls.of(label, [r.outcome() for r in runs], per_sweep, [r.experiment for r in runs])

    def censored_at(self, limit):
        """The same runs judged at budget `limit`: a solution found after it was not found. Run by
        run, since an arm may pool runs under several budgets (its own is their smallest)."""
        if self.times is None:
            return self
        keep = [t is not None and t <= limit for t in self.times]
        return Arm(self.label, self.runs, sum(keep), [t if k else None for t, k in zip(self.times, keep)],
                   [c if k else None for c, k in zip(self.costs, keep)], min(limit, self.budget), None,
                   self.strata)

    def describe(self):
        rate = f"{self.solved}/{self.runs}"
        if self.times is None:
            return f"{self.label} {rate}"
        solved_times = [t for t in self.times if t is not None]
        solved_costs = [c for c in self.costs if c is not None]
        t = f", median time {median(solved_times):.3g} s" if solved_times else ""
        c = f", median cost {median(solved_costs):.3g}" if solved_costs else ""
        return f"{self.label} {rate}{t}{c}"


@dataclass
class Cell:
    group: str
    metric: str
    text: str                 # "bboe[k_bias=0.85] faster than gbrrt"
    evidence: str
    p_confirm: float = math.nan
    p_refute: float = math.nan
    status: str = ""          # "" when tested; else its verdict before any test
    verdict: str = ""
    adjusted: tuple = (math.nan, math.nan)
    # Time and cost: "0.62 [0.51, 0.74]", a's values over b's (Hodges-Lehmann); success: a's rate
    # minus b's, "+0.25 [-0.05, +0.49]" (Newcombe); rate: the rate (Wilson).
    effect: str = ""


def _shared_worlds(a, b):
    """The worlds both arms ran in, when their runs are spread over several (the official tiers'
    10 worlds x 5 repeats, the randomized groups): runs of one world are not independent trials
    of the group, so such cells are tested world by world (CMH, van Elteren). Empty otherwise."""
    if a.strata is None or b.strata is None:
        return []
    worlds = sorted(set(a.strata) & set(b.strata))
    return worlds if len(worlds) > 1 else []


def _in(arm, world, values):
    return [v for v, w in zip(values, arm.strata) if w == world]


def _too_few(*arms):
    return any(a.runs < MIN_TRIALS for a in arms)


def compare(group, metric, a, b, factor=1.0):
    """Cell: a better than b on metric (success higher, time or cost lower; time by factor)."""
    if a is None or b is None:
        missing = " and ".join(x for x, arm in (("a", a), ("b", b)) if arm is None)
        return Cell(group, metric, "", f"no data ({missing})", status=NOT_EVALUATED)
    # Two sweeps differ in more than their planners (the load beside each trial, the budget,
    # what else ran): a comparison holds within one sweep, on that sweep's own copies of the
    # runs: of the sweeps that ran both arms, the one with the most runs of the smaller arm,
    # then the first read.
    sweep = ""
    if a.per_sweep is not None and b.per_sweep is not None:
        shared = [s for s in a.per_sweep if s in b.per_sweep]
        if not shared:
            return Cell(group, metric, "", f"{ACROSS_SWEEPS}, none ran both ({a.label}: "
                        f"{', '.join(a.per_sweep)}; {b.label}: {', '.join(b.per_sweep)})", status=NOT_EVALUATED)
        sweep = max(shared, key=lambda s: min(a.per_sweep[s].runs, b.per_sweep[s].runs))
        a, b = a.per_sweep[sweep], b.per_sweep[sweep]
    # Arms run under different budgets are compared at the smaller one.
    limit = min(a.budget, b.budget)
    a, b = a.censored_at(limit), b.censored_at(limit)
    word = {"success": "higher success than", "time": "faster than", "cost": "cheaper than"}[metric]
    text = f"{a.label} {word} {b.label}" if factor == 1.0 else f"{a.label} {factor:g}x faster than {b.label}"
    cell = Cell(group, metric, text, f"{a.describe()}; {b.describe()}" + (f" (sweep {sweep})" if sweep else ""))
    worlds = _shared_worlds(a, b)
    if worlds:
        cell.evidence += f" (stratified by world: {len(worlds)})"
    if metric == "success":
        cell.effect = difference_text(*success_difference(a.solved, a.runs, b.solved, b.runs))
        if (a.solved == a.runs and b.solved == b.runs) or (a.solved == 0 and b.solved == 0):
            cell.status = NOT_SEPARABLE
        elif _too_few(a, b):
            cell.status = INCONCLUSIVE
        elif worlds:
            tables = [(sum(t is not None for t in _in(a, w, a.times)), len(_in(a, w, a.times)),
                       sum(t is not None for t in _in(b, w, b.times)), len(_in(b, w, b.times))) for w in worlds]
            cell.p_confirm = cmh_greater_p(tables)
            cell.p_refute = cmh_greater_p([(sb, nb, sa, na) for sa, na, sb, nb in tables])
        else:
            cell.p_confirm = success_greater_p(a.solved, a.runs, b.solved, b.runs)
            cell.p_refute = success_greater_p(b.solved, b.runs, a.solved, a.runs)
        return cell
    if a.times is None or b.times is None:
        cell.status = NOT_EVALUATED
        cell.evidence += " (no per-trial data)"
        return cell
    if a.solved == 0 and b.solved == 0:
        cell.status = NOT_SEPARABLE
        return cell
    if _too_few(a, b):
        cell.status = INCONCLUSIVE
        return cell
    values = (lambda arm: arm.times) if metric == "time" else (lambda arm: arm.costs)
    # "f times faster": f * time(a) against time(b); beyond b's budget b's time is unknown, so
    # such a scaled time ranks with b's unsolved runs, never below them.
    xa = [math.inf if v is None or (metric == "time" and factor * v >= limit) else factor * v for v in values(a)]
    xb = [math.inf if v is None else v for v in values(b)]
    if worlds:
        by_world = [(_in(a, w, xa), _in(b, w, xb)) for w in worlds]
        cell.p_confirm = stratified_less_p(by_world)
        cell.p_refute = stratified_less_p([(y, x) for x, y in by_world])
    else:
        cell.p_confirm, cell.p_refute = less_p(xa, xb), less_p(xb, xa)
    cell.effect = effect_text(*hodges_lehmann_ratio([math.inf if v is None else v for v in values(a)], xb))
    return cell


def effect_text(estimate, low, high):
    """A ratio and its interval as a table shows it: "0.62 [0.51, 0.74]"."""
    return f"{estimate:.3g} [{low:.3g}, {high:.3g}]"


def difference_text(estimate, low, high):
    """A difference of rates and its interval: "+0.25 [-0.05, +0.49]"."""
    return f"{estimate:+.2f} [{low:+.2f}, {high:+.2f}]"


def rate(group, a, threshold, below=True):
    """Cell: a's success rate below (or above) threshold."""
    if a is None:
        return Cell(group, "rate", "", "no data", status=NOT_EVALUATED)
    word = "below" if below else "above"
    cell = Cell(group, "rate", f"{a.label} success {word} {100 * threshold:.0f} %", a.describe())
    cell.effect = effect_text(a.solved / a.runs, *wilson95(a.solved, a.runs)) if a.runs else ""
    if a.runs < MIN_TRIALS:
        cell.status = INCONCLUSIVE
        return cell
    low, high = rate_below_p(a.solved, a.runs, threshold), rate_above_p(a.solved, a.runs, threshold)
    cell.p_confirm, cell.p_refute = (low, high) if below else (high, low)
    return cell


@dataclass
class Claim:
    source: str
    text: str
    cells: list = field(default_factory=list)
    verdict: str = ""


def judge(claims):
    """Holm once over both directions of every tested cell of these claims, then each cell's and
    claim's verdict."""
    tested = [c for claim in claims for c in claim.cells if not c.status]
    adjusted = holm([c.p_confirm for c in tested] + [c.p_refute for c in tested])
    confirm, refute = adjusted[:len(tested)], adjusted[len(tested):]
    for c, pc, pr in zip(tested, confirm, refute):
        c.adjusted = (pc, pr)
        c.verdict = CONFIRMED if pc < ALPHA else REFUTED if pr < ALPHA else INCONCLUSIVE
    for claim in claims:
        for c in claim.cells:
            if c.status:
                c.verdict = c.status
        claim.verdict = aggregate([c.verdict for c in claim.cells])
    return claims


def aggregate(verdicts):
    evaluated = [v for v in verdicts if v != NOT_EVALUATED]
    if not evaluated:
        return NOT_EVALUATED
    if REFUTED in evaluated:
        return REFUTED
    separable = [v for v in evaluated if v != NOT_SEPARABLE]
    if not separable:
        return NOT_SEPARABLE if len(evaluated) == len(verdicts) else INCONCLUSIVE
    if all(v == CONFIRMED for v in separable) and len(evaluated) == len(verdicts):
        return CONFIRMED
    return INCONCLUSIVE


def markdown(claims, title):
    """The claims with their verdicts, tests and numbers; cells grouped under each claim."""
    counts = {}
    for claim in claims:
        counts[claim.verdict] = counts.get(claim.verdict, 0) + 1
    order = [CONFIRMED, REFUTED, INCONCLUSIVE, NOT_SEPARABLE, NOT_EVALUATED]
    lines = [f"# {title}", "",
             ("Verdicts: " + ", ".join(f"{counts[v]} {v}" for v in order if v in counts) + "." if counts
              else "Verdicts: none; no claim is tested by these results."), "",
             f"How they are tested: one-sided tests at alpha = {ALPHA}, in both directions, Holm-corrected once "
             f"across both directions of every tested cell of this report; at least {MIN_TRIALS} runs per arm; time and cost ranked with unsolved runs as "
             "+inf (Mann-Whitney U), success by Fisher's exact test, rates by an exact binomial test. "
             "Groups of several worlds are tested world by world (Cochran-Mantel-Haenszel for success, van Elteren for time "
             "and cost). Each k_bias is judged on its own; arms are compared within one sweep, on its own runs (a trial two sweeps "
             "share is read as the cell's sweep ran it), never across sweeps; arms under different time limits "
             "are compared at the smaller, run by run. "
             "A claim is refuted if any cell is, confirmed if every separable cell is and none lacks data, "
             "not separable if no cell is (all at 100 % or all at 0 %). "
             "Effect sizes, each with its 95 % interval: time and cost cells give a's values over b's, the Hodges-Lehmann "
             "ratio (the median of all pairwise ratios, unsolved runs as +inf); success cells a's success rate minus b's "
             "over all their runs (Newcombe's interval); rate cells the rate (Wilson's interval).", ""]
    for claim in claims:
        lines.append(f"## {claim.text}: **{claim.verdict}**")
        lines.append(f"Source: {claim.source}.")
        lines.append("")
        lines.append("| scenario | cell | verdict | p (confirm; refute), Holm | effect, 95 % | numbers |")
        lines.append("|---|---|---|---|---|---|")
        for c in claim.cells:
            p = "" if c.status else f"{c.adjusted[0]:.3g}; {c.adjusted[1]:.3g}"
            lines.append(f"| {c.group} | {c.text or '-'} | {c.verdict} | {p} | {c.effect or '-'} | {c.evidence} |")
        lines.append("")
    return "\n".join(lines) + "\n"


def arms_of(runs):
    """{(group, config label): Arm} of loaded runs (results_data.load_runs)."""
    grouped = {}
    for r in runs:
        grouped.setdefault((group_of(r.experiment), r.config), []).append(r)
    return {key: Arm.of_runs(key[1], in_arm) for key, in_arm in grouped.items()}
