// Every built-in planner: a tree directionality plus the extender (and its strategies) it uses.
// A new planner is one line here.
#include "strategies/registries.h"
#include "strategies/bundle_extender.h"
#include "strategies/monte_carlo_extender.h"
#include "strategies/search/best_first_search.h"
#include "strategies/search/rrt_star_search.h"
#include "strategies/goal_connection/goal_connected_planner.h"
#include "strategies/search/sst_search.h"
#include "strategies/search/tree_search.h"
#ifdef BBOE_HAVE_OMPL
#include "strategies/ompl/ompl_planners.h"
#endif

namespace bboe {
namespace {

// `defaults` replace declared defaults: a planner that is another's choices, not its code.
PlannerEntry bundlePlanner(std::string name, std::string directionality, BundleRoles roles, std::string summary,
                           std::vector<std::pair<std::string, std::string>> defaults = {}) {
  return {name, std::move(summary), [name, directionality, roles, defaults] {
            std::unique_ptr<Planner> planner = bboe::directionality(directionality).make(name, makeBundleExtenderFactory(roles));
            for (const auto& [key, value] : defaults) planner->params().set(key, value, "the planner's defaults");
            planner->params().forgetSources();
            return planner;
          }};
}

PlannerEntry monteCarloPlanner(std::string name, std::string directionality, std::string summary,
                               ControlSource source = ControlSource::kSampled) {
  return {name, std::move(summary), [name, directionality, source] {
            return bboe::directionality(directionality).make(name, makeMonteCarloExtenderFactory(source));
          }};
}

}  // namespace

void registerBuiltinPlanners(PlannerRegistry& r) {
  const BundleRoles bboe_roles{.explore = "biased_skip_n", .exploit = "biased_skip_n", .exploit_alternative = "random", .random = "random_single"};
  const BundleRoles no_strategy{.explore = "best_of_k", .exploit = "best_of_k", .exploit_alternative = "best_of_k", .random = "random_single"};
  const BundleRoles boe{.explore = "full_boe", .exploit = "full_boe", .exploit_alternative = "full_boe", .random = "full_boe"};
  r.add(bundlePlanner("bboe", "bidirectional", bboe_roles, "BBoE (paper Alg. 1-3): bidirectional, beta_biased, and beta_random with probability 1 - k_bias when exploiting"));
  BundleRoles official_roles = bboe_roles;
  official_roles.reverse = "best_of_m";
  r.add(bundlePlanner("bboe_official", "bidirectional", official_roles,
                      "BBoE as the authors' code runs it: tried-edge marks, single pops, and a reverse tree that keeps the closest of M random untried edges",
                      {{"skip_tried", "true"}, {"pop_once", "true"}}));
  r.add(bundlePlanner("bboe_directed", "bidirectional", {.explore = "biased_skip_n", .exploit = "biased_skip_n", .exploit_alternative = "random", .random = "biased_skip_n"},
                      "beyond the paper: BBoE whose random forward expansions (Alg. 1 lines 29-31) use beta_biased toward the sample instead of Alg. 3"));
  r.add(bundlePlanner("bboe_table", "bidirectional", {.explore = "rank_table_skip_n", .exploit = "rank_table_skip_n", .exploit_alternative = "random", .random = "random_single"},
                      "beyond the paper: BBoE with beta_biased looked up in rank tables built at setup (pose-only systems; exact ranking elsewhere)"));
  r.add(bundlePlanner("bboe_fast", "bidirectional", {.explore = "rank_table_skip_n", .exploit = "rank_table_skip_n", .exploit_alternative = "random", .random = "rank_table_skip_n"},
                      "beyond the paper: bboe_table whose random forward expansions use beta_biased toward the sample (as bboe_directed's do)"));
  r.add(bundlePlanner("bboe_uni", "unidirectional", bboe_roles, "ablation: BBoE's strategy on one goal-biased forward tree"));
  // Db-RRT's search (Ortiz-Haro et al. 2024, without its trajectory optimisation), as the official
  // BBoE benchmark runs it: toward the goal, every untried edge in order of end distance (Alg. 3);
  // toward a sample, every untried edge in random order (Alg. 4); the first valid one is kept.
  r.add(bundlePlanner("db_rrt", "unidirectional",
                      {.explore = "random", .exploit = "biased_skip_n", .exploit_alternative = "biased_skip_n", .random = "random"},
                      "Db-RRT's search (the official Db-RRT-F): focused and randomized expansion over untried edges, min_spacing between nodes",
                      {{"N", "1"}, {"skip_tried", "true"}, {"min_spacing", "0.2"}}));
  // Db-RRT-C (the same paper, Sec. IV.D.a; the official db_rrt_c.py): both trees expand by Alg. 4
  // (every untried edge in random order, the first valid kept), the seam closed and re-checked.
  r.add(bundlePlanner("db_rrt_c", "connect", {.explore = "random", .exploit = "random", .exploit_alternative = "random", .random = "random"},
                      "Db-RRT-C: bidirectional Db-RRT whose trees connect within delta_disc, the seam closed by an optimised steer and the path re-checked",
                      {{"N", "1"}, {"skip_tried", "true"}}));
  r.add(bundlePlanner("boe", "unidirectional", boe, "BoE: one goal-biased forward tree, every near edge propagated"));
  r.add(bundlePlanner("bboe_no_strategy", "bidirectional", no_strategy, "ablation: bidirectional, best of K = 100 random near edges"));
  r.add(bundlePlanner("bboe_uni_no_strategy", "unidirectional", no_strategy, "ablation: unidirectional, best of K = 100 random near edges"));
  r.add(monteCarloPlanner("gbrrt", "bidirectional", "GBRRT (Nayak & Otte 2022): Alg. 1 with Monte-Carlo propagation in both trees"));
  r.add(monteCarloPlanner("rrt", "unidirectional", "goal-biased Monte-Carlo RRT"));
  r.add(monteCarloPlanner("gbrrt_eb", "bidirectional", "GBRRT whose propagations take (control, duration) from random near bundle edges (the official GBRRT-EB)",
                          ControlSource::kBundle));
  r.add(monteCarloPlanner("rrt_eb", "unidirectional", "goal-biased RRT whose propagations take (control, duration) from random near bundle edges (the official RRT-EB)",
                          ControlSource::kBundle));
#ifdef BBOE_HAVE_OMPL
  registerOmplPlanners(r);
#endif
  r.add({"boe_official", "BoE as the official benchmark runs it: best-first on g + h over full bundle expansions, witness dominance, first solution",
         [boe] { return makeBestFirstSearch("boe_official", makeBundleExtenderFactory(boe)); }});
  r.add({"sst", "SST (Li, Littlefield & Bekris 2016) with Monte-Carlo propagation, first solution (the official SST / SST-MC)",
         [] { return makeSstSearch("sst", makeMonteCarloExtenderFactory()); }});
  r.add({"sst_eb", "SST whose propagations take (control, duration) from random near bundle edges (the official SST-EB)",
         [] { return makeSstSearch("sst_eb", makeMonteCarloExtenderFactory(ControlSource::kBundle)); }});
  r.add({"rrt_star", "kinodynamic RRT* over goal-biased Monte-Carlo RRT: choose-parent and rewire by propagations that end within connect_tolerance", [] { return makeRrtStarSearch("rrt_star", makeMonteCarloExtenderFactory()); }});
  // The labelled goal-connection step, for tight whole-state goals such as dynobench's.
  for (const std::string base : {"bboe", "bboe_official", "gbrrt", "rrt", "sst"}) {
    const auto make = r.find(base)->make;  // by value: the registry may be moved
    r.add({base + "+connect", base + " toward a relaxed goal (relaxed_radius), then a Ceres goal-connection step to the exact goal",
           [make, name = base + "+connect"] { return makeGoalConnected(name, make()); }});
  }
}

PlannerRegistry& plannerRegistry() {
  static PlannerRegistry registry = [] {
    PlannerRegistry r;
    registerBuiltinPlanners(r);
    return r;
  }();
  return registry;
}

}  // namespace bboe
