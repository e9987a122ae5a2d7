#include "framework/world/obstacle_grid.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace bboe {
namespace {

Aabb randomBox(std::mt19937& rng, double lo, double hi, double max_size) {
  std::uniform_real_distribution<double> corner(lo, hi);
  std::uniform_real_distribution<double> size(0.0, max_size);
  const double x = corner(rng);
  const double y = corner(rng);
  return {x, y, x + size(rng), y + size(rng)};
}

TEST(ObstacleGridTest, VisitsEveryOverlappingBoxExactlyOnce) {
  std::mt19937 rng(7);
  std::vector<Aabb> boxes;
  // Some boxes reach past the bounds [0, 50]^2 to exercise the border cells.
  for (int i = 0; i < 300; ++i) boxes.push_back(randomBox(rng, -5.0, 55.0, 6.0));
  const ObstacleGrid grid(Aabb{0.0, 0.0, 50.0, 50.0}, boxes);
  ASSERT_GT(grid.columns() * grid.rows(), 1);

  for (int q = 0; q < 2000; ++q) {
    const Aabb query = randomBox(rng, -3.0, 53.0, 8.0);
    std::vector<int> visits(boxes.size(), 0);
    EXPECT_FALSE(grid.anyOf(query, [&](int i) {
      ++visits[static_cast<std::size_t>(i)];
      return false;
    }));
    for (std::size_t i = 0; i < boxes.size(); ++i) ASSERT_EQ(visits[i], boxes[i].overlaps(query) ? 1 : 0) << q;
  }
}

TEST(ObstacleGridTest, StopsAtTheFirstVisitReturningTrue) {
  const std::vector<Aabb> boxes{{0, 0, 1, 1}, {0.5, 0.5, 2, 2}, {8, 8, 9, 9}};
  const ObstacleGrid grid(Aabb{0, 0, 10, 10}, boxes);
  int calls = 0;
  EXPECT_TRUE(grid.anyOf(Aabb{0, 0, 3, 3}, [&](int) { return ++calls == 1; }));
  EXPECT_EQ(calls, 1);
  EXPECT_FALSE(grid.anyOf(Aabb{4, 4, 5, 5}, [](int) { return true; }));
}

TEST(ObstacleGridTest, EmptyGridFindsNothing) {
  const ObstacleGrid grid(Aabb{0, 0, 10, 10}, {});
  EXPECT_FALSE(grid.anyOf(Aabb{0, 0, 10, 10}, [](int) { return true; }));
}

}  // namespace
}  // namespace bboe
