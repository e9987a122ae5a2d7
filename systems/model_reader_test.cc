// Every bad model value is an InputError naming the file and the key.
#include "systems/model_reader.h"

#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "systems/system_test_support.h"
#include <yaml-cpp/yaml.h>

#include "framework/core/input_error.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

struct BadModel {
  const char* system;
  const char* yaml;  // overrides on top of the embedded defaults
  const char* key;   // the key the error must name
};

void PrintTo(const BadModel& bad, std::ostream* os) { *os << bad.system << " with " << bad.yaml; }

class BadModelTest : public ::testing::TestWithParam<BadModel> {};

TEST_P(BadModelTest, ThrowsInputErrorNamingTheKey) {
  const BadModel& bad = GetParam();
  const std::string path = testing::writeModelFile("bad_model.yaml", bad.yaml);
  try {
    systemRegistry().makeFromModelFile(bad.system, path);
    FAIL() << "accepted " << bad.yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.field(), bad.key) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllSystems, BadModelTest,
    ::testing::Values(BadModel{"diff_drive", "max_vel: .nan", "max_vel"},
                      BadModel{"diff_drive", "max_vel: fast", "max_vel"},
                      BadModel{"diff_drive", "max_vel: [1, 2]", "max_vel"},
                      BadModel{"diff_drive", "max_vel: ~", "max_vel"},
                      BadModel{"diff_drive", "min_vel: 0.6", "min_vel"},
                      BadModel{"diff_drive", "min_angular_vel: 1", "min_angular_vel"},
                      BadModel{"diff_drive", "size: [-0.5, 0.25]", "size"},
                      BadModel{"diff_drive", "size: [0.5]", "size"},
                      BadModel{"diff_drive", "size: 0.5", "size"},
                      BadModel{"diff_drive", "dt: 0", "dt"},
                      BadModel{"diff_drive", "dt: -0.1", "dt"},
                      BadModel{"diff_drive", "dt: .inf", "dt"},
                      BadModel{"diff_drive", "distance_weights: [1]", "distance_weights"},
                      BadModel{"diff_drive", "distance_weights: [1, -0.5]", "distance_weights"},
                      BadModel{"diff_drive", "edge_duration_steps: [20, 5]", "edge_duration_steps"},
                      BadModel{"diff_drive", "edge_duration_steps: [2.5, 5]", "edge_duration_steps"},
                      BadModel{"diff_drive", "edge_duration_steps: [0, 5]", "edge_duration_steps"},
                      BadModel{"diff_drive", "edge_duration_steps: [5, 1e12]", "edge_duration_steps"},
                      BadModel{"diff_drive", "edge_duration_steps: [5]", "edge_duration_steps"},
                      BadModel{"diff_drive", "dynamics: unicycle2", "dynamics"},
                      BadModel{"diff_drive", "shape: sphere", "shape"},
                      BadModel{"unicycle", "max_acc_abs: -0.25", "max_acc_abs"},
                      BadModel{"unicycle", "max_angular_acc: .nan", "max_angular_acc"},
                      BadModel{"unicycle", "min_vel: 1", "min_vel"},
                      BadModel{"unicycle", "distance_weights: [1, 0.5]", "distance_weights"},
                      BadModel{"unicycle", "size: [0.5, 0]", "size"},
                      BadModel{"car_with_trailer", "l: 0", "l"},
                      BadModel{"car_with_trailer", "hitch_lengths: [0.5, 0.5]", "hitch_lengths"},
                      BadModel{"car_with_trailer", "hitch_lengths: [-0.5]", "hitch_lengths"},
                      BadModel{"car_with_trailer", "num_trailers: 2", "num_trailers"},
                      BadModel{"car_with_trailer", "diff_max_abs: .nan", "diff_max_abs"},
                      BadModel{"car_with_trailer", "diff_max_abs: 4", "diff_max_abs"},
                      BadModel{"car_with_trailer", "max_steering_abs: 1.6", "max_steering_abs"},
                      BadModel{"car_with_trailer", "size_trailer: [0.3, -0.25]", "size_trailer"},
                      BadModel{"car_with_trailer", "shape_trailer: sphere", "shape_trailer"},
                      BadModel{"car_with_trailer", "distance_weights: [1, 0.5]", "distance_weights"},
                      BadModel{"official_unicycle", "radius: 0", "radius"},
                      BadModel{"diff_drive", "shape: circle", "radius"},
                      BadModel{"official_unicycle", "action_grid: [[1, 2], [0, 9]]", "action_grid"},
                      BadModel{"official_unicycle", "action_grid: [[1, 2]]", "action_grid"},
                      BadModel{"official_unicycle", "action_grid: [[1, 2], []]", "action_grid[1]"},
                      BadModel{"official_unicycle", "action_grid: [[1, .nan], [0]]", "action_grid[0]"}));

// Every key of the embedded model is required, but the optional action set: the factory, given
// a model without it, names it.
class MissingKeyTest : public ::testing::TestWithParam<std::string> {};

TEST_P(MissingKeyTest, EveryModelKeyIsRequired) {
  const SystemEntry& entry = *systemRegistry().find(GetParam());
  // Kept so dynobench's car1_v0.yaml loads as is; it only feeds dynobench's time heuristic.
  const std::set<std::string> unused = {"max_angular_vel"};
  const std::set<std::string> optional = {"action_grid", "bundle_edges", "bundle_extreme_fractions", "integrator"};
  const YAML::Node defaults = YAML::Load(std::string(entry.default_model_yaml));
  for (const auto& item : defaults) {
    const std::string key = item.first.as<std::string>();
    if ((entry.name == "car_with_trailer" && unused.count(key)) || optional.count(key)) continue;
    YAML::Node model = YAML::Clone(defaults);
    model.remove(key);
    try {
      entry.factory(model, "model.yaml");
      ADD_FAILURE() << entry.name << " accepted a model without " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), key) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllSystems, MissingKeyTest, ::testing::ValuesIn(systemRegistry().names()));

TEST(ModelReaderTest, RefusesANonMapModel) {
  EXPECT_THROW(ModelReader(YAML::Load("[1, 2]"), "list.yaml"), InputError);
}

}  // namespace
}  // namespace bboe
