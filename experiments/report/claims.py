"""The seed paper's claims (Sec. IV), each as a family of tested cells (see verdicts.py). The
k_bias variants are judged one by one, never as a best-of. Configurations are matched by their
exact labels, so a claim reads only the manifests it was written for."""

from verdicts import Claim, compare, rate

DIFFICULTIES = ["easy", "medium", "hard", "very_hard"]
CLUTTERED = ["hard", "very_hard"]
# Five generated worlds per difficulty (experiments/main_results_generated.yaml), tested world by
# world: the Fig. 5 claims on more than one world per difficulty.
GENERATED = [f"random_{d}" for d in DIFFICULTIES]
# This project's narrow tier (experiments/narrow_tier.yaml): the Fig. 5 claims carried to scenes
# where success rates can separate.
NARROW = ["narrow_gap", "narrow_zigzag", "bug_trap", "dead_end_corridor"]
K = ["0.75", "0.85", "0.95"]
PAPER = "seed paper"
# The narrow tier's scenes and its 2 s budget are this project's (the budget chosen from a BBoE
# pilot), so its claims test our hypotheses after Fig. 5, not the paper's.
OURS = "this project's hypothesis after the seed paper's Fig. 5 (our narrow scenes, a budget from a BBoE pilot)"


def bboe(k):
    return f"bboe[k_bias={k}]"


def cells_vs(arms, groups, metric, a_labels, b_labels, factor=1.0):
    return [compare(g, metric, arms.get((g, a)), arms.get((g, b)), factor)
            for g in groups for a in a_labels for b in b_labels if a != b]


def paper_claims(arms):
    """arms: {(group, config label): Arm}."""
    every_k = [bboe(k) for k in K]
    n = {v: f"bboe[N={v},k_bias=0.85]" for v in (100, 500, 1000)}
    claim = lambda where, text, cells: Claim(f"{PAPER}, {where}", text, cells)
    return [
        claim("Fig. 5 caption", "BBoE (each k_bias) has a higher success rate than RRT and GBRRT, on every difficulty",
              cells_vs(arms, DIFFICULTIES, "success", every_k, ["gbrrt", "rrt"])),
        claim("Fig. 5 caption", "BBoE (each k_bias) finds solutions faster than RRT and GBRRT, on every difficulty",
              cells_vs(arms, DIFFICULTIES, "time", every_k, ["gbrrt", "rrt"])),
        claim("Fig. 5 caption, on generated worlds", "BBoE (each k_bias) has a higher success rate than RRT and GBRRT, "
              "on five generated worlds of every difficulty", cells_vs(arms, GENERATED, "success", every_k, ["gbrrt", "rrt"])),
        claim("Fig. 5 caption, on generated worlds", "BBoE (each k_bias) finds solutions faster than RRT and GBRRT, "
              "on five generated worlds of every difficulty", cells_vs(arms, GENERATED, "time", every_k, ["gbrrt", "rrt"])),
        Claim(OURS, "On the narrow tier, BBoE (each k_bias) has a higher success rate than RRT and GBRRT",
              cells_vs(arms, NARROW, "success", every_k, ["gbrrt", "rrt"])),
        Claim(OURS, "On the narrow tier, BBoE (each k_bias) finds solutions faster than RRT and GBRRT",
              cells_vs(arms, NARROW, "time", every_k, ["gbrrt", "rrt"])),
        claim("Fig. 5 caption; Sec. IV-B1", "BBoE's paths are cheaper than GBRRT's and RRT's with little clutter (easy, medium)",
              cells_vs(arms, ["easy", "medium"], "cost", every_k, ["gbrrt", "rrt"])),
        claim("Sec. IV-B1", "RRT* finds lower-cost solutions than BBoE (easy, medium)",
              cells_vs(arms, ["easy", "medium"], "cost", ["rrt_star[continue_after_first=true]"], every_k)),
        claim("Sec. IV-B1", "RRT* is slower than RRT to its first solution (easy, medium)",
              cells_vs(arms, ["easy", "medium"], "time", ["rrt"], ["rrt_star[continue_after_first=true]"])),
        claim("Sec. IV-B1, B2", "BBoE 95 % is the fastest BBoE variant on easy, medium and hard",
              cells_vs(arms, ["easy", "medium", "hard"], "time", [bboe("0.95")], [bboe("0.75"), bboe("0.85")])),
        claim("Sec. IV-B3", "On very hard, BBoE 85 % succeeds more often than GBRRT and RRT (paper: 1.5x and 3x)",
              cells_vs(arms, ["very_hard"], "success", [bboe("0.85")], ["gbrrt", "rrt"])),
        claim("Sec. IV-B3", "On very hard, BBoE 85 % succeeds more often than BBoE 95 % (paper: 90 % against 50 %)",
              cells_vs(arms, ["very_hard"], "success", [bboe("0.85")], [bboe("0.95")])),
        claim("Sec. IV-B3", "On very hard, BBoE 75 % is slower than BBoE 85 %",
              cells_vs(arms, ["very_hard"], "time", [bboe("0.85")], [bboe("0.75")])),
        claim("Sec. IV-B3", "On very hard, BBoE 85 % has the cheapest paths",
              cells_vs(arms, ["very_hard"], "cost", [bboe("0.85")], [bboe("0.75"), bboe("0.95"), "gbrrt", "rrt",
                                                                      "rrt_star[continue_after_first=true]"])),
        claim("Sec. IV-B4", "On the unicycle, every BBoE variant is about 4x faster than RRT and GBRRT",
              cells_vs(arms, ["unicycle"], "time", every_k, ["gbrrt", "rrt"], factor=4.0)),
        claim("Sec. IV-B5", "On the car with trailer, every BBoE variant is about 3x faster than GBRRT",
              cells_vs(arms, ["car_with_trailer"], "time", every_k, ["gbrrt"], factor=3.0)),
        claim("Sec. IV-B5", "On the car with trailer, every BBoE variant is about 7x faster than RRT",
              cells_vs(arms, ["car_with_trailer"], "time", every_k, ["rrt"], factor=7.0)),
        claim("Sec. IV-B5", "On the car with trailer, BBoE succeeds more often than RRT and RRT* (which miss 100 %)",
              cells_vs(arms, ["car_with_trailer"], "success", every_k, ["rrt", "rrt_star[continue_after_first=true]"])),
        claim("Sec. IV-C", "Unidirectional BBoE with the strategy is faster than RRT and GBRRT",
              cells_vs(arms, DIFFICULTIES, "time", [f"bboe_uni[k_bias={k}]" for k in K], ["gbrrt", "rrt"])),
        claim("Sec. IV-C", "Without the strategy, bidirectional BBoE succeeds less often than BBoE",
              cells_vs(arms, DIFFICULTIES, "success", every_k, ["bboe_no_strategy"])),
        claim("Sec. IV-C", "Without the strategy, unidirectional BBoE solves (almost) nothing: success below 5 %",
              [rate(g, arms.get((g, "bboe_uni_no_strategy")), 0.05) for g in DIFFICULTIES]),
        claim("Sec. IV-C, Table I", "In clutter, N = 500 succeeds more often than N = 100",
              cells_vs(arms, CLUTTERED, "success", [n[500]], [n[100]])),
        claim("Sec. IV-C, Table I", "In clutter, N = 500 is faster than N = 100",
              cells_vs(arms, CLUTTERED, "time", [n[500]], [n[100]])),
        claim("Sec. IV-C, Table I", "In clutter, N = 1000 is faster than N = 100",
              cells_vs(arms, CLUTTERED, "time", [n[1000]], [n[100]])),
        claim("Sec. IV-C, Table I", "In clutter, N = 500 is faster than N = 1000 (the sweet spot)",
              cells_vs(arms, CLUTTERED, "time", [n[500]], [n[1000]])),
    ]
