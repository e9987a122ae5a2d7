#include "framework/planning/param_set.h"

#include <gtest/gtest.h>

#include "framework/core/input_error.h"

namespace bboe {
namespace {

struct Options {
  double k_bias = 0.85;
  int n = 500;
  bool flag = false;
};

class ParamSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    params.declare("k_bias", &options.k_bias, 0.0, 1.0, "bias");
    params.declare("N", &options.n, 1, 100000, "skip");
    params.declare("flag", &options.flag, "a switch");
  }
  Options options;
  ParamSet params;
};

TEST_F(ParamSetTest, SetsTypedValuesInRange) {
  params.set("k_bias", "0.75");
  params.set("N", "100");
  params.set("flag", "true");
  EXPECT_DOUBLE_EQ(options.k_bias, 0.75);
  EXPECT_EQ(options.n, 100);
  EXPECT_TRUE(options.flag);
  EXPECT_EQ(params.values()["N"], 100);
  EXPECT_EQ(params.values()["k_bias"], 0.75);
}

TEST_F(ParamSetTest, RejectsUnknownMalformedAndOutOfRange) {
  EXPECT_THROW(params.set("nope", "1"), InputError);
  EXPECT_THROW(params.set("k_bias", "1.5"), InputError);
  EXPECT_THROW(params.set("k_bias", "abc"), InputError);
  EXPECT_THROW(params.set("k_bias", "nan"), InputError);
  EXPECT_THROW(params.set("N", "2.5"), InputError);
  EXPECT_THROW(params.set("N", "0"), InputError);
  EXPECT_THROW(params.set("flag", "maybe"), InputError);
  EXPECT_DOUBLE_EQ(options.k_bias, 0.85);  // failed sets leave the value alone
  try {
    params.set("k_bias", std::string("2"), "manifest.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("manifest.yaml: k_bias"), std::string::npos) << e.what();
  }
}

TEST_F(ParamSetTest, AcceptsJsonValues) {
  params.set("N", nlohmann::json(250), "m.yaml");
  params.set("k_bias", nlohmann::json(0.95), "m.yaml");
  params.set("flag", nlohmann::json(true), "m.yaml");
  EXPECT_EQ(options.n, 250);
  EXPECT_DOUBLE_EQ(options.k_bias, 0.95);
  EXPECT_TRUE(options.flag);
  EXPECT_THROW(params.set("N", nlohmann::json::array(), "m.yaml"), InputError);
}

}  // namespace
}  // namespace bboe
