// glTF loader audit, the remaining malformed and degenerate inputs: non-finite texcoords and colours, a node
// listed twice as a child, malformed buffers, views, indices and sparse accessors, dangling camera and light
// references, numbers beyond float's range (tests/scenes/gltf_test_builder.h builds them). The features a
// common exporter writes are in gltf_exporter_audit_test.cpp.
#include "scenes/gltf_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "tests/scenes/gltf_test_builder.h"

namespace xs::scenes {
namespace {

using namespace gltf_test;  // NOLINT: the shared builder and fixture

TEST_F(GltfLoaderTest, NonFiniteTexcoordsAndColoursBecomeZeroWithAWarning) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int normal = b.Floats({0, 0, 1, nan, 0, 1, 0, 0, 1}, "VEC3");
  const int uv = b.Floats({0, 0, nan, 0, 0, inf}, "VEC2");
  const int color = b.Floats({1, 1, 1, 1, 1, -inf, 1, 1, 1, 1, 1, 1}, "VEC4");
  const Scene scene = Load(
      Write("nan_attributes.gltf",
            b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                  ",\"NORMAL\":" + std::to_string(normal) + ",\"TEXCOORD_0\":" +
                                  std::to_string(uv) + ",\"COLOR_0\":" + std::to_string(color) + "}}"))));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].texcoords0[1], glm::vec2(0, 0));
  EXPECT_EQ(scene.meshes[0].texcoords0[2], glm::vec2(0, 0));
  EXPECT_EQ(scene.meshes[0].colors[1], glm::vec4(1, 0, 1, 1));
  EXPECT_EQ(scene.meshes[0].normals[1], glm::vec3(0));  // a NaN normal becomes zero, as documented
  ASSERT_EQ(scene.warnings.size(), 2u) << AllWarnings(scene);
  EXPECT_EQ(scene.warnings[0], "mesh 0 primitive 0 TEXCOORD_0: 2 non-finite value(s) replaced by 0");
  EXPECT_EQ(scene.warnings[1], "mesh 0 primitive 0 COLOR_0: 1 non-finite value(s) replaced by 0");
}

TEST_F(GltfLoaderTest, NodeListedTwiceAsAChildOfOneParent) {
  GltfBuilder b;
  b.Floats(kTriangle, "VEC3");
  ExpectError(
      Write("twice.gltf", b.WithDataUri("\"nodes\":[{\"children\":[1,1]},{}],\"scenes\":[{\"nodes\":[0]}]")),
      "node 0 lists node 1 as a child twice");
  // A longer cycle below a root, and a cycle not reachable from the scene at all.
  ExpectError(Write("deep_cycle.gltf",
                    b.WithDataUri("\"nodes\":[{\"children\":[1]},{\"children\":[2]},{\"children\":[3]},"
                                  "{\"children\":[1]}],\"scenes\":[{\"nodes\":[0]}]")),
              "two parents");
  ExpectError(Write("island.gltf", b.WithDataUri("\"nodes\":[{},{\"children\":[2]},{\"children\":[1]}],"
                                                 "\"scenes\":[{\"nodes\":[0]}]")),
              "cycle");
  ExpectError(
      Write("negative.gltf", b.WithDataUri("\"nodes\":[{\"children\":[-1]}],\"scenes\":[{\"nodes\":[0]}]")),
      "child -1 out of range");
  ExpectError(Write("scene_node.gltf", b.WithDataUri("\"nodes\":[{}],\"scenes\":[{\"nodes\":[0,7]}]")),
              "scene 0: node 7 out of range");
  ExpectError(Write("scene_twice.gltf", b.WithDataUri("\"nodes\":[{}],\"scenes\":[{\"nodes\":[0,0]}]")),
              "lists node 0 twice");
}

TEST_F(GltfLoaderTest, MalformedBuffersAndViews) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const std::string mesh = OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}");
  // A .gltf buffer with no uri (only a .glb may have one), and one whose file is shorter than byteLength.
  ExpectError(Write("no_uri.gltf", b.Json(mesh, "")), "tinygltf");
  std::vector<uint8_t> short_bin(b.bin().begin(), b.bin().end() - 4);
  WriteBytes("short.bin", short_bin);
  ExpectError(Write("short.gltf", b.Json(mesh, "short.bin")), "short.bin");
  // A data: URI that is not base64.
  ExpectError(Write("base64.gltf", b.Json(mesh, "data:application/octet-stream;base64,@@@@")), "tinygltf");
  // A bufferView naming a buffer that does not exist.
  GltfBuilder c;
  c.AddView(kTriangle);
  const int view = c.AddRawView("{\"buffer\":3,\"byteLength\":36}");
  const int bad = c.AddAccessor(view, kFloat, 3, "VEC3");
  ExpectError(Write("buffer_index.gltf",
                    c.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(bad) + "}}"))),
              "buffer 3");
}

TEST_F(GltfLoaderTest, MalformedIndicesAndSparse) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int float_indices = b.Floats({0, 1, 2}, "SCALAR");
  const int vec_indices =
      b.AddAccessor(b.AddView(std::vector<uint16_t>{0, 1, 2, 0}), kUnsignedShort, 2, "VEC2");
  const std::string attributes = "{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}";
  ExpectError(
      Write("float_indices.gltf",
            b.WithDataUri(OneMesh(attributes + ",\"indices\":" + std::to_string(float_indices) + "}"))),
      "index componentType 5126");
  ExpectError(Write("vec_indices.gltf",
                    b.WithDataUri(OneMesh(attributes + ",\"indices\":" + std::to_string(vec_indices) + "}"))),
              "indices must be SCALAR");
  ExpectError(Write("dangling_indices.gltf", b.WithDataUri(OneMesh(attributes + ",\"indices\":99}"))),
              "tinygltf: primitive indices accessor out of bounds");
  // uint8 indices past the vertex count.
  const int byte_indices =
      b.AddAccessor(b.AddView(std::vector<uint8_t>{0, 1, 255}), kUnsignedByte, 3, "SCALAR");
  ExpectError(
      Write("byte_indices.gltf",
            b.WithDataUri(OneMesh(attributes + ",\"indices\":" + std::to_string(byte_indices) + "}"))),
      "index 255 (element 2) out of range of 3 vertices");
  // Sparse values running past their view.
  GltfBuilder s;
  const int sparse_indices = s.AddView(std::vector<uint8_t>{0, 1});
  const int sparse_values = s.AddView(std::vector<float>{5, 6, 7});  // 2 values need 24 bytes
  const int sparse_position = s.AddAccessor(
      s.AddView(kTriangle), kFloat, 3, "VEC3",
      ",\"sparse\":{\"count\":2,\"indices\":{\"bufferView\":" + std::to_string(sparse_indices) +
          ",\"componentType\":5121},\"values\":{\"bufferView\":" + std::to_string(sparse_values) + "}}");
  ExpectError(Write("sparse_values.gltf", s.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" +
                                                                std::to_string(sparse_position) + "}}"))),
              "2 values run past the end of bufferView");
  // A NaN position that only a sparse substitution brings in.
  GltfBuilder n;
  const int nan_indices = n.AddView(std::vector<uint8_t>{2});
  const int nan_values = n.AddView(std::vector<float>{0, std::numeric_limits<float>::quiet_NaN(), 0});
  const int nan_position = n.AddAccessor(
      n.AddView(kTriangle), kFloat, 3, "VEC3",
      ",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" + std::to_string(nan_indices) +
          ",\"componentType\":5121},\"values\":{\"bufferView\":" + std::to_string(nan_values) + "}}");
  ExpectError(
      Write("sparse_nan.gltf",
            n.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(nan_position) + "}}"))),
      "POSITION 2 is not finite");
}

TEST_F(GltfLoaderTest, DanglingCameraAndLightReferences) {
  GltfBuilder b;
  b.Floats(kTriangle, "VEC3");
  ExpectError(Write("camera.gltf", b.WithDataUri("\"nodes\":[{\"camera\":2}],\"scenes\":[{\"nodes\":[0]}]")),
              "node 0: camera 2 out of range");
  ExpectError(
      Write("light.gltf",
            b.WithDataUri("\"extensions\":{\"KHR_lights_punctual\":{\"lights\":[{\"type\":\"point\"}]}},"
                          "\"nodes\":[{\"extensions\":{\"KHR_lights_punctual\":{\"light\":1}}}],"
                          "\"scenes\":[{\"nodes\":[0]}]")),
      "light 1 out of range (1 lights)");
  ExpectError(Write("light_index.gltf",
                    b.WithDataUri("\"nodes\":[{\"extensions\":{\"KHR_lights_punctual\":{\"light\":\"x\"}}}],"
                                  "\"scenes\":[{\"nodes\":[0]}]")),
              "no light index");
}

// Numbers that are finite doubles but beyond float's range: converting them would be undefined behaviour.
TEST_F(GltfLoaderTest, NumbersBeyondFloatRange) {
  const core::ImageRgba8 pixel{1, 1, {1, 2, 3, 255}};
  ASSERT_TRUE(core::WriteImagePng8((dir_ / "p.png").string(), pixel).has_value());
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int uv = b.Floats({0, 0, 1, 0, 0, 1}, "VEC2");
  const std::string primitive = "{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                ",\"TEXCOORD_0\":" + std::to_string(uv) + "},\"material\":0}";
  const std::string more =
      "\"images\":[{\"uri\":\"p.png\"}],\"textures\":[{\"source\":0}],"
      "\"cameras\":[{\"type\":\"perspective\",\"perspective\":{\"yfov\":0.8,\"znear\":1e300}}],"
      "\"materials\":[{\"pbrMetallicRoughness\":{\"metallicFactor\":1e300,\"baseColorFactor\":[1,1,1,1e300],"
      "\"baseColorTexture\":{\"index\":0,\"extensions\":{\"KHR_texture_transform\":{\"texCoord\":1e300,"
      "\"rotation\":-1e300}}}}}]";
  const std::string nodes = "\"meshes\":[{\"primitives\":[" + primitive +
                            "]}],\"nodes\":[{\"mesh\":0},{\"camera\":0}],\"scenes\":[{\"nodes\":[0,1]}]," +
                            more;
  const Scene scene = Load(Write("big.gltf", b.WithDataUri(nodes)));
  const SceneMaterial& m = scene.materials[0];
  EXPECT_EQ(m.metallic_factor, 1.0f);
  EXPECT_EQ(m.base_color_factor, glm::vec4(1.0f));
  EXPECT_EQ(m.base_color_texture.texcoord, 0);  // the invalid override is ignored
  EXPECT_EQ(m.base_color_texture.transform.rotation_rad, 0.0f);
  EXPECT_TRUE(scene.cameras.empty());
  const std::string all = AllWarnings(scene);
  EXPECT_NE(all.find("metallicFactor is not a finite float"), std::string::npos) << all;
  EXPECT_NE(all.find("baseColorFactor is not 4 finite numbers"), std::string::npos) << all;
  EXPECT_NE(all.find("KHR_texture_transform texCoord is not valid"), std::string::npos) << all;
  EXPECT_NE(all.find("KHR_texture_transform rotation is not valid"), std::string::npos) << all;
  EXPECT_NE(all.find("camera 0 (node 1): invalid perspective parameters"), std::string::npos) << all;
  // A node scale a float cannot hold is an error, even without a mesh.
  ExpectError(
      Write("scale.gltf", b.WithDataUri("\"nodes\":[{\"scale\":[1e300,1,1]}],\"scenes\":[{\"nodes\":[0]}]")),
      "node 0: world transform exceeds float range");
  ExpectError(Write("product.gltf", b.WithDataUri("\"nodes\":[{\"scale\":[1e30,1,1],\"children\":[1]},"
                                                  "{\"scale\":[1e30,1,1]}],\"scenes\":[{\"nodes\":[0]}]")),
              "node 1: world transform exceeds float range");
}

}  // namespace
}  // namespace xs::scenes
