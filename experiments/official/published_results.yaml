# Published benchmark results of the official BBoE implementation.
#
# TRANSCRIBED, NOT COMPUTED HERE. Nothing in this file was produced by this
# repository's planners. The numbers were copied from the public repository
#   github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE   (MIT licence)
#   "BBoE: Leveraging Bundle of Edges for Kinodynamic Bidirectional Motion
#    Planning", Srikrishna Bangalore Raghu and Alessandro Roncone,
#    IEEE Robotics and Automation Letters (RA-L), 2026.
# It was read with the code-search read_file tool, which reported these commits:
#   README.md                              @ 1192978c05d7eb79b108b48097dff006445e2a81
#   benchmark_logs/curated.log             @ 9dfbbbccd7c9a635906b46b152cecffe6ea4635b
#   benchmark_logs/unicycle.log            @ 9dfbbbccd7c9a635906b46b152cecffe6ea4635b
#   benchmark_logs/cwt.log                 @ 9dfbbbccd7c9a635906b46b152cecffe6ea4635b
#   benchmark_logs/treaded.log             @ 9dfbbbccd7c9a635906b46b152cecffe6ea4635b
#   benchmark_logs/quadrotor_narrow_50seed_full.log @ 9dfbbbccd7c9a635906b46b152cecffe6ea4635b
#   media/seed50_plots/success_rate_table.md / .csv @ 9dfbbbccd7c9a635906b46b152cecffe6ea4635b
#   tools/summarize_log.py, trial_scripts/compare_difficulty_curated.py,
#   trial_scripts/compare_unicycle.py      @ 9dfbbbccd7c9a635906b46b152cecffe6ea4635b
#     (read only to see how the logs are made; no code was copied)
# The quadrotor column (issue 26) was added later, from its log and the README's Table II.
#
# Reference machine (README): Intel Core i7-7700HQ (2.8 GHz) laptop, 32 GB RAM,
# Python 3.8.10, NumPy 1.24.4, Numba 0.58.1, SciPy 1.10.1.
# Protocol (README): 50 fixed seeds per column, 5 s wall-clock planning budget
# per trial; a trial that has not found a solution by then counts as a failure.
#
# How the numbers were obtained:
#   * table2 and bboe_mean_time_readme are copied from README "Expected results"
#     (identical to media/seed50_plots/success_rate_table.md and .csv).
#   * from_logs was computed by a throwaway parser (run outside this repository)
#     over every per-trial line of the four shipped logs, after transcribing
#     them from the read_file output. Mean/median time and mean cost are over
#     SUCCESSFUL trials only, as in tools/summarize_log.py and in the logs' own
#     summary blocks ("Averages over successful runs"). The per-trial times
#     are printed to 2 decimals, so the means here can differ in the third
#     decimal from the logs' summary blocks, which use unrounded times (e.g.
#     unicycle SST-EB 0.864 vs 0.863, BoE 4.470 vs 4.469; cwt RRT 1.271 vs 1.270;
#     treaded SST 2.115 vs 2.116, BBoE 1.469 vs 1.468). Every success count and
#     every mean cost matches those summary blocks exactly (curated.log summary:
#     to its printed 2/1 decimals).
#   * Check against Table II: 100 * successes / trials equals the published
#     percentage for every planner and column. No disagreement found.
#
# Caveats read off the logs and scripts (see the notes: key at the end):
#   * Time is time.time() around plan_path() (wall clock, planner construction
#     left out), the time of the FIRST solution. Failures print the time at
#     which the planner stopped (about 5.00 s, sometimes up to 5.03 s).
#   * compare_difficulty_curated.py (the four tiers) uses MAX_ITER = 10000
#     (BoE: 100000), so some failures end before the 5 s budget: Db-RRT-F and
#     Db-RRT-C failures on hard/very_hard stop after 0.8-1.9 s (hard: F 5, C 2;
#     very_hard: F 24, C 15), i.e. the iteration cap, not the time limit.
#     The fixed-environment scripts use max_iter = 100000, and their failures
#     all stop at about 5 s.
#   * The curated script has no JIT warm-up (its log has no "Warming up JIT"
#     line, although the README says every script warms up), and the first easy trial
#     is slow for several planners (RRT-MC 2.24 s, SST-MC 1.38 s, BBoE 1.88 s
#     against a usual 0.04-0.09 s). BBoE easy mean 0.099 s drops to 0.062 s
#     without that trial.
#   * Path costs are not comparable across planners on car_with_trailer and
#     treaded: SST costs are about 8-16 against 20-125 for the others.
#     The logs do not say why.
#   * The quadrotor's cost is the travel time in seconds (QuadCopter6D.get_cost
#     returns the duration), its planners' time limit 5 s with max_iter 100000;
#     its script warms up the JIT first. Its log gives only means: the medians
#     here come from its 350 per-trial lines (2-decimal times), whose mean costs
#     match the log's summary exactly.

source:
  repository: brsrikrishna/bidirectional_bundle_of_edges_BBoE
  url: https://github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE
  licence: MIT
  authors: [Srikrishna Bangalore Raghu, Alessandro Roncone]
  paper: "BBoE: Leveraging Bundle of Edges for Kinodynamic Bidirectional Motion Planning, IEEE RA-L 2026"
  commits:
    README.md: 1192978c05d7eb79b108b48097dff006445e2a81
    benchmark_logs: 9dfbbbccd7c9a635906b46b152cecffe6ea4635b
    media/seed50_plots: 9dfbbbccd7c9a635906b46b152cecffe6ea4635b
  files:
    - README.md
    - benchmark_logs/curated.log
    - benchmark_logs/unicycle.log
    - benchmark_logs/cwt.log
    - benchmark_logs/treaded.log
    - benchmark_logs/quadrotor_narrow_50seed_full.log
    - media/seed50_plots/success_rate_table.md
    - media/seed50_plots/success_rate_table.csv
    - tools/summarize_log.py
  transcribed_not_computed_here: true
  reference_machine: "Intel Core i7-7700HQ (2.8 GHz) laptop, 32 GB RAM, Python 3.8.10, NumPy 1.24.4, Numba 0.58.1, SciPy 1.10.1"
  seeds: 50
  wall_clock_budget_s: 5.0

columns:
  easy:
    readme_label: Easy
    log: benchmark_logs/curated.log
    log_section: "DIFFICULTY: Easy"
    obstacles: 7              # 4 circular + 3 rectangular
    trials: "50 trials cycling 10 curated environments (env_seed = list[trial % 10]); planner seed udf_seed from np.random.seed(42) randint(0, 100000, 50)"
    system: unicycle, 190-edge discrete bundle
  medium:
    readme_label: Medium
    log: benchmark_logs/curated.log
    log_section: "DIFFICULTY: Medium"
    obstacles: 40             # 22 + 18
    trials: "50 trials cycling 10 curated environments, same planner seeds as easy"
    system: unicycle, 190-edge discrete bundle
  hard:
    readme_label: Hard
    log: benchmark_logs/curated.log
    log_section: "DIFFICULTY: Hard"
    obstacles: 58             # 33 + 25
    trials: "50 trials cycling 10 curated environments, same planner seeds as easy"
    system: unicycle, 190-edge discrete bundle
  very_hard:
    readme_label: Very Hard
    log: benchmark_logs/curated.log
    log_section: "DIFFICULTY: Very Hard"
    obstacles: 63             # 36 + 27
    trials: "50 trials cycling 10 curated environments, same planner seeds as easy"
    system: unicycle, 190-edge discrete bundle
  unicycle:
    readme_label: Unicycle
    log: benchmark_logs/unicycle.log
    obstacles: 58             # fixed env = curated Hard env_seed 46131 (33 circles + 25 rectangles)
    trials: "one fixed environment, 50 trials with planner seeds 0..49"
    system: unicycle, 190-edge discrete bundle
  car_with_trailer:
    readme_label: CWT
    log: benchmark_logs/cwt.log
    trials: "one fixed environment, 50 trials with planner seeds 0..49"
    system: car with trailer, 50000 of 100000 bundle edges
  treaded:
    readme_label: Treaded
    log: benchmark_logs/treaded.log
    trials: "one fixed environment, 50 trials with planner seeds 0..49"
    system: treaded vehicle, 50000 of 100000 bundle edges
  quadrotor:
    readme_label: Quadrotor
    log: benchmark_logs/quadrotor_narrow_50seed_full.log
    trials: "one fixed 3-D environment, 50 trials with planner seeds 0..49"
    system: quadrotor (6-D double integrator), 100000 of 200000 bundle edges

# README Table II, cumulative success rate in percent over 50 seeds.
# null = dash in the README (planner not run on that column).
table2:
  RRT:      {easy: null, medium: null, hard: null, very_hard: null, unicycle: null, car_with_trailer: 96,   treaded: 80, quadrotor: 90}
  RRT-MC:   {easy: 100,  medium: 100,  hard: 92,   very_hard: 88,   unicycle: 100,  car_with_trailer: null, treaded: null, quadrotor: null}
  RRT-EB:   {easy: 100,  medium: 100,  hard: 100,  very_hard: 90,   unicycle: 100,  car_with_trailer: null, treaded: null, quadrotor: null}
  SST:      {easy: null, medium: null, hard: null, very_hard: null, unicycle: null, car_with_trailer: 100,  treaded: 82, quadrotor: 52}
  SST-MC:   {easy: 100,  medium: 100,  hard: 100,  very_hard: 82,   unicycle: 100,  car_with_trailer: null, treaded: null, quadrotor: null}
  SST-EB:   {easy: 100,  medium: 100,  hard: 100,  very_hard: 88,   unicycle: 100,  car_with_trailer: null, treaded: null, quadrotor: null}
  BoE:      {easy: 100,  medium: 62,   hard: 60,   very_hard: 18,   unicycle: 48,   car_with_trailer: 0,    treaded: 96, quadrotor: 0}
  GBRRT:    {easy: null, medium: null, hard: null, very_hard: null, unicycle: null, car_with_trailer: 100,  treaded: 88, quadrotor: 88}
  GBRRT-MC: {easy: 100,  medium: 100,  hard: 98,   very_hard: 100,  unicycle: 100,  car_with_trailer: null, treaded: null, quadrotor: null}
  GBRRT-EB: {easy: 100,  medium: 100,  hard: 100,  very_hard: 100,  unicycle: 100,  car_with_trailer: null, treaded: null, quadrotor: null}
  Db-RRT-F: {easy: 100,  medium: 100,  hard: 90,   very_hard: 52,   unicycle: 100,  car_with_trailer: 86,   treaded: 78, quadrotor: 24}
  Db-RRT-C: {easy: 100,  medium: 100,  hard: 96,   very_hard: 70,   unicycle: 100,  car_with_trailer: 98,   treaded: 100, quadrotor: 48}
  BBoE:     {easy: 100,  medium: 100,  hard: 100,  very_hard: 100,  unicycle: 100,  car_with_trailer: 100,  treaded: 96, quadrotor: 96}

# Computed from the per-trial lines of the shipped logs (planner names exactly as
# in the logs). Times in seconds and costs over successful trials only; null
# where no trial succeeded. Success counts agree with table2 in every cell.
from_logs:
  easy:
    RRT-MC:    {trials: 50, successes: 50, mean_time_s: 0.165, median_time_s: 0.120, mean_cost: 133.380}
    RRT-EB:    {trials: 50, successes: 50, mean_time_s: 0.125, median_time_s: 0.110, mean_cost: 129.280}
    SST-MC:    {trials: 50, successes: 50, mean_time_s: 0.176, median_time_s: 0.150, mean_cost: 133.720}
    SST-EB:    {trials: 50, successes: 50, mean_time_s: 0.137, median_time_s: 0.110, mean_cost: 128.640}
    GBRRT-MC:  {trials: 50, successes: 50, mean_time_s: 0.095, median_time_s: 0.100, mean_cost: 134.560}
    GBRRT-EB:  {trials: 50, successes: 50, mean_time_s: 0.092, median_time_s: 0.090, mean_cost: 133.890}
    BBoE:      {trials: 50, successes: 50, mean_time_s: 0.099, median_time_s: 0.060, mean_cost: 145.280}
    Db-RRT-F:  {trials: 50, successes: 50, mean_time_s: 0.035, median_time_s: 0.030, mean_cost: 139.620}
    Db-RRT-C:  {trials: 50, successes: 50, mean_time_s: 0.047, median_time_s: 0.050, mean_cost: 176.760}
    BoE:       {trials: 50, successes: 50, mean_time_s: 0.211, median_time_s: 0.190, mean_cost: 99.690}
  medium:
    RRT-MC:    {trials: 50, successes: 50, mean_time_s: 0.254, median_time_s: 0.225, mean_cost: 158.696}
    RRT-EB:    {trials: 50, successes: 50, mean_time_s: 0.231, median_time_s: 0.185, mean_cost: 154.364}
    SST-MC:    {trials: 50, successes: 50, mean_time_s: 0.298, median_time_s: 0.250, mean_cost: 158.426}
    SST-EB:    {trials: 50, successes: 50, mean_time_s: 0.262, median_time_s: 0.220, mean_cost: 155.532}
    GBRRT-MC:  {trials: 50, successes: 50, mean_time_s: 0.218, median_time_s: 0.170, mean_cost: 160.320}
    GBRRT-EB:  {trials: 50, successes: 50, mean_time_s: 0.199, median_time_s: 0.175, mean_cost: 160.600}
    BBoE:      {trials: 50, successes: 50, mean_time_s: 0.128, median_time_s: 0.105, mean_cost: 177.020}
    Db-RRT-F:  {trials: 50, successes: 50, mean_time_s: 0.196, median_time_s: 0.150, mean_cost: 188.088}
    Db-RRT-C:  {trials: 50, successes: 50, mean_time_s: 0.179, median_time_s: 0.145, mean_cost: 218.440}
    BoE:       {trials: 50, successes: 31, mean_time_s: 1.830, median_time_s: 0.780, mean_cost: 117.848}
  hard:
    RRT-MC:    {trials: 50, successes: 46, mean_time_s: 0.421, median_time_s: 0.260, mean_cost: 162.793}
    RRT-EB:    {trials: 50, successes: 50, mean_time_s: 0.400, median_time_s: 0.255, mean_cost: 159.060}
    SST-MC:    {trials: 50, successes: 50, mean_time_s: 0.525, median_time_s: 0.395, mean_cost: 158.348}
    SST-EB:    {trials: 50, successes: 50, mean_time_s: 0.466, median_time_s: 0.345, mean_cost: 158.608}
    GBRRT-MC:  {trials: 50, successes: 49, mean_time_s: 0.351, median_time_s: 0.210, mean_cost: 166.265}
    GBRRT-EB:  {trials: 50, successes: 50, mean_time_s: 0.424, median_time_s: 0.245, mean_cost: 174.960}
    BBoE:      {trials: 50, successes: 50, mean_time_s: 0.177, median_time_s: 0.115, mean_cost: 175.810}
    Db-RRT-F:  {trials: 50, successes: 45, mean_time_s: 0.307, median_time_s: 0.180, mean_cost: 192.071}
    Db-RRT-C:  {trials: 50, successes: 48, mean_time_s: 0.263, median_time_s: 0.200, mean_cost: 214.479}
    BoE:       {trials: 50, successes: 30, mean_time_s: 0.898, median_time_s: 0.415, mean_cost: 112.140}
  very_hard:
    RRT-MC:    {trials: 50, successes: 44, mean_time_s: 0.767, median_time_s: 0.600, mean_cost: 191.323}
    RRT-EB:    {trials: 50, successes: 45, mean_time_s: 0.796, median_time_s: 0.500, mean_cost: 184.256}
    SST-MC:    {trials: 50, successes: 41, mean_time_s: 0.942, median_time_s: 0.630, mean_cost: 188.439}
    SST-EB:    {trials: 50, successes: 44, mean_time_s: 0.990, median_time_s: 0.565, mean_cost: 186.032}
    GBRRT-MC:  {trials: 50, successes: 50, mean_time_s: 0.755, median_time_s: 0.420, mean_cost: 199.820}
    GBRRT-EB:  {trials: 50, successes: 50, mean_time_s: 0.479, median_time_s: 0.345, mean_cost: 191.300}
    BBoE:      {trials: 50, successes: 50, mean_time_s: 0.348, median_time_s: 0.215, mean_cost: 207.900}
    Db-RRT-F:  {trials: 50, successes: 26, mean_time_s: 0.511, median_time_s: 0.405, mean_cost: 231.731}
    Db-RRT-C:  {trials: 50, successes: 35, mean_time_s: 0.487, median_time_s: 0.370, mean_cost: 247.486}
    BoE:       {trials: 50, successes: 9, mean_time_s: 2.397, median_time_s: 3.200, mean_cost: 114.144}
  unicycle:
    RRT-MC:    {trials: 50, successes: 50, mean_time_s: 0.665, median_time_s: 0.580, mean_cost: 182.148}
    RRT-EB:    {trials: 50, successes: 50, mean_time_s: 0.715, median_time_s: 0.590, mean_cost: 183.260}
    SST-MC:    {trials: 50, successes: 50, mean_time_s: 0.832, median_time_s: 0.730, mean_cost: 177.722}
    SST-EB:    {trials: 50, successes: 50, mean_time_s: 0.864, median_time_s: 0.680, mean_cost: 176.200}
    GBRRT-MC:  {trials: 50, successes: 50, mean_time_s: 0.516, median_time_s: 0.455, mean_cost: 192.780}
    GBRRT-EB:  {trials: 50, successes: 50, mean_time_s: 0.617, median_time_s: 0.490, mean_cost: 195.040}
    BBoE:      {trials: 50, successes: 50, mean_time_s: 0.233, median_time_s: 0.205, mean_cost: 199.960}
    Db-RRT-F:  {trials: 50, successes: 50, mean_time_s: 0.739, median_time_s: 0.495, mean_cost: 211.706}
    Db-RRT-C:  {trials: 50, successes: 50, mean_time_s: 0.466, median_time_s: 0.355, mean_cost: 235.920}
    BoE:       {trials: 50, successes: 24, mean_time_s: 4.470, median_time_s: 4.425, mean_cost: 141.188}
  car_with_trailer:
    RRT:       {trials: 50, successes: 48, mean_time_s: 1.271, median_time_s: 1.075, mean_cost: 43.900}
    SST:       {trials: 50, successes: 50, mean_time_s: 1.288, median_time_s: 1.310, mean_cost: 9.562}
    GBRRT:     {trials: 50, successes: 50, mean_time_s: 1.186, median_time_s: 0.895, mean_cost: 50.886}
    BBoE:      {trials: 50, successes: 50, mean_time_s: 0.715, median_time_s: 0.555, mean_cost: 41.878}
    Db-RRT-F:  {trials: 50, successes: 43, mean_time_s: 1.271, median_time_s: 1.210, mean_cost: 37.260}
    Db-RRT-C:  {trials: 50, successes: 49, mean_time_s: 1.046, median_time_s: 0.880, mean_cost: 38.347}
    BoE:       {trials: 50, successes: 0, mean_time_s: null, median_time_s: null, mean_cost: null}
  treaded:
    RRT:       {trials: 50, successes: 40, mean_time_s: 1.983, median_time_s: 1.745, mean_cost: 34.862}
    SST:       {trials: 50, successes: 41, mean_time_s: 2.115, median_time_s: 1.940, mean_cost: 9.812}
    GBRRT:     {trials: 50, successes: 44, mean_time_s: 2.015, median_time_s: 1.730, mean_cost: 46.650}
    BBoE:      {trials: 50, successes: 48, mean_time_s: 1.469, median_time_s: 1.250, mean_cost: 29.740}
    Db-RRT-F:  {trials: 50, successes: 39, mean_time_s: 1.585, median_time_s: 1.380, mean_cost: 28.492}
    Db-RRT-C:  {trials: 50, successes: 50, mean_time_s: 1.233, median_time_s: 1.090, mean_cost: 32.600}
    BoE:       {trials: 50, successes: 48, mean_time_s: 2.482, median_time_s: 2.555, mean_cost: 13.192}

  quadrotor:
    RRT:       {trials: 50, successes: 45, mean_time_s: 2.069, median_time_s: 2.030, mean_cost: 102.820}
    SST:       {trials: 50, successes: 26, mean_time_s: 2.535, median_time_s: 2.225, mean_cost: 99.450}
    GBRRT:     {trials: 50, successes: 44, mean_time_s: 1.879, median_time_s: 1.770, mean_cost: 98.768}
    BBoE:      {trials: 50, successes: 48, mean_time_s: 1.656, median_time_s: 1.235, mean_cost: 94.496}
    Db-RRT-F:  {trials: 50, successes: 12, mean_time_s: 2.892, median_time_s: 3.315, mean_cost: 119.867}
    Db-RRT-C:  {trials: 50, successes: 24, mean_time_s: 3.074, median_time_s: 3.095, mean_cost: 143.079}
    BoE:       {trials: 50, successes: 0, mean_time_s: null, median_time_s: null, mean_cost: null}

# README "Expected results", mean time to first solution for BBoE, as given (s).
bboe_mean_time_readme:
  unicycle: 0.23
  treaded: 1.47
  car_with_trailer: 0.71
  easy: 0.10
  medium: 0.13
  hard: 0.18
  very_hard: 0.35
  quadrotor: 1.66
  # Agrees with from_logs after rounding: 0.233, 1.469, 0.715 (cwt.log
  # summary 0.715 from unrounded times; README 0.71), 0.099, 0.128, 0.177, 0.348.

notes:
  timing: "time.time() around plan_path(); planner construction left out; time of first solution; failures report the time the planner stopped"
  iteration_cap_curated: "MAX_ITER = 10000 (BoE 100000) in compare_difficulty_curated.py, so Db-RRT-F/Db-RRT-C failures on hard/very_hard end after 0.8-1.9 s"
  iteration_cap_fixed_env: "max_iter = 100000 in compare_unicycle.py; failures in unicycle/cwt/treaded logs all end at about 5.0 s"
  curated_no_jit_warmup: "curated.log has no JIT warm-up; easy trial 1 is slow (BBoE 1.88 s); BBoE easy mean without it 0.062 s"
  readme_replication_record: "README says a rerun on the reference laptop (dated 2026-10-26) matched costs exactly, but success counts and times near the 5 s budget changed (e.g. BBoE treaded 48 -> 47, very_hard 50 -> 49)"

# The adversarial keyhole experiment (trial_scripts/adversarial_unicycle_keyhole.py, "R2: failure
# cases"), benchmark_logs/adversarial_keyhole.log @ 9dfbbbc, the whole log verbatim:
#   Adversarial keyhole: BAND=0.12 m, slot/chamber W=0.52 m, plate=3.0 m, jog D=4.0 m, R_eff=0.2 m
#   Continuous-control reference trajectory valid: True
#   BBoE (190-edge library)            budget=  5.0s  success=0/50
#   BBoE (190-edge library)            budget= 30.0s  success=0/10
#   RRT-MC continuous controls         budget=  5.0s  success=2/50  mean_time=4.63s
# No per-trial lines: no medians, no costs. Our world: experiments/scenarios/official/keyhole.yaml.
keyhole:
  BBoE_5s:  {trials: 50, successes: 0, budget_s: 5.0}
  BBoE_30s: {trials: 10, successes: 0, budget_s: 30.0}
  RRT-MC_continuous_5s: {trials: 50, successes: 2, budget_s: 5.0, mean_time_s: 4.63}
