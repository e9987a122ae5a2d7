// Proof that the tsan preset hides nothing of ours (docs/sanitizers.md). Run by ctest in the
// tsan build only:
//   parallel_for_probe ordered   loop bodies read what was written before the loop and write
//                                what is read after it: no report (parallelFor's ordering)
//   parallel_for_probe race      loop bodies increment one shared counter unguarded: TSan must
//                                report it (exit 66) through the TBB suppressions
#include <cstdio>
#include <cstring>
#include <vector>

#include "framework/core/parallel_for.h"

int main(int argc, char** argv) {
  const bool race = argc > 1 && std::strcmp(argv[1], "race") == 0;
  long shared = 0;
  for (int round = 0; round < 50; ++round) {
    std::vector<double> in(4096), out(4096);
    for (std::size_t i = 0; i < in.size(); ++i) in[i] = static_cast<double>(i * round);
    bboe::parallelFor(std::size_t{0}, in.size(), [&](std::size_t i) {
      out[i] = 2.0 * in[i];
      if (race) ++shared;
    });
    double sum = 0.0;
    for (double v : out) sum += v;
    if (round == 49) std::printf("%.0f %ld\n", sum, shared);
  }
  return 0;
}
