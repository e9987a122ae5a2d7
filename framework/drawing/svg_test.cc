#include "framework/drawing/svg.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/drawing/scenario_drawing.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

World twoObstacleWorld() {
  return World({0.0, 0.0, 20.0, 10.0}, {Polygon{{{1.0, 1.0}, {2.0, 1.0}, {2.0, 2.0}, {1.0, 2.0}}},
                                         Polygon{{{5.0, 5.0}, {7.0, 5.0}, {6.0, 8.0}}}});
}

TEST(SvgDrawing, DrawsEveryObstacleWithYUp) {
  SvgDrawing drawing(Aabb{0.0, 0.0, 20.0, 10.0});
  drawing.addWorld(twoObstacleWorld());
  const std::string svg = drawing.str();
  EXPECT_NE(svg.find("viewBox=\"0 0 20.000 10.000\""), std::string::npos) << svg;
  EXPECT_EQ(count(svg, "class=\"obstacle\""), 2);
  // World (1, 1) is 1 m above the bottom edge: 9 m below the top of the viewBox.
  EXPECT_NE(svg.find("1.000,9.000 2.000,9.000"), std::string::npos) << svg;
}

TEST(SvgDrawing, PolylinesPointsAndEscapedText) {
  SvgDrawing drawing(Aabb{-1.0, -1.0, 1.0, 1.0});
  const std::vector<Point2> path{{-1.0, -1.0}, {0.0, 0.0}, {1.0, 1.0}};
  drawing.addPolyline(path, "blue", 0.05);
  drawing.addPoint({0.0, 0.0}, "red");
  drawing.addText({0.0, 1.0}, "a < b & c", "black");
  const std::string svg = drawing.str();
  EXPECT_NE(svg.find("<polyline points=\"0.000,2.000 1.000,1.000 2.000,0.000\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("<circle class=\"point\" cx=\"1.000\" cy=\"1.000\""), std::string::npos) << svg;
  EXPECT_NE(svg.find(">a &lt; b &amp; c</text>"), std::string::npos) << svg;
}

TEST(SvgDrawing, SaveWritesTheWholeDrawing) {
  const std::filesystem::path dir = std::filesystem::path(BBOE_BINARY_DIR) / "svg_test_output";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  SvgDrawing drawing(Aabb{0.0, 0.0, 20.0, 10.0});
  drawing.addWorld(twoObstacleWorld());
  const std::string path = (dir / "world.svg").string();
  drawing.save(path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), drawing.str());
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
}

TEST(ScenarioDrawing, ShowsWorldRobotAtStartAndGoalAndGoalRegion) {
  const Scenario s = loadScenario(std::string(BBOE_SOURCE_DIR) + "/experiments/scenarios/car_with_trailer.yaml",
                                  systemRegistry());
  const std::string svg = drawScenario(s).str();
  EXPECT_EQ(count(svg, "class=\"obstacle\""), static_cast<int>(s.world.obstacles().size()));
  EXPECT_EQ(count(svg, "class=\"footprint\""), 4);  // car and trailer, at start and at goal
  EXPECT_EQ(count(svg, "class=\"goal-region\""), 1);
}

}  // namespace
}  // namespace bboe
