#pragma once
// Obstacle buffers (the official BBoE environments grow every obstacle by a margin): the
// obstacle's Minkowski sum with a disc, the disc taken as its circumscribed polygon, so the
// grown obstacle holds every point within `margin` of the original (conservative, never less).

#include "framework/geometry/polygon.h"

namespace bboe {

// `obstacle` must be simple (either orientation); the result is simple and counter-clockwise.
// A non-convex obstacle's sum may enclose holes; they are filled, which only adds obstacle.
Polygon inflateObstacle(const Polygon& obstacle, double margin);

}  // namespace bboe
