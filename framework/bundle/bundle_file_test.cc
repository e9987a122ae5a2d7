#include "framework/bundle/bundle_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "framework/bundle/bundle_generator.h"
#include "framework/bundle/bundle_test_support.h"
#include "framework/core/input_error.h"

namespace bboe {
namespace {

namespace fs = std::filesystem;

// Offsets of the fixed header fields (see bundle_file.h).
constexpr std::size_t kVersionOffset = 8;
constexpr std::size_t kEndianOffset = 12;

class BundleFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           (std::string("bboe_bundle_file_test_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  // Expects loading `path` for diff_drive to be refused, naming `field`.
  void expectRefused(const std::string& path, const std::string& field) const {
    try {
      loadBundle(path, *system_);
      FAIL() << "loaded " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.field(), field) << e.what();
    }
  }

  std::shared_ptr<const System> system_ = testing::builtinSystem("diff_drive");
  EdgeBundle bundle_ = generateBundle(*system_, {300, 5});
  std::string bytes_ = serializeBundle(bundle_.identity(), bundle_.columns());
  fs::path dir_;
};

TEST_F(BundleFileTest, RoundTripKeepsEveryValue) {
  const std::string path = (dir_ / "round.bboe").string();
  saveBundle(bundle_, path);
  const EdgeBundle loaded = loadBundle(path, *system_);
  EXPECT_EQ(loaded.identity().system_name, "diff_drive");
  EXPECT_EQ(loaded.identity().parameter_hash, system_->parameterHash());
  EXPECT_EQ(loaded.columns().start_free, bundle_.columns().start_free);
  EXPECT_EQ(loaded.columns().end, bundle_.columns().end);
  EXPECT_EQ(loaded.columns().control, bundle_.columns().control);
  EXPECT_EQ(loaded.columns().steps, bundle_.columns().steps);
  EXPECT_EQ(loaded.columns().trajectory, bundle_.columns().trajectory);
  EXPECT_EQ(fs::file_size(path), bytes_.size());
}

TEST_F(BundleFileTest, RefusesBadMagic) {
  std::string bytes = bytes_;
  bytes[0] = 'X';
  expectRefused(write("magic.bboe", bytes), "magic");
}

TEST_F(BundleFileTest, RefusesAnotherFormatVersion) {
  std::string bytes = bytes_;
  bytes[kVersionOffset] = 2;
  expectRefused(write("version.bboe", bytes), "format_version");
}

TEST_F(BundleFileTest, RefusesAnotherByteOrder) {
  std::string bytes = bytes_;
  std::swap(bytes[kEndianOffset], bytes[kEndianOffset + 3]);
  std::swap(bytes[kEndianOffset + 1], bytes[kEndianOffset + 2]);
  expectRefused(write("endian.bboe", bytes), "endianness");
}

TEST_F(BundleFileTest, RefusesEveryTruncation) {
  for (std::size_t size : {std::size_t{0}, std::size_t{5}, std::size_t{20}, bytes_.size() / 2, bytes_.size() - 1}) {
    const std::string path = write("truncated.bboe", bytes_.substr(0, size));
    EXPECT_THROW(loadBundle(path, *system_), InputError) << size << " bytes";
  }
}

TEST_F(BundleFileTest, RefusesAFlippedPayloadByteByItsChecksum) {
  for (std::size_t offset : {bytes_.size() / 3, bytes_.size() / 2, bytes_.size() - 9}) {
    std::string bytes = bytes_;
    bytes[offset] ^= 0x10;
    const std::string path = write("flipped.bboe", bytes);
    expectRefused(path, "checksum");
    EXPECT_FALSE(readBundleFile(path, ChecksumPolicy::kReport).checksumMatches());
  }
  EXPECT_TRUE(readBundleFile(write("intact.bboe", bytes_), ChecksumPolicy::kReport).checksumMatches());
}

TEST_F(BundleFileTest, RefusesABundleOfAnotherSystem) {
  const auto unicycle = testing::builtinSystem("unicycle");
  const EdgeBundle other = generateBundle(*unicycle, {50, 5});
  expectRefused(write("unicycle.bboe", serializeBundle(other.identity(), other.columns())), "system");
}

TEST_F(BundleFileTest, RefusesABundleForOtherModelParameters) {
  BundleIdentity identity = bundle_.identity();
  identity.parameter_hash ^= 1;
  expectRefused(write("params.bboe", serializeBundle(identity, bundle_.columns())), "parameter_hash");
}

TEST_F(BundleFileTest, RefusesAMissingFile) { expectRefused((dir_ / "absent.bboe").string(), ""); }

}  // namespace
}  // namespace bboe
