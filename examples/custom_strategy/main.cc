// A program that embeds BBoE and registers its own strategy: plans a scenario with it and
// validates the result. Usage: best_few_planner SCENARIO.yaml [SEED]
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "bboe/bboe.h"
#include "best_few.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml [SEED]\n", argv[0]);
    return 2;
  }
  try {
    best_few::registerBestFew();
    const bboe::Scenario scenario = bboe::loadScenario(argv[1]);
    bboe::PlanRequest request;
    request.planner = "bboe_best_few";
    request.params = {{"width", "4"}};
    request.seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
    request.time_limit_s = 30.0;
    const bboe::PlanOutcome outcome = bboe::plan(scenario, request);
    std::printf("%s on %s: %s, cost %.3f, %s\n", request.planner.c_str(), scenario.name.c_str(),
                outcome.result.solution.solved ? "solved" : "unsolved", outcome.result.solution.cost,
                outcome.validation.verdict.c_str());
    return outcome.result.solution.solved && outcome.validation.valid ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
