// What the glTF loader tests share (gltf_loader_test.cpp: well-formed files; gltf_malformed_test.cpp:
// one-line errors; gltf_exporter_audit_test.cpp: what common exporters write): a builder of small files
// (JSON with data: or external buffers, and .glb containers written byte by byte), the fixture with its
// temporary folder and the checks. Test-only. In a named namespace, so that every file's TEST_F uses the
// same fixture class (GoogleTest requires one per test suite).
#pragma once

#include "scenes/gltf_loader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "tests/base64.h"

namespace xs::gltf_test {

namespace fs = std::filesystem;

inline constexpr int kFloat = 5126;
inline constexpr int kUnsignedByte = 5121;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;

using test::Base64;

inline void PutLe32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

// Collects one binary buffer with its bufferViews and accessors, then emits the glTF JSON around a body.
class GltfBuilder {
 public:
  int AddView(const void* data, std::size_t size, int byte_stride = 0) {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    const std::size_t offset = bin_.size();
    const auto* bytes = static_cast<const uint8_t*>(data);
    bin_.insert(bin_.end(), bytes, bytes + size);
    std::string view =
        "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) + ",\"byteLength\":" + std::to_string(size);
    if (byte_stride != 0) view += ",\"byteStride\":" + std::to_string(byte_stride);
    views_.push_back(view + "}");
    return static_cast<int>(views_.size()) - 1;
  }
  template <typename T>
  int AddView(const std::vector<T>& values, int byte_stride = 0) {
    return AddView(values.data(), values.size() * sizeof(T), byte_stride);
  }
  int AddRawView(const std::string& json) {
    views_.push_back(json);
    return static_cast<int>(views_.size()) - 1;
  }
  // view < 0: no bufferView. `extra` is appended inside the object (",\"normalized\":true").
  int AddAccessor(int view, int component_type, uint64_t count, const std::string& type,
                  const std::string& extra = "") {
    std::string accessor = "{";
    if (view >= 0) accessor += "\"bufferView\":" + std::to_string(view) + ",";
    accessor += "\"componentType\":" + std::to_string(component_type) +
                ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"" + extra + "}";
    accessors_.push_back(accessor);
    return static_cast<int>(accessors_.size()) - 1;
  }
  int Floats(const std::vector<float>& values, const std::string& type) {
    const std::size_t components = type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 1;
    return AddAccessor(AddView(values), kFloat, values.size() / components, type);
  }
  int Indices16(const std::vector<uint16_t>& values) {
    return AddAccessor(AddView(values), kUnsignedShort, values.size(), "SCALAR");
  }

  std::vector<uint8_t>& bin() { return bin_; }

  std::string Json(const std::string& body, const std::string& buffer_uri) const {
    std::string json =
        "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":" + std::to_string(bin_.size());
    if (!buffer_uri.empty()) json += ",\"uri\":\"" + buffer_uri + "\"";
    json += "}],\"bufferViews\":[" + JoinJson(views_) + "],\"accessors\":[" + JoinJson(accessors_) + "]";
    if (!body.empty()) json += "," + body;
    return json + "}";
  }
  std::string WithDataUri(const std::string& body) const {
    return Json(body, "data:application/octet-stream;base64," + Base64(bin_));
  }
  // glTF 2.0 spec section 4.4: header, JSON chunk padded with spaces, BIN chunk padded with zeros.
  std::vector<uint8_t> Glb(const std::string& body) const {
    std::string json = Json(body, "");
    while (json.size() % 4 != 0) json += ' ';
    std::vector<uint8_t> bin = bin_;
    while (bin.size() % 4 != 0) bin.push_back(0);
    std::vector<uint8_t> out;
    PutLe32(out, 0x46546C67);
    PutLe32(out, 2);
    PutLe32(out, static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    PutLe32(out, static_cast<uint32_t>(json.size()));
    PutLe32(out, 0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    PutLe32(out, static_cast<uint32_t>(bin.size()));
    PutLe32(out, 0x004E4942);
    out.insert(out.end(), bin.begin(), bin.end());
    return out;
  }

 private:
  static std::string JoinJson(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : ",") + item;
    return out;
  }
  std::vector<uint8_t> bin_;
  std::vector<std::string> views_;
  std::vector<std::string> accessors_;
};

// A body with one mesh of one primitive, one node and one scene.
inline std::string OneMesh(const std::string& primitive, const std::string& node_extra = "",
                           const std::string& more = "") {
  return "\"meshes\":[{\"primitives\":[" + primitive + "]}],\"nodes\":[{\"mesh\":0" + node_extra +
         "}],\"scenes\":[{\"nodes\":[0]}],\"scene\":0" + (more.empty() ? "" : "," + more);
}

inline const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};
inline const std::vector<float> kUpNormals3 = {0, 0, 1, 0, 0, 1, 0, 0, 1};

class GltfLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("xs_gltf_" + std::to_string(::getpid()) + "_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::string WriteBytes(const std::string& name, const std::vector<uint8_t>& bytes) const {
    const std::string path = (dir_ / name).string();
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return path;
  }

  scenes::Scene Load(const std::string& path) const {
    core::Expected<scenes::Scene> scene = scenes::LoadGltf(path);
    EXPECT_TRUE(scene.has_value()) << scene.error().message;
    return scene.has_value() ? std::move(scene).value() : scenes::Scene{};
  }

  // The load fails with one line that starts with the file's name and contains `reason`.
  void ExpectError(const std::string& path, const std::string& reason) const {
    core::Expected<scenes::Scene> scene = scenes::LoadGltf(path);
    ASSERT_FALSE(scene.has_value()) << "loaded " << path;
    const std::string& message = scene.error().message;
    EXPECT_EQ(message.rfind("cannot load '" + path + "': ", 0), 0u) << message;
    EXPECT_NE(message.find(reason), std::string::npos) << "expected '" << reason << "' in: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }

  fs::path dir_;
};

inline void ExpectVec3Near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

inline std::vector<uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline int CountPrefixed(const std::vector<std::string>& lines, const std::string& prefix) {
  int n = 0;
  for (const std::string& line : lines) n += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

inline std::string AllWarnings(const scenes::Scene& scene) {
  std::string out;
  for (const std::string& w : scene.warnings) out += w + " | ";
  return out;
}

}  // namespace xs::gltf_test
