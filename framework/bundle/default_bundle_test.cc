#include "framework/bundle/default_bundle.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "framework/bundle/bundle_file.h"
#include "framework/bundle/bundle_test_support.h"

namespace bboe {
namespace {

namespace fs = std::filesystem;

// Restores an environment variable when the test ends.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      setenv(name, value, 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(BundleCacheDirectory, FollowsTheDocumentedOrder) {
  const ScopedEnv home("HOME", "/home/someone");
  {
    const ScopedEnv bboe("BBOE_CACHE_DIR", "/tmp/bboe-cache");
    const ScopedEnv xdg("XDG_CACHE_HOME", "/tmp/xdg");
    EXPECT_EQ(bundleCacheDirectory(), fs::path("/tmp/bboe-cache"));
  }
  {
    const ScopedEnv bboe("BBOE_CACHE_DIR", nullptr);
    const ScopedEnv xdg("XDG_CACHE_HOME", "/tmp/xdg");
    EXPECT_EQ(bundleCacheDirectory(), fs::path("/tmp/xdg/bboe"));
  }
  {
    const ScopedEnv bboe("BBOE_CACHE_DIR", nullptr);
    const ScopedEnv xdg("XDG_CACHE_HOME", "");
    EXPECT_EQ(bundleCacheDirectory(), fs::path("/home/someone/.cache/bboe"));
  }
}

TEST(DefaultBundle, IsGeneratedOnceCachedAndReloadable) {
  const fs::path dir = fs::temp_directory_path() / "bboe_default_bundle_test";
  fs::remove_all(dir);
  const ScopedEnv cache("BBOE_CACHE_DIR", dir.c_str());
  const auto system = testing::builtinSystem("diff_drive");

  const EdgeBundle& bundle = defaultBundle(*system);
  EXPECT_EQ(bundle.size(), kDefaultBundleEdges);
  EXPECT_EQ(&defaultBundle(*system), &bundle);  // loaded once per process

  const fs::path path = defaultBundlePath(*system);
  EXPECT_EQ(path.parent_path(), dir);
  EXPECT_NE(path.filename().string().find("diff_drive"), std::string::npos);
  ASSERT_TRUE(fs::exists(path));
  EXPECT_EQ(loadBundle(path.string(), *system).columns().end, bundle.columns().end);
  // No temporary file is left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bboe
