# Same-machine run of the OFFICIAL BBoE implementation (Python + Numba), BBoE and GBRRT(-MC) only:
# the unicycle columns on 2026-12-16 (this header), the car and treaded columns on 2026-12-19 (the
# block before from_logs).
#
# ONLY NUMBERS ARE HERE. The official code was rebuilt and run outside this repository, under
# /tmp/official_code/ (never copied into /work/main, never committed); this file holds only the
# numbers it printed.
#
# Source: github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE (MIT licence), "BBoE: Leveraging
#   Bundle of Edges for Kinodynamic Bidirectional Motion Planning", Bangalore Raghu & Roncone, RA-L 2026.
#   Text rebuilt from the code-search read_file tool (pages concatenated), which reported commit
#   9dfbbbccd7c9a635906b46b152cecffe6ea4635b for every file used (README.md: 1192978c05d7eb79b108b48097dff006445e2a81).
#   Rebuilt verbatim (character count equal to read_file total_chars): src/utils.py, src/gbrrt.py,
#   src/bboe.py, src/Agents/UniCycle.py, src/mapf_env_square_agent_unicycle.py,
#   src/unicycle_discrete_actions.py, tools/generate_discrete_eb.py. Rebuilt in part (the parts used,
#   verbatim; unused classes left out): src/rrt.py (DynamicMatrix, TreeNode only), src/Environments.py
#   (2-D obstacles + SquareEnvironment), src/edge_bundle.py (EdgeBundle loader, no plotting/generator),
#   src/kd_tree_unicycle.py (all code, trailing example docstring left out), src/Agents/__init__.py
#   (UniCycle import only). Not rebuilt (not used by BBoE / GBRRT-MC): sst.py, db_rrt*.py, BoE.py,
#   printer.py, the other agents and kd trees.
#   Trial scripts = modified copies: compare_difficulty_curated.py keeps only the GBRRT-MC and BBoE
#   runners (imports of the other planners dropped; --planners filter unchanged) and ADDS a JIT warm-up
#   (each planner once, 0.3 s budget, udf_seed=99, on the first Easy world; the official curated script
#   has none, so the published curated.log's first Easy trial includes Numba compilation: BBoE 1.88 s,
#   GBRRT-MC 0.12 s); compare_unicycle_bboe_gbrrtmc.py = compare_unicycle.py restricted to the GBRRT-MC
#   and BBoE blocks (same arguments, GBRRT-MC before BBoE each trial), official warm-up kept for those two.
#   Both also dump unrounded times to a JSON side file; stdout format unchanged.
#
# Edge bundle: edge_bundles/eb_unicycle_discrete_190.npz is binary and could not be read, so it was
#   regenerated with the repository's own tools/generate_discrete_eb.py (np.savez).
#   SHA-256 = e2063eb2dba594bb9cac6357874414eb42eb55bcc7645c8cd34b6d1e0e0616c8, which does NOT match the
#   README's d918fcb5de71b0316f9d08695e2e5b626e3a7410f50594afcd89297e3ba38c4f (nor does the
#   np.savez_compressed form written by tools/generate_edge_bundles.py: a3c80ece...). The array contents
#   are evidently equivalent for planning: every path cost below reproduces the published logs.
#
# Commands (cwd /tmp/official_code, one python process at a time, output redirected to logs/):
#   /usr/bin/python3 tools/generate_discrete_eb.py
#   /usr/bin/python3 trial_scripts/compare_difficulty_curated.py --planners=bboe,gbrrt-mc > logs/curated_bboe_gbrrtmc.log
#   /usr/bin/python3 trial_scripts/compare_unicycle_bboe_gbrrtmc.py > logs/unicycle_bboe_gbrrtmc.log
#   50 trials per column (all four tiers x 50, unicycle seeds 0..49), 5 s wall-clock budget, as published.
#   Wall time: curated 1 min 38 s (incl. 3.3 s warm-up), unicycle 34 s (incl. 3.2 s warm-up).
#
# Software: Python 3.11.2 (/usr/bin/python3, Debian 12), NumPy 1.24.2, Numba 0.56.4 (Debian
#   0.56.4+dfsg-2, llvmlite 0.39.1), SciPy 1.10.1, NetworkX 2.8.8, Matplotlib 3.6.3 (Debian packages).
#   requirements.txt asks numba>=0.58 and networkx>=3.1 (paper: Numba 0.58.1, NetworkX 3.1); the older
#   Debian versions ran without error; only warning: NumbaExperimentalFeatureWarning "First-class
#   function type feature is experimental" (kd_tree_unicycle.py's choice of upper-bound function).
# Date (`date`): Wed Dec 16 2026, runs 09:08-09:11 UTC.
# Machine: /proc/cpuinfo model name "Intel(R) Xeon(R) Processor", 2 cores (nproc 2), 24 GB RAM.
#   Another session's C++ build (cc1plus) ran at times during these runs (load average 1.1 -> 2.7
#   over the curated run), so times carry some contention. Two repeat runs (run2: plain, after a
#   60 s compiler-free wait, compiler present in 34 % / 81 % of 1 s samples of curated / unicycle;
#   run3: same with `nice -n -10`, 53 % / 36 %) gave identical successes and costs and these means (s):
#     run2: unicycle BBoE 0.184 GBRRT-MC 0.457; easy BBoE 0.038 GBRRT-MC 0.054; medium BBoE 0.092 GBRRT-MC 0.164; hard BBoE 0.159 GBRRT-MC 0.346; very_hard BBoE 0.316 GBRRT-MC 0.738
#     run3: unicycle BBoE 0.170 GBRRT-MC 0.438; easy BBoE 0.033 GBRRT-MC 0.049; medium BBoE 0.092 GBRRT-MC 0.162; hard BBoE 0.173 GBRRT-MC 0.372; very_hard BBoE 0.288 GBRRT-MC 0.669
#   The numbers below are run 1 (the plain commands above), fastest of the three or within
#   0.005 s of the fastest in every cell.
#
# Costs reproduced: YES, exactly, per trial. Unicycle: all 50 + 50 trial costs equal
#   benchmark_logs/unicycle.log. Curated: all 399 successful trial costs equal benchmark_logs/curated.log,
#   and the one GBRRT-MC failure (Hard trial 2, env_seed 2860, udf_seed 860, 5 s timeout) is the same
#   as published; BBoE's borderline Very Hard trial 50 (env 63263, udf 76552) succeeded here in 4.24 s
#   with the published cost 455.0 (published 4.88 s). Same in all three runs.
#
# from_logs: per column and planner (names as printed in the logs), over SUCCESSFUL trials only:
#   mean / median of the per-trial times as printed (2 decimals), mean path cost. Unrounded timer
#   values (from the JSON side file, same run) differ in the third decimal:
#     unicycle: BBoE mean 0.1691 median 0.1481; GBRRT-MC mean 0.4168 median 0.3644
#     easy: BBoE mean 0.0358 median 0.0346; GBRRT-MC mean 0.0526 median 0.0518
#     medium: BBoE mean 0.0914 median 0.0814; GBRRT-MC mean 0.1658 median 0.1441
#     hard: BBoE mean 0.1459 median 0.1043; GBRRT-MC mean 0.3172 median 0.1714
#     very_hard: BBoE mean 0.2847 median 0.1587; GBRRT-MC mean 0.6708 median 0.3670
# The car and treaded columns, 2026-12-19 (issue 26). Rebuilt the same way under /tmp/official_code2/
#   (never in this repository), every file verbatim (character count equal to read_file's
#   total_chars, commit 9dfbbbc): src/utils.py, gbrrt.py, bboe.py, rrt.py, Environments.py,
#   edge_bundle.py, Agents/__init__.py, Agents/TreadedVehicle.py, Agents/CarWithTrailer.py,
#   Agents/UniCycle.py and Agents/QuadCopter6D.py (imported by __init__.py), kd_tree_treaded.py,
#   kd_tree_car_with_trailer.py, mapf_env_square_agent_treaded.py,
#   mapf_env_square_agent_car_with_trailer.py, tools/generate_edge_bundles.py. Not rebuilt: sst.py,
#   db_rrt*.py, BoE.py. Bundles from the repository's own generator at its defaults (100 000 edges,
#   seed 7, ~7 s each): `generate_edge_bundles.py --bundle treaded` (SHA-256 7023850e...af22d39),
#   `--bundle cwt` (66a703ef...2d633); not compared with the shipped binaries, which read_file cannot read.
# Trial scripts = modified copies of compare_treaded.py and compare_car_with_trailer.py keeping only
#   the GBRRT and BBoE blocks and their warm-up entries, arguments unchanged (treaded: delta_reach 1.0
#   for both, as published), seeds 0..49, 5 s, 50 000 of the 100 000 edges (seed 42), plus a JSON
#   dump of each trial (time, cost, tree sizes). Wall time: treaded 157.7 s, car 75.8 s, run one after
#   the other (22:33-22:47 UTC) while this session's C++ work shared the machine (load ~2.3-2.5 on 2
#   cores), so absolute times carry contention; both planners of a column shared it alike, trial by trial.
# Results (over successful trials; the cost is duration, the official one):
#   treaded: BBoE 50/50, mean 1.302 s, median 0.937, cost 30.06, median trees 973 forward / 334 reverse;
#            GBRRT 47/50 (seeds 10, 30, 37 out of time), mean 1.505, median 1.241, cost 46.15, trees 2252 / 764.
#   car:     BBoE 50/50, mean 0.507, median 0.402, cost 41.88, trees 1100 / 510;
#            GBRRT 50/50, mean 0.827, median 0.586, cost 50.89, trees 1233 / 582.
#   Costs and successes agree with the published logs (treaded 29.7 and 46.6, car 41.9 and 50.9).
#   median_forward_nodes: the median forward tree size over all 50 trials (len(tree_for.nodes)).
# The quadrotor column, 2026-12-20 01:44-01:46 UTC (issue 26), rebuilt the same way under
#   /tmp/official_quad/ (never in this repository), every file verbatim (character count equal to
#   read_file's total_chars, commit 9dfbbbc): src/utils.py, gbrrt.py, bboe.py, rrt.py,
#   Environments.py, edge_bundle.py, kd_tree_quadcopter6d.py, mapf_env_cuboid_agent_quadcopter6d.py,
#   Agents/__init__.py, Agents/QuadCopter6D.py (and UniCycle.py, CarWithTrailer.py,
#   TreadedVehicle.py, which __init__.py imports), tools/generate_edge_bundles.py. Bundle from the
#   repository's generator (`generate_edge_bundles.py --bundle quadrotor`: 200 000 edges, seed 7,
#   about 9 s; SHA-256 acd5a88f...15ac0, not the README's d5b08267..., whose arrays the binary
#   .npz read_file cannot read would show; compressed bytes differ across zlib versions).
# Trial script = a modified copy of compare_quadrotor_narrow.py keeping only the GBRRT and BBoE
#   blocks and their warm-up, arguments unchanged (BBoE theta 0.05, N 1, k_bias 0.85, delta_hr 6,
#   gamma 6, k_exploit 0.95; GBRRT 7 trials), seeds 0..49, 5 s, 100 000 of the 200 000 edges (seed
#   42), plus a JSON line per trial. One process, 1 min 57 s wall, the machine otherwise idle:
#     /usr/bin/python3 -u trial_scripts/compare_quadrotor_bboe_gbrrt.py --seeds 0:50 --jsonl logs/...jsonl
# Costs reproduced: over the seeds the published log solved (BBoE all but 28 and 34; GBRRT all but
#   3, 6, 10, 15, 17 and 45), the mean costs are the published 94.496 and 98.768 exactly. Here those
#   published failures solved too, in 3.2-3.8 s (BBoE) and 2.5-4.2 s (GBRRT).
from_logs:
  quadrotor:
    BBoE: {trials: 50, successes: 50, mean_time_s: 0.910, median_time_s: 0.634, mean_cost: 94.424, median_forward_nodes: 1787}
    GBRRT: {trials: 50, successes: 50, mean_time_s: 1.233, median_time_s: 0.937, mean_cost: 100.534, median_forward_nodes: 2437}
  treaded:
    BBoE: {trials: 50, successes: 50, mean_time_s: 1.302, median_time_s: 0.937, mean_cost: 30.060, median_forward_nodes: 973}
    GBRRT: {trials: 50, successes: 47, mean_time_s: 1.505, median_time_s: 1.241, mean_cost: 46.153, median_forward_nodes: 2252}
  car_with_trailer:
    BBoE: {trials: 50, successes: 50, mean_time_s: 0.507, median_time_s: 0.402, mean_cost: 41.878, median_forward_nodes: 1100}
    GBRRT: {trials: 50, successes: 50, mean_time_s: 0.827, median_time_s: 0.586, mean_cost: 50.886, median_forward_nodes: 1233}
  unicycle:
    BBoE: {trials: 50, successes: 50, mean_time_s: 0.169, median_time_s: 0.150, mean_cost: 199.960}
    GBRRT-MC: {trials: 50, successes: 50, mean_time_s: 0.417, median_time_s: 0.365, mean_cost: 192.780}
  easy:
    BBoE: {trials: 50, successes: 50, mean_time_s: 0.035, median_time_s: 0.030, mean_cost: 145.280}
    GBRRT-MC: {trials: 50, successes: 50, mean_time_s: 0.053, median_time_s: 0.050, mean_cost: 134.560}
  medium:
    BBoE: {trials: 50, successes: 50, mean_time_s: 0.091, median_time_s: 0.080, mean_cost: 177.020}
    GBRRT-MC: {trials: 50, successes: 50, mean_time_s: 0.166, median_time_s: 0.145, mean_cost: 160.320}
  hard:
    BBoE: {trials: 50, successes: 50, mean_time_s: 0.145, median_time_s: 0.100, mean_cost: 175.810}
    GBRRT-MC: {trials: 50, successes: 49, mean_time_s: 0.317, median_time_s: 0.170, mean_cost: 166.265}
  very_hard:
    BBoE: {trials: 50, successes: 50, mean_time_s: 0.284, median_time_s: 0.160, mean_cost: 207.900}
    GBRRT-MC: {trials: 50, successes: 50, mean_time_s: 0.671, median_time_s: 0.365, mean_cost: 199.820}
