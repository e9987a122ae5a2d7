#pragma once
// Plain 3-D values for spatial worlds (the official quadrotor's): points, axis-aligned
// cuboids and spheres. Exact predicates (CGAL) live behind framework/world/.

namespace bboe {

struct Point3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// A closed axis-aligned cuboid: spatial world bounds and obstacles.
struct Box3 {
  double min_x = 0.0;
  double min_y = 0.0;
  double min_z = 0.0;
  double max_x = 0.0;
  double max_y = 0.0;
  double max_z = 0.0;
};

struct Sphere {
  Point3 center;
  double radius = 0.0;
};

}  // namespace bboe
