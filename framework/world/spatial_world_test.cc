// Spatial worlds: spheres against the bounds and against cuboids grown by a margin.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "framework/core/input_error.h"
#include "framework/world/world.h"

namespace bboe {
namespace {

// 10 x 10 x 4 m with one cuboid [4, 6] x [4, 6] x [0, 2].
World oneCuboid(double margin = 0.0) { return World::ofCuboids(Box3{0, 0, 0, 10, 10, 4}, {Box3{4, 4, 0, 6, 6, 2}}, margin); }

Footprint sphereAt(double x, double y, double z, double r) {
  Footprint f;
  f.spheres.push_back({{x, y, z}, r});
  return f;
}

TEST(SpatialWorldTest, ASphereTouchingACuboidCollidesAndOneJustClearOfItDoesNot) {
  const World world = oneCuboid();
  EXPECT_FALSE(world.isValid(sphereAt(3.5, 5, 1, 0.5)));           // touches the face x = 4
  EXPECT_TRUE(world.isValid(sphereAt(3.5 - 1e-9, 5, 1, 0.5)));
  EXPECT_FALSE(world.isValid(sphereAt(5, 5, 2.5, 0.5)));           // rests on the top face
  EXPECT_TRUE(world.isValid(sphereAt(5, 5, 2.5 + 1e-9, 0.5)));
  // Beside a corner the test is round: (3.7, 3.7, 1) is 0.424 m from the edge x = y = 4.
  EXPECT_TRUE(world.isValid(sphereAt(3.7, 3.7, 1, 0.42)));
  EXPECT_FALSE(world.isValid(sphereAt(3.7, 3.7, 1, 0.43)));
  EXPECT_FALSE(world.isValid(sphereAt(5, 5, 1, 0.1)));             // inside it
}

// The margin grows a cuboid by a ball: the corner stays round, exactly as a sphere grown by it.
TEST(SpatialWorldTest, AnObstacleMarginIsTheMinkowskiSumWithABall) {
  // Tall enough that the bounds never decide: the margin grows the cuboid, not the sphere.
  const World grown = World::ofCuboids(Box3{0, 0, 0, 10, 10, 6}, {Box3{4, 4, 0, 6, 6, 2}}, 0.375);
  const World plain = World::ofCuboids(Box3{0, 0, 0, 10, 10, 6}, {Box3{4, 4, 0, 6, 6, 2}});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(2.0, 8.0), height(1.0, 3.5), radius(0.05, 0.5);
  for (int i = 0; i < 2000; ++i) {
    const double x = coordinate(rng), y = coordinate(rng), z = height(rng), r = radius(rng);
    EXPECT_EQ(grown.isValid(sphereAt(x, y, z, r)), plain.isValid(sphereAt(x, y, z, r + 0.375))) << x << " " << y << " " << z;
  }
  // Beside an edge the grown cuboid is round: (3.7, 3.7) lies 0.424 m from the edge x = y = 4,
  // inside the box grown by 0.375 on each side but outside the ball's sweep.
  EXPECT_TRUE(grown.isValid(sphereAt(3.7, 3.7, 1, 0.04)));
  EXPECT_FALSE(grown.isValid(sphereAt(3.7, 3.7, 1, 0.06)));
  EXPECT_FALSE(grown.isFreeSpatialPoint({3.7, 5, 1}));  // 0.3 m from the face, within the margin
  EXPECT_TRUE(grown.isFreeSpatialPoint({3.6, 5, 1}));
}

TEST(SpatialWorldTest, SpheresStayInsideTheClosedBoundsOnEveryAxis) {
  const World world = oneCuboid();
  EXPECT_TRUE(world.isValid(sphereAt(1, 1, 0.5, 0.5)));    // touching the floor is allowed
  EXPECT_FALSE(world.isValid(sphereAt(1, 1, 0.49, 0.5)));
  EXPECT_FALSE(world.isValid(sphereAt(1, 1, 3.6, 0.5)));   // through the ceiling
  EXPECT_FALSE(world.isValid(sphereAt(9.6, 1, 1, 0.5)));
  EXPECT_FALSE(world.isValid(sphereAt(NAN, 1, 1, 0.5)));
}

TEST(SpatialWorldTest, PlanarBodiesAndSpheresBelongToTheirOwnWorlds) {
  const World spatial = oneCuboid();
  const World planar(Aabb{0, 0, 10, 10}, {});
  const Polygon square{{{1, 1}, {2, 1}, {2, 2}, {1, 2}}};
  EXPECT_FALSE(spatial.isValid(square));
  EXPECT_FALSE(planar.isValid(Sphere{{1, 1, 1}, 0.5}));
  EXPECT_FALSE(spatial.isFreePoint({1, 1}));
  EXPECT_TRUE(spatial.spatial());
  EXPECT_FALSE(planar.spatial());
}

TEST(SpatialWorldTest, ARebuiltWorldIsTheSameWorld) {
  const World world = World::ofCuboids(Box3{0, 0, 0, 10, 10, 4}, {Box3{4, 4, 0, 6, 6, 2}}, 0.375);
  const World copy = world.rebuilt();
  EXPECT_TRUE(copy.spatial());
  EXPECT_EQ(copy.obstacleMargin(), 0.375);
  for (const double x : {3.0, 3.3, 3.6, 5.0}) EXPECT_EQ(copy.isValid(sphereAt(x, 5, 1, 0.25)), world.isValid(sphereAt(x, 5, 1, 0.25))) << x;
}

TEST(SpatialWorldTest, ConstructorRejectsEmptyBoundsAndInvertedCuboids) {
  EXPECT_THROW(World::ofCuboids(Box3{0, 0, 0, 10, 10, 0}, {}), InputError);
  EXPECT_THROW(World::ofCuboids(Box3{0, 0, 0, 10, 10, 4}, {Box3{5, 5, 5, 4, 6, 6}}), InputError);
  EXPECT_THROW(World::ofCuboids(Box3{0, 0, 0, 10, 10, 4}, {}, -1.0), InputError);
}

}  // namespace
}  // namespace bboe
