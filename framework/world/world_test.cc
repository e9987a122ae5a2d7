#include "framework/world/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "framework/core/input_error.h"

namespace bboe {
namespace {

Polygon box(double x0, double y0, double x1, double y1) { return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

Polygon rotatedRectangle(double cx, double cy, double yaw, double length, double width) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  Polygon out;
  for (const auto& [u, v] : {std::pair{0.5, 0.5}, {-0.5, 0.5}, {-0.5, -0.5}, {0.5, -0.5}}) {
    const double lx = u * length;
    const double ly = v * width;
    out.vertices.push_back({cx + c * lx - s * ly, cy + s * lx + c * ly});
  }
  return out;
}

double signedArea(const Polygon& p) {
  double twice = 0.0;
  for (std::size_t i = 0; i < p.vertices.size(); ++i) {
    const Point2& a = p.vertices[i];
    const Point2& b = p.vertices[(i + 1) % p.vertices.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return twice / 2.0;
}

// A U open at the top: solid [0,6]x[0,4] minus the notch [2,4]x[1,4].
Polygon uShape() { return Polygon{{{0, 0}, {6, 0}, {6, 4}, {4, 4}, {4, 1}, {2, 1}, {2, 4}, {0, 4}}}; }

const Aabb kBounds{-10.0, -10.0, 10.0, 10.0};

TEST(WorldTest, GrazingAnObstacleEdgeIsValid) {
  const World world(kBounds, {box(0, 0, 1, 1)});
  EXPECT_TRUE(world.isValid(box(1 + 1e-9, 0, 2, 1)));
  EXPECT_TRUE(world.isValid(box(0, 1 + 1e-9, 1, 2)));
  // A diamond whose tip stops 1e-9 short of the right edge.
  EXPECT_TRUE(world.isValid(Polygon{{{1 + 1e-9, 0.5}, {1.5, 0}, {2, 0.5}, {1.5, 1}}}));
}

TEST(WorldTest, SharingAVertexOrAnEdgeIsACollision) {
  const World world(kBounds, {box(0, 0, 1, 1)});
  EXPECT_FALSE(world.isValid(box(1, 1, 2, 2)));                                  // shared corner
  EXPECT_FALSE(world.isValid(box(1, 0, 2, 1)));                                  // shared edge
  EXPECT_FALSE(world.isValid(box(1, 0.25, 2, 0.75)));                            // edge on edge
  EXPECT_FALSE(world.isValid(Polygon{{{1, 0.5}, {1.5, 0}, {2, 0.5}, {1.5, 1}}}));  // tip on edge
}

TEST(WorldTest, OverlappingIsACollision) {
  const World world(kBounds, {box(0, 0, 1, 1)});
  EXPECT_FALSE(world.isValid(box(0.5, 0.5, 1.5, 1.5)));
  EXPECT_FALSE(world.isValid(rotatedRectangle(1.0, 0.5, 0.3, 0.5, 3.0)));
}

TEST(WorldTest, BodyInsideTheSolidPartOfANonConvexObstacleIsACollision) {
  const World world(kBounds, {uShape()});
  EXPECT_FALSE(world.isValid(box(0.5, 0.5, 1.5, 3.5)));  // in the left arm
  EXPECT_FALSE(world.isValid(box(1, 0.2, 5, 0.8)));      // along the bottom
}

TEST(WorldTest, BodyInTheNotchOfAUIsValidUntilItTouches) {
  const World world(kBounds, {uShape()});
  EXPECT_TRUE(world.isValid(box(2.5, 1.5, 3.5, 3.5)));
  EXPECT_TRUE(world.isValid(box(2.5, 1.5, 3.5, 6.0)));  // sticking out of the opening
  EXPECT_FALSE(world.isValid(box(2.5, 1.0, 3.5, 2.0)));  // resting on the notch floor
  EXPECT_FALSE(world.isValid(box(2.0, 1.5, 3.0, 2.0)));  // against the notch wall
}

TEST(WorldTest, ObstacleInsideABodyIsACollision) {
  const World world(kBounds, {Polygon{{{0.4, 0.4}, {0.6, 0.4}, {0.5, 0.6}}}});
  const Polygon body = box(0, 0, 1, 1);
  EXPECT_FALSE(world.isValid(body));
  const Polygon clockwise{{body.vertices.rbegin(), body.vertices.rend()}};
  EXPECT_FALSE(world.isValid(clockwise));
}

TEST(WorldTest, BodiesMustStayInsideTheClosedBounds) {
  const World world(Aabb{0, 0, 10, 10}, {});
  EXPECT_TRUE(world.isValid(box(0, 0, 10, 10)));
  EXPECT_TRUE(world.isValid(box(9, 9, 10, 10)));
  EXPECT_FALSE(world.isValid(box(9, 9, 10 + 1e-9, 10)));
  EXPECT_FALSE(world.isValid(box(-1e-9, 0, 1, 1)));
  EXPECT_FALSE(world.isValid(box(0, 0, 1, std::nan(""))));
}

TEST(WorldTest, FootprintIsValidOnlyWhenEveryBodyIs) {
  const World world(kBounds, {box(0, 0, 1, 1)});
  EXPECT_TRUE(world.isValid(Footprint{{box(2, 2, 3, 3), box(4, 4, 5, 5)}}));
  EXPECT_FALSE(world.isValid(Footprint{{box(2, 2, 3, 3), box(1, 1, 2, 2)}}));
  EXPECT_TRUE(world.isValid(Footprint{}));
}

TEST(WorldTest, ClockwiseObstaclesAreNormalisedToCounterClockwise) {
  const Polygon counter_clockwise = box(0, 0, 1, 1);
  const Polygon clockwise{{counter_clockwise.vertices.rbegin(), counter_clockwise.vertices.rend()}};
  const World world(kBounds, {clockwise});
  EXPECT_GT(signedArea(world.obstacles()[0]), 0.0);
  EXPECT_FALSE(world.isValid(box(0.2, 0.2, 0.4, 0.4)));
}

TEST(WorldTest, AFreePointIsInsideTheBoundsAndOutsideEveryObstacle) {
  const World world(kBounds, {uShape()});
  EXPECT_TRUE(world.isFreePoint({3, 2}));     // in the U's notch
  EXPECT_FALSE(world.isFreePoint({1, 2}));    // in its solid arm
  EXPECT_FALSE(world.isFreePoint({2, 2}));    // on its boundary
  EXPECT_FALSE(world.isFreePoint({3, 1}));    // on the notch's floor
  EXPECT_FALSE(world.isFreePoint({-11, 2}));  // outside the bounds
  EXPECT_FALSE(world.isFreePoint({NAN, 2}));
}

TEST(WorldTest, IsSimplePolygonRejectsBowTiesAndDegenerateInput) {
  EXPECT_TRUE(isSimplePolygon(box(0, 0, 1, 1)));
  EXPECT_TRUE(isSimplePolygon(uShape()));
  EXPECT_FALSE(isSimplePolygon(Polygon{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}}));
  EXPECT_FALSE(isSimplePolygon(Polygon{{{0, 0}, {1, 1}}}));
  EXPECT_FALSE(isSimplePolygon(Polygon{{{0, 0}, {1, 0}, {INFINITY, 1}}}));
}

TEST(WorldTest, ConstructorRejectsNonSimpleObstaclesAndEmptyBounds) {
  try {
    World(kBounds, {box(0, 0, 1, 1), Polygon{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}}});
    FAIL() << "a bow-tie obstacle was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "obstacles[1]");
  }
  EXPECT_THROW(World(Aabb{0, 0, 0, 10}, {}), InputError);
}

TEST(WorldTest, ObstacleAreaCountsOverlapsOnceAndClipsToTheBounds) {
  EXPECT_DOUBLE_EQ(World(kBounds, {box(0, 0, 2, 2), box(1, 1, 3, 3)}).obstacleArea(), 7.0);
  EXPECT_DOUBLE_EQ(World(Aabb{0, 0, 10, 10}, {box(-1, -1, 1, 1)}).obstacleArea(), 1.0);
  EXPECT_DOUBLE_EQ(World(kBounds, {uShape()}).obstacleArea(), 18.0);
  // A frame of four boxes encloses a hole that is not obstacle area.
  EXPECT_DOUBLE_EQ(World(kBounds, {box(0, 0, 4, 1), box(0, 3, 4, 4), box(0, 0, 1, 4), box(3, 0, 4, 4)}).obstacleArea(),
                   12.0);
  EXPECT_DOUBLE_EQ(World(kBounds, {}).obstacleArea(), 0.0);
}

TEST(WorldTest, MovedWorldKeepsAnswering) {
  World original(kBounds, {box(0, 0, 1, 1)});
  const World moved = std::move(original);
  EXPECT_FALSE(moved.isValid(box(0.5, 0.5, 2, 2)));
  EXPECT_TRUE(moved.isValid(box(2, 2, 3, 3)));
}

// A star-shaped polygon (vertices at increasing angles around a centre) is simple by construction.
Polygon randomStar(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> centre(lo, hi);
  std::uniform_real_distribution<double> radius(0.3, 2.5);
  std::uniform_int_distribution<int> count(3, 9);
  const double cx = centre(rng);
  const double cy = centre(rng);
  const int n = count(rng);
  Polygon out;
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * std::numbers::pi * (k + 0.8 * std::uniform_real_distribution<double>(0, 1)(rng)) / n;
    const double r = radius(rng);
    out.vertices.push_back({cx + r * std::cos(angle), cy + r * std::sin(angle)});
  }
  return out;
}

TEST(WorldTest, BroadPhaseAgreesWithCheckingEveryObstacleAlone) {
  std::mt19937 rng(20240611);
  const Aabb bounds{0, 0, 100, 100};
  std::vector<Polygon> obstacles;
  while (obstacles.size() < 1000) {
    Polygon star = randomStar(rng, -2.0, 102.0);
    if (isSimplePolygon(star)) obstacles.push_back(std::move(star));
  }
  const World world(bounds, obstacles);
  std::vector<World> one_obstacle_worlds;
  for (const Polygon& obstacle : obstacles) one_obstacle_worlds.emplace_back(bounds, std::vector<Polygon>{obstacle});

  std::uniform_real_distribution<double> position(-1.0, 101.0);
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> length(0.1, 3.0);
  std::uniform_real_distribution<double> width(0.1, 2.0);
  int valid = 0;
  const int kBodies = 10000;
  for (int b = 0; b < kBodies; ++b) {
    const Polygon body = rotatedRectangle(position(rng), position(rng), yaw(rng), length(rng), width(rng));
    bool brute_force = true;
    for (const World& single : one_obstacle_worlds) brute_force = brute_force && single.isValid(body);
    ASSERT_EQ(world.isValid(body), brute_force) << "body " << b;
    valid += brute_force ? 1 : 0;
  }
  // Both answers must be common, or the comparison says little.
  EXPECT_GT(valid, kBodies / 10);
  EXPECT_LT(valid, kBodies * 9 / 10);
}

}  // namespace
}  // namespace bboe
