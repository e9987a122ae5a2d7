#include "framework/scenario/free_space_grid.h"

#include <gtest/gtest.h>

namespace bboe {
namespace {

const Aabb kBounds{0.0, 0.0, 10.0, 10.0};
constexpr double kRadius = 0.3;
constexpr double kCell = 0.05;

Polygon box(double min_x, double min_y, double max_x, double max_y) {
  return Polygon{{{min_x, min_y}, {max_x, min_y}, {max_x, max_y}, {min_x, max_y}}};
}

// A wall across the world at x in [4.8, 5.2] with one opening of the given width.
FreeSpaceGrid wallWithGap(double gap) {
  FreeSpaceGrid grid(kBounds, kRadius, kCell);
  const double low = 5.0 - 0.5 * gap;
  grid.block(box(4.8, 0.0, 5.2, low));
  grid.block(box(4.8, low + gap, 5.2, 10.0));
  return grid;
}

TEST(FreeSpaceGrid, EmptyWorldIsConnected) {
  const FreeSpaceGrid grid(kBounds, kRadius, kCell);
  EXPECT_TRUE(grid.connected({1.0, 1.0}, {9.0, 9.0}));
}

TEST(FreeSpaceGrid, TheDiscMustStayInsideTheBounds) {
  const FreeSpaceGrid grid(kBounds, kRadius, kCell);
  EXPECT_FALSE(grid.isFree({0.2, 5.0}));
  EXPECT_TRUE(grid.isFree({0.5, 5.0}));
}

TEST(FreeSpaceGrid, AGapWiderThanTheDiscWithMarginIsPassable) {
  EXPECT_TRUE(wallWithGap(1.0).connected({1.0, 1.0}, {9.0, 9.0}));
}

TEST(FreeSpaceGrid, AGapNarrowerThanTheDiscIsNot) {
  EXPECT_FALSE(wallWithGap(0.55).connected({1.0, 1.0}, {9.0, 9.0}));
}

TEST(FreeSpaceGrid, PointsNearAnObstacleAreBlocked) {
  FreeSpaceGrid grid(kBounds, kRadius, kCell);
  grid.block(Polygon{{{4.0, 4.0}, {6.0, 4.0}, {5.0, 6.0}}});
  EXPECT_FALSE(grid.isFree({5.0, 5.0}));   // inside
  EXPECT_FALSE(grid.isFree({5.0, 3.85}));  // within the radius below the base
  EXPECT_TRUE(grid.isFree({5.0, 3.5}));
}

}  // namespace
}  // namespace bboe
