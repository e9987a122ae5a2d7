"""The paper's claims (Sec. IV), each checked against the sweep's numbers. A claim whose data is
not in this database is reported as not evaluated, never as confirmed."""

import math

from results_data import mean

CLUTTERED = ["hard", "very_hard"]


def _time(s):
    """Mean time over solved runs; a configuration that solved nothing is slower than any other."""
    return mean(s.times) if s.times else math.inf


def _fmt(config, s):
    return f"{config}: {100 * s.success:.0f} % ({s.solved}/{s.runs}), {_time(s):.2f} s"


def _configs_of(summaries, group, planner):
    return {c: s for (g, c), s in summaries.items() if g == group and c.split("[")[0] == planner}


def _param(config, key):
    """A parameter's value from a label such as bboe[N=500,k_bias=0.85]."""
    if "[" not in config:
        return None
    for item in config[config.index("[") + 1:-1].split(","):
        k, _, v = item.partition("=")
        if k == key:
            return float(v)
    return None


def success_order(summaries):
    bboe, gbrrt, rrt = (_configs_of(summaries, "very_hard", p) for p in ("bboe", "gbrrt", "rrt"))
    if not (bboe and gbrrt and rrt):
        return None, "needs bboe, gbrrt and rrt on very_hard"
    best = max(bboe.items(), key=lambda kv: kv[1].success)
    g, r = next(iter(gbrrt.values())), next(iter(rrt.values()))
    ok = best[1].success >= g.success >= r.success
    return ok, f"best BBoE {_fmt(*best)}; {_fmt('gbrrt', g)}; {_fmt('rrt', r)}"


def bboe_fastest(summaries):
    groups = sorted({g for (g, _) in summaries})
    lines, verdicts = [], []
    for g in groups:
        bboe = _configs_of(summaries, g, "bboe")
        peers = {**_configs_of(summaries, g, "gbrrt"), **_configs_of(summaries, g, "rrt")}
        if not bboe or not peers:
            continue
        fastest_peer = min(_time(s) for s in peers.values())
        slowest_bboe = max(bboe.items(), key=lambda kv: _time(kv[1]))
        ok = _time(slowest_bboe[1]) < fastest_peer
        verdicts.append(ok)
        lines.append(f"{g}: slowest BBoE {_fmt(*slowest_bboe)} vs fastest of GBRRT/RRT {fastest_peer:.2f} s "
                     f"({'yes' if ok else 'no'})")
    if not verdicts:
        return None, "needs bboe and gbrrt or rrt on a common scenario"
    return all(verdicts), "; ".join(lines)


def n_500_beats_100(summaries):
    lines, verdicts = [], []
    for g in CLUTTERED:
        by_n = {_param(c, "N"): s for c, s in _configs_of(summaries, g, "bboe").items()}
        if 100 not in by_n or 500 not in by_n:
            continue
        a, b = by_n[500], by_n[100]
        ok = a.success > b.success or (a.success == b.success and _time(a) < _time(b))
        verdicts.append(ok)
        lines.append(f"{g}: {_fmt('N=500', a)} vs {_fmt('N=100', b)} ({'yes' if ok else 'no'})")
    if not verdicts:
        return None, "needs bboe with N=100 and N=500 on hard or very_hard"
    return all(verdicts), "; ".join(lines)


def k_bias_085_balanced(summaries):
    by_k = {_param(c, "k_bias"): (c, s) for c, s in _configs_of(summaries, "very_hard", "bboe").items() if _param(c, "N") is None}
    if 0.85 not in by_k or len(by_k) < 2:
        return None, "needs bboe at k_bias 0.85 and another k_bias on very_hard"
    # Most balanced: the highest success, ties broken by the shorter mean time.
    best = max(by_k.values(), key=lambda cs: (cs[1].success, -_time(cs[1])))
    return best[0] == by_k[0.85][0], "; ".join(_fmt(c, s) for c, s in sorted(by_k.values()))


RARE_SUCCESS = 0.25


def no_strategy_rare(summaries):
    runs = solved = 0
    lines = []
    for (g, c), s in sorted(summaries.items()):
        if c.split("[")[0] in ("bboe_no_strategy", "bboe_uni_no_strategy"):
            runs += s.runs
            solved += s.solved
            lines.append(f"{g}/{_fmt(c, s)}")
    if runs == 0:
        return None, "needs bboe_no_strategy or bboe_uni_no_strategy"
    return solved / runs <= RARE_SUCCESS, f"overall {solved}/{runs} solved (threshold {100 * RARE_SUCCESS:.0f} %): " + "; ".join(lines)


CLAIMS = [
    ("BBoE's success >= GBRRT's >= RRT's on very_hard", success_order),
    ("BBoE (every k_bias) faster than GBRRT and RRT on every scenario", bboe_fastest),
    ("N = 500 better than N = 100 in clutter (higher success, or equal success and faster)", n_500_beats_100),
    ("k_bias 0.85 the most balanced on very_hard (highest success, ties by time)", k_bias_085_balanced),
    (f"the no-strategy ablations rarely succeed (<= {100 * RARE_SUCCESS:.0f} % of runs)", no_strategy_rare),
]


def claims_markdown(summaries):
    lines = ["# The paper's claims against these results", "",
             "Times are means over solved runs; a configuration that solved nothing counts as slowest.", ""]
    for text, check in CLAIMS:
        ok, evidence = check(summaries)
        verdict = "not evaluated" if ok is None else ("**confirmed**" if ok else "**not confirmed**")
        lines.append(f"- {text}: {verdict}. {evidence}.")
    return "\n".join(lines) + "\n"
