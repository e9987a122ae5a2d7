#include "framework/bundle/bundle_file.h"

#include <fmt/core.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "framework/bundle/bundle_identity_check.h"
#include "framework/bundle/checksum.h"
#include "framework/core/input_error.h"
#include "framework/solution/solution.h"

namespace bboe {
namespace {

constexpr char kMagic[8] = {'B', 'B', 'O', 'E', 'E', 'D', 'G', 'E'};
constexpr std::uint32_t kEndianTag = 0x01020304u;
// Real models have a handful of components; larger values mean a corrupted header.
constexpr std::uint32_t kMaxNameLength = 256;

template <typename T>
void append(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <typename T>
void appendArray(std::string& out, const std::vector<T>& values) {
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// Reads fields in order from the file's bytes; running out means the file was truncated.
class ByteReader {
 public:
  ByteReader(const std::vector<char>& bytes, std::size_t end, const std::string& path)
      : bytes_(bytes), end_(end), path_(path) {}

  template <typename T>
  T read(const char* field) {
    T value;
    std::memcpy(&value, take(sizeof value, field), sizeof value);
    return value;
  }

  template <typename T>
  void readArray(std::vector<T>& out, std::size_t count, const char* field) {
    if (count > (end_ - pos_) / sizeof(T)) truncated(field);
    out.resize(count);
    if (count == 0) return;  // an empty vector's data() may be null, which memcpy must not get
    std::memcpy(out.data(), take(count * sizeof(T), field), count * sizeof(T));
  }

  std::string readString(std::size_t length, const char* field) { return std::string(take(length, field), length); }
  std::size_t position() const { return pos_; }

 private:
  const char* take(std::size_t size, const char* field) {
    if (size > end_ - pos_) truncated(field);
    const char* p = bytes_.data() + pos_;
    pos_ += size;
    return p;
  }
  [[noreturn]] void truncated(const char* field) const { throw InputError(path_, field, "file is truncated"); }

  const std::vector<char>& bytes_;
  std::size_t end_;
  std::size_t pos_ = 0;
  const std::string& path_;
};

std::vector<char> readWholeFile(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw InputError(path, "", "cannot open bundle file");
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw InputError(path, "", "cannot read bundle file size: " + error.message());
  std::vector<char> bytes(size);
  if (size > 0 && std::fread(bytes.data(), 1, size, file.get()) != size) {
    throw InputError(path, "", "cannot read bundle file");
  }
  return bytes;
}

}  // namespace

std::string serializeBundle(const BundleIdentity& identity, const BundleColumns& columns) {
  std::string out;
  out.reserve(64 + identity.system_name.size() +
              sizeof(double) * (columns.start_free.size() + columns.end.size() + columns.control.size()) +
              sizeof(std::uint32_t) * columns.steps.size() + sizeof(float) * columns.trajectory.size());
  out.append(kMagic, sizeof kMagic);
  append(out, kBundleFormatVersion);
  append(out, kEndianTag);
  append(out, static_cast<std::uint32_t>(identity.system_name.size()));
  out.append(identity.system_name);
  append(out, identity.parameter_hash);
  append(out, identity.dt);
  append(out, static_cast<std::uint32_t>(identity.state_dim));
  append(out, static_cast<std::uint32_t>(identity.control_dim));
  append(out, static_cast<std::uint64_t>(columns.edge_count));
  append(out, static_cast<std::uint64_t>(columns.trajectory.size() / static_cast<std::size_t>(identity.state_dim)));
  appendArray(out, columns.start_free);
  appendArray(out, columns.end);
  appendArray(out, columns.control);
  appendArray(out, columns.steps);
  appendArray(out, columns.trajectory);
  append(out, bundleChecksum(out.data(), out.size()));
  return out;
}

void saveBundle(const EdgeBundle& bundle, const std::string& path) {
  writeFileAtomically(path, serializeBundle(bundle.identity(), bundle.columns()));
}

BundleFileContents readBundleFile(const std::string& path, ChecksumPolicy policy) {
  const std::vector<char> bytes = readWholeFile(path);
  BundleFileContents contents;
  contents.file_bytes = bytes.size();
  if (bytes.size() < sizeof kMagic + sizeof(std::uint64_t)) throw InputError(path, "magic", "file is truncated");
  const std::size_t payload_end = bytes.size() - sizeof(std::uint64_t);
  ByteReader reader(bytes, payload_end, path);

  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) throw InputError(path, "magic", "not a BBoE bundle file");
  reader.readString(sizeof kMagic, "magic");
  const auto version = reader.read<std::uint32_t>("format_version");
  if (version != kBundleFormatVersion) {
    throw InputError(path, "format_version",
                     fmt::format("version {} is not the supported version {}", version, kBundleFormatVersion));
  }
  if (reader.read<std::uint32_t>("endianness") != kEndianTag) {
    throw InputError(path, "endianness", "written with another byte order");
  }
  const auto name_length = reader.read<std::uint32_t>("system");
  if (name_length == 0 || name_length > kMaxNameLength) throw InputError(path, "system", "bad system name length");
  BundleIdentity& id = contents.identity;
  id.system_name = reader.readString(name_length, "system");
  id.parameter_hash = reader.read<std::uint64_t>("parameter_hash");
  id.dt = reader.read<double>("dt");
  id.state_dim = static_cast<int>(reader.read<std::uint32_t>("state_dim"));
  id.control_dim = static_cast<int>(reader.read<std::uint32_t>("control_dim"));
  if (id.state_dim < kPoseDim || id.state_dim > kMaxStateDim) throw InputError(path, "state_dim", "out of range");
  if (id.control_dim < 1 || id.control_dim > kMaxControlDim) throw InputError(path, "control_dim", "out of range");
  const auto n = reader.read<std::uint64_t>("edge_count");
  const auto total_steps = reader.read<std::uint64_t>("trajectory_steps");

  // The checksum is verified before the sizes are trusted to allocate the columns.
  std::memcpy(&contents.stored_checksum, bytes.data() + payload_end, sizeof(std::uint64_t));
  contents.computed_checksum = bundleChecksum(bytes.data(), payload_end);
  if (policy == ChecksumPolicy::kRequireMatch && !contents.checksumMatches()) {
    throw InputError(path, "checksum", "does not match the contents: the file is corrupted or truncated");
  }

  const auto sd = static_cast<std::size_t>(id.state_dim);
  BundleColumns& columns = contents.columns;
  columns.edge_count = n;
  reader.readArray(columns.start_free, (sd - kPoseDim) * n, "start_free");
  reader.readArray(columns.end, sd * n, "end");
  reader.readArray(columns.control, static_cast<std::size_t>(id.control_dim) * n, "control");
  reader.readArray(columns.steps, n, "steps");
  reader.readArray(columns.trajectory, sd * total_steps, "trajectory");
  if (reader.position() != payload_end) throw InputError(path, "trajectory", "unexpected bytes after the payload");
  std::uint64_t step_sum = 0;
  for (std::uint32_t s : columns.steps) step_sum += s;
  if (step_sum != total_steps) throw InputError(path, "steps", "do not add up to the trajectory length");
  return contents;
}

EdgeBundle loadBundle(const std::string& path, const System& system) {
  BundleFileContents contents = readBundleFile(path);
  requireBundleMatches(contents.identity, system, path);
  return EdgeBundle(system, std::move(contents.columns), path);
}

}  // namespace bboe
