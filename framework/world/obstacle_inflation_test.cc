#include "framework/world/obstacle_inflation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "framework/geometry/circle_polygon.h"
#include "framework/world/world.h"

namespace bboe {
namespace {

// A body a micrometre across standing for the point p.
Polygon speck(double x, double y) { return Polygon{{{x - 1e-6, y - 1e-6}, {x + 1e-6, y - 1e-6}, {x, y + 1e-6}}}; }

double segmentDistance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Distance from p to the polygon's boundary (p is outside in every use below).
double boundaryDistance(const Polygon& polygon, Point2 p) {
  double best = INFINITY;
  for (std::size_t i = 0; i < polygon.vertices.size(); ++i) {
    best = std::min(best, segmentDistance(p, polygon.vertices[i], polygon.vertices[(i + 1) % polygon.vertices.size()]));
  }
  return best;
}

const Aabb kBounds{-20, -20, 20, 20};
const Polygon kBox{{{0, 0}, {4, 0}, {4, 2}, {0, 2}}};
// A U open upwards, listed clockwise: the inflation must accept either orientation.
const Polygon kU{{{0, 0}, {0, 4}, {1, 4}, {1, 1}, {3, 1}, {3, 4}, {4, 4}, {4, 0}}};

TEST(ObstacleInflationTest, APointJustInsideTheBufferCollidesBesideAnEdgeAndOffACorner) {
  const double b = 1.25, eps = 1e-6;
  const World world(kBounds, {inflateObstacle(kBox, b)});
  EXPECT_FALSE(world.isValid(speck(2.0, -b + eps)));  // below the bottom edge
  EXPECT_FALSE(world.isValid(speck(4.0 + b - eps, 1.0)));  // right of the right edge
  const double d = (b - eps) / std::sqrt(2.0);
  EXPECT_FALSE(world.isValid(speck(4.0 + d, 2.0 + d)));  // off the top right corner, diagonally
  // And it grows by little more than b: the disc polygon's corners are 0.5 % further out.
  EXPECT_TRUE(world.isValid(speck(2.0, -b * 1.01)));
  EXPECT_TRUE(world.isValid(speck(4.0 + b * 1.01 / std::sqrt(2.0) + 0.01, 2.0 + b * 1.01 / std::sqrt(2.0) + 0.01)));
}

TEST(ObstacleInflationTest, EveryPointCloserThanTheBufferCollides) {
  const double b = 0.6;
  for (const Polygon& obstacle : {kBox, kU, circumscribedPolygon<kObstacleCircleSides>(1.0, 1.0, 1.5)}) {
    const World world(kBounds, {inflateObstacle(obstacle, b)});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> coordinate(-2.0, 6.0);
    int inside_buffer = 0;
    for (int i = 0; i < 20000; ++i) {
      const Point2 p{coordinate(rng), coordinate(rng)};
      const double d = boundaryDistance(obstacle, p);
      if (d < b - 1e-5) {
        ++inside_buffer;
        ASSERT_FALSE(world.isValid(speck(p.x, p.y))) << "(" << p.x << ", " << p.y << ") at " << d;
      }
    }
    EXPECT_GT(inside_buffer, 1000);
  }
}

TEST(ObstacleInflationTest, TheNotchOfAUNarrowsByTheBufferOnBothSides) {
  const World narrowed(kBounds, {inflateObstacle(kU, 0.4)});
  EXPECT_TRUE(narrowed.isValid(speck(2.0, 3.0)));   // 1 m from either arm: still free
  EXPECT_FALSE(narrowed.isValid(speck(1.35, 3.0)));  // 0.35 m from the left arm
  const World closed(kBounds, {inflateObstacle(kU, 1.1)});
  EXPECT_FALSE(closed.isValid(speck(2.0, 3.0)));  // both arms' buffers meet
}

TEST(ObstacleInflationTest, ACirclePolygonHoldsItsDisc) {
  const World world(kBounds, {circumscribedPolygon<kObstacleCircleSides>(0.0, 0.0, 2.0)});
  for (int i = 0; i < 360; ++i) {
    const double a = i * std::numbers::pi / 180.0;
    ASSERT_FALSE(world.isValid(speck((2.0 - 1e-6) * std::cos(a), (2.0 - 1e-6) * std::sin(a)))) << i;
  }
  EXPECT_TRUE(world.isValid(speck(2.0 * 1.006, 0.0 + 0.0)));
}

TEST(ObstacleInflationTest, ZeroMarginLeavesTheObstacle) {
  const Polygon same = inflateObstacle(kBox, 0.0);
  ASSERT_EQ(same.vertices.size(), kBox.vertices.size());
  EXPECT_EQ(same.vertices[2].x, 4.0);
}

}  // namespace
}  // namespace bboe
