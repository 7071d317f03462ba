// What the CLI tests that write files share: a fixture owning a fresh temporary folder (removed afterwards)
// and a one-quad glTF that loads and prepares fast. Test-only.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/base64.h"

namespace xs::test {

class TempFolderTest : public testing::Test {
 protected:
  void SetUp() override {
    char dir_template[] = "/tmp/xs_cli_test_XXXXXX";
    dir_ = mkdtemp(dir_template);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }
  void Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name), std::ios::binary) << text;
  }
  // The names in the folder (or in its subfolder `folder`), sorted.
  std::vector<std::string> Files(const std::string& folder = "") const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder.empty() ? dir_ : Path(folder)))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  std::string dir_;
};

// One quad in the z = 0 plane, [-1, 1]^2, facing +Z (the default camera looks at it along -Z), with the
// given baseColorFactor and alpha mode; positions and uint16 indices in a base64 data: buffer.
inline std::string QuadGltf(const std::string& factor = "[1.0, 0.0, 0.0, 1.0]",
                            const std::string& alpha_mode = "OPAQUE") {
  const std::vector<float> positions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const std::vector<uint16_t> indices = {0, 1, 2, 0, 2, 3};
  std::vector<uint8_t> bin(positions.size() * sizeof(float) + indices.size() * sizeof(uint16_t));
  std::memcpy(bin.data(), positions.data(), positions.size() * sizeof(float));
  std::memcpy(bin.data() + positions.size() * sizeof(float), indices.data(),
              indices.size() * sizeof(uint16_t));
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],
"materials":[{"pbrMetallicRoughness":{"baseColorFactor":)" +
         factor + R"(},"alphaMode":")" + alpha_mode + R"("}],
"buffers":[{"byteLength":)" +
         std::to_string(bin.size()) + R"(,"uri":"data:application/octet-stream;base64,)" + Base64(bin) +
         R"("}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}]})";
}

}  // namespace xs::test
