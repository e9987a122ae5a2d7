#include "systems/system_registry.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "framework/core/input_error.h"
#include "systems/system_test_support.h"

namespace bboe {
namespace {

using testing::writeModelFile;

TEST(SystemRegistryTest, FindsSystemsByNameAndDynobenchAlias) {
  const SystemRegistry& registry = systemRegistry();
  for (const auto& [alias, name] : {std::pair{"unicycle1_v0", "diff_drive"}, std::pair{"unicycle2_v0", "unicycle"},
                                    std::pair{"car1_v0", "car_with_trailer"}}) {
    ASSERT_NE(registry.find(alias), nullptr) << alias;
    EXPECT_EQ(registry.find(alias)->name, name);
    ASSERT_NE(registry.find(name), nullptr) << name;
    EXPECT_EQ(registry.makeDefault(alias)->name(), alias);  // our model, under dynobench's name
  }
  EXPECT_EQ(registry.find("quadrotor"), nullptr);
}

TEST(SystemRegistryTest, UnknownNamesAreInputErrors) {
  try {
    systemRegistry().makeDefault("quadrotor");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "system");
    EXPECT_NE(std::string(e.what()).find("quadrotor"), std::string::npos);
  }
  EXPECT_THROW(systemRegistry().makeFromModelFile("quadrotor", "unused.yaml"), InputError);
}

TEST(SystemRegistryTest, RegisteringANameTwiceIsRefused) {
  SystemRegistry registry;
  registerBuiltinSystems(registry);
  EXPECT_THROW(registerBuiltinSystems(registry), std::logic_error);
}

TEST(SystemRegistryTest, DefaultsAreBuiltOnceAndShared) {
  EXPECT_EQ(systemRegistry().makeDefault("diff_drive"), systemRegistry().makeDefault("diff_drive"));
  EXPECT_EQ(systemRegistry().makeDefault("unicycle1_v0"), systemRegistry().makeDefault("unicycle1_v0"));
}

// dynobench integrates its models with explicit Euler at dt (iDb-A*'s stored solutions replay
// to 1e-5 that way and drift by centimetres under RK4), so its types are the same models
// integrated so, with their own parameter hash and bundles.
TEST(SystemRegistryTest, DynobenchTypesIntegrateAsDynobenchDoes) {
  for (const auto& [type, name] : {std::pair{"unicycle1_v0", "diff_drive"}, std::pair{"unicycle2_v0", "unicycle"},
                                   std::pair{"car1_v0", "car_with_trailer"}}) {
    const auto ours = systemRegistry().makeDefault(name);
    const auto theirs = systemRegistry().makeDefault(type);
    EXPECT_EQ(ours->description().integrator, Integrator::kRk4);
    EXPECT_EQ(theirs->description().integrator, Integrator::kEuler);
    EXPECT_NE(ours->parameterHash(), theirs->parameterHash()) << type;
    EXPECT_EQ(theirs->name(), type);
    State x = State::Zero(theirs->stateDim());
    Control u = theirs->controlBounds().upper;
    State x_dot(theirs->stateDim());
    theirs->derivative(x, u, x_dot);
    const State euler = x + theirs->dt() * x_dot;
    EXPECT_LT((theirs->step(x, u) - euler).norm(), 1e-12) << type;
    EXPECT_GT((ours->step(x, u) - euler).norm(), 1e-6) << type;
  }
}

TEST(SystemRegistryTest, ModelFileKeysOverrideTheDefaults) {
  const std::string path = writeModelFile("faster_diff_drive.yaml", "max_vel: 0.8\nedge_duration_steps: [2, 9]\n");
  const auto system = systemRegistry().makeFromModelFile("diff_drive", path);
  EXPECT_DOUBLE_EQ(system->controlBounds().upper[0], 0.8);
  EXPECT_DOUBLE_EQ(system->controlBounds().lower[0], -0.5);
  EXPECT_EQ(system->minEdgeSteps(), 2);
  EXPECT_EQ(system->maxEdgeSteps(), 9);
}

TEST(SystemRegistryTest, DynobenchModelFilesLoadUnchanged) {
  // dynobench's own model files, copied unchanged with its LICENSE (tests/data/dynobench/).
  const std::string models = std::string(BBOE_SOURCE_DIR) + "/tests/data/dynobench/models/";
  for (const char* alias : {"unicycle1_v0", "unicycle2_v0", "car1_v0"}) {
    const std::string path = models + alias + ".yaml";
    ASSERT_TRUE(std::ifstream(path)) << path;
    EXPECT_EQ(systemRegistry().makeFromModelFile(alias, path)->parameterHash(),
              systemRegistry().makeDefault(alias)->parameterHash())
        << alias;
  }
}

TEST(SystemRegistryTest, AnyChangedParameterChangesTheHash) {
  const std::uint64_t original = systemRegistry().makeDefault("car_with_trailer")->parameterHash();
  for (const char* change : {"l: 0.3", "hitch_lengths: [0.6]", "diff_max_abs: 0.7", "size_trailer: [0.3, 0.3]",
                             "max_vel: 0.6", "dt: 0.05", "edge_duration_steps: [5, 31]",
                             "distance_weights: [1, 0.5, 0.4]"}) {
    const std::string path = writeModelFile("changed_car.yaml", std::string(change) + "\n");
    EXPECT_NE(systemRegistry().makeFromModelFile("car_with_trailer", path)->parameterHash(), original) << change;
  }
}

TEST(SystemRegistryTest, UnknownModelKeysAreRefused) {
  const std::string path = writeModelFile("typo.yaml", "max_velocity: 0.8\n");
  try {
    systemRegistry().makeFromModelFile("diff_drive", path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.field(), "max_velocity");
  }
}

TEST(SystemRegistryTest, UnreadableModelFilesAreInputErrors) {
  EXPECT_THROW(systemRegistry().makeFromModelFile("diff_drive", "/nonexistent/model.yaml"), InputError);
  EXPECT_THROW(systemRegistry().makeFromModelFile("diff_drive", writeModelFile("list.yaml", "- 1\n- 2\n")),
               InputError);
  EXPECT_THROW(systemRegistry().makeFromModelFile("diff_drive", writeModelFile("broken.yaml", "dt: [1,\n")),
               InputError);
}

}  // namespace
}  // namespace bboe
