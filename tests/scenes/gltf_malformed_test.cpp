// glTF loader, malformed files: every case an error of one line naming the file
// (tests/scenes/gltf_test_builder.h builds them).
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

// ---- Malformed files: one-line errors naming the file -----------------------------------------------------

TEST_F(GltfLoaderTest, MissingFile) { ExpectError((dir_ / "absent.gltf").string(), "no such file"); }

TEST_F(GltfLoaderTest, EmptyFile) { ExpectError(Write("empty.gltf", ""), "empty file"); }

TEST_F(GltfLoaderTest, NotJson) {
  ExpectError(Write("text.gltf", "this is not JSON at all"), "tinygltf");
  ExpectError(Write("array.gltf", "[1, 2, 3]"), "tinygltf");
  ExpectError(Write("cut.gltf", "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[{\"mesh\":"), "tinygltf");
}

TEST_F(GltfLoaderTest, TruncatedGlb) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  std::vector<uint8_t> glb =
      b.Glb(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}"));
  ASSERT_TRUE(LoadGltf(WriteBytes("whole.glb", glb)).has_value());
  std::vector<uint8_t> cut(glb.begin(), glb.begin() + static_cast<std::ptrdiff_t>(glb.size() - 8));
  ExpectError(WriteBytes("cut.glb", cut), "truncated .glb");
  std::vector<uint8_t> header_only(glb.begin(), glb.begin() + 10);
  ExpectError(WriteBytes("header.glb", header_only), "truncated .glb");
  std::vector<uint8_t> json_cut(glb.begin(), glb.begin() + 40);
  json_cut[8] = 40;  // a consistent total length, but the JSON chunk runs past it
  json_cut[9] = json_cut[10] = json_cut[11] = 0;
  ExpectError(WriteBytes("json_cut.glb", json_cut), "JSON chunk");
  std::vector<uint8_t> version = glb;
  version[4] = 1;
  ExpectError(WriteBytes("version.glb", version), "version 1");
}

TEST_F(GltfLoaderTest, MissingBufferFile) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const std::string path = Write(
      "nobin.gltf",
      b.Json(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}"), "missing.bin"));
  ExpectError(path, "missing.bin");
}

TEST_F(GltfLoaderTest, IndexOutOfRangeOfTheVertexCount) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int indices = b.Indices16({0, 1, 7});
  ExpectError(
      Write("index.gltf", b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                                "},\"indices\":" + std::to_string(indices) + "}"))),
      "index 7 (element 2) out of range of 3 vertices");
}

TEST_F(GltfLoaderTest, AccessorOutOfBufferBounds) {
  {
    GltfBuilder b;
    const int position =
        b.AddAccessor(b.AddView(kTriangle), kFloat, 4, "VEC3");  // 48 bytes from a 36-byte view
    ExpectError(
        Write("count.gltf",
              b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}"))),
        "4 elements need 48 bytes of bufferView 0, which has 36");
  }
  {
    GltfBuilder b;
    const int position = b.AddAccessor(b.AddView(kTriangle), kFloat, 3, "VEC3", ",\"byteOffset\":4");
    ExpectError(
        Write("offset.gltf",
              b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}"))),
        "need 40 bytes");
  }
  {
    GltfBuilder b;
    b.AddView(kTriangle);
    const int view =
        b.AddRawView("{\"buffer\":0,\"byteOffset\":24,\"byteLength\":36}");  // past the 36-byte buffer
    const int position = b.AddAccessor(view, kFloat, 3, "VEC3");
    ExpectError(
        Write("view.gltf",
              b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}"))),
        "exceeds buffer 0 of 36 bytes");
  }
  {
    GltfBuilder b;
    const int position = b.AddAccessor(b.AddView(kTriangle, 8), kFloat, 3, "VEC3");
    ExpectError(
        Write("stride.gltf",
              b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}"))),
        "byteStride 8 is smaller than the element");
  }
  {
    GltfBuilder b;
    const int position = b.Floats(kTriangle, "VEC3");
    ExpectError(
        Write("accessor.gltf",
              b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position + 5) + "}}"))),
        "accessor 5 out of range");
  }
}

TEST_F(GltfLoaderTest, NonFinitePositions) {
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    GltfBuilder b;
    std::vector<float> positions = kTriangle;
    positions[4] = bad;
    const int position = b.Floats(positions, "VEC3");
    ExpectError(
        Write("nan.gltf",
              b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}"))),
        "POSITION 1 is not finite");
  }
}

TEST_F(GltfLoaderTest, NodeCyclesAndSharedChildren) {
  GltfBuilder b;
  b.Floats(kTriangle, "VEC3");
  ExpectError(Write("cycle.gltf",
                    b.WithDataUri("\"nodes\":[{\"children\":[1]},{\"children\":[2]},{\"children\":[0]}],"
                                  "\"scenes\":[{\"nodes\":[0]}]")),
              "cycle");
  ExpectError(
      Write("self.gltf", b.WithDataUri("\"nodes\":[{\"children\":[0]}],\"scenes\":[{\"nodes\":[0]}]")),
      "node 0 is its own child");
  ExpectError(
      Write("two_parents.gltf",
            b.WithDataUri(
                "\"nodes\":[{\"children\":[2]},{\"children\":[2]},{}],\"scenes\":[{\"nodes\":[0,1]}]")),
      "node 2 has two parents (nodes 0 and 1)");
  ExpectError(Write("child_root.gltf",
                    b.WithDataUri("\"nodes\":[{\"children\":[1]},{}],\"scenes\":[{\"nodes\":[0,1]}]")),
              "lists node 1, a child of node 0, as a root");
  ExpectError(
      Write("bad_child.gltf", b.WithDataUri("\"nodes\":[{\"children\":[4]}],\"scenes\":[{\"nodes\":[0]}]")),
      "child 4 out of range");
}

TEST_F(GltfLoaderTest, MeshWithoutPosition) {
  GltfBuilder b;
  const int normal = b.Floats(kUpNormals3, "VEC3");
  ExpectError(Write("noposition.gltf",
                    b.WithDataUri(OneMesh("{\"attributes\":{\"NORMAL\":" + std::to_string(normal) + "}}"))),
              "mesh 0 primitive 0: no POSITION attribute");
}

TEST_F(GltfLoaderTest, HugeCountsAreRefusedBeforeAllocating) {
  for (const uint64_t count : {uint64_t{1} << 30, uint64_t{1} << 40}) {
    GltfBuilder b;
    b.Floats(kTriangle, "VEC3");
    const int position = b.AddAccessor(-1, kFloat, count, "VEC3");
    ExpectError(
        Write("huge.gltf",
              b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}"))),
        "exceed the scene limit of 67108864");
  }
  {  // a huge index count is refused the same way
    GltfBuilder b;
    const int position = b.Floats(kTriangle, "VEC3");
    const int indices =
        b.AddAccessor(b.AddView(std::vector<uint32_t>{0, 1, 2}), kUnsignedInt, uint64_t{1} << 29, "SCALAR");
    ExpectError(Write("huge_indices.gltf",
                      b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                            "},\"indices\":" + std::to_string(indices) + "}"))),
                "indices exceed the scene limit");
  }
}

TEST_F(GltfLoaderTest, DeeplyNestedJson) {
  std::string nested(100000, '[');
  nested += std::string(100000, ']');
  ExpectError(Write("deep.gltf", "{\"asset\":{\"version\":\"2.0\",\"extras\":" + nested + "}}"),
              "nested deeper");
}

TEST_F(GltfLoaderTest, UnsupportedRequiredExtension) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  ExpectError(Write("draco.gltf", b.WithDataUri(OneMesh(
                                      "{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}", "",
                                      "\"extensionsUsed\":[\"KHR_draco_mesh_compression\"],"
                                      "\"extensionsRequired\":[\"KHR_draco_mesh_compression\"]"))),
              "requires unsupported extension(s): KHR_draco_mesh_compression");
}

TEST_F(GltfLoaderTest, DanglingReferences) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const std::string attributes = "{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}";
  ExpectError(Write("material.gltf", b.WithDataUri(OneMesh(attributes + ",\"material\":3}"))),
              "material 3 out of range");
  ExpectError(Write("mesh.gltf", b.WithDataUri("\"nodes\":[{\"mesh\":2}],\"scenes\":[{\"nodes\":[0]}]")),
              "node 0: mesh 2 out of range");
  ExpectError(
      Write("texture.gltf",
            b.WithDataUri(OneMesh(attributes + ",\"material\":0}", "",
                                  "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":"
                                  "1}}}]"))),
      "texture 1 out of range");
  ExpectError(Write("scene.gltf", b.WithDataUri("\"nodes\":[{}],\"scenes\":[{\"nodes\":[0]}],\"scene\":2")),
              "scene 2 out of range");
}

TEST_F(GltfLoaderTest, SparseIndexOutOfRange) {
  GltfBuilder b;
  const int sparse_indices = b.AddView(std::vector<uint16_t>{3});
  const int sparse_values = b.AddView(std::vector<float>{5, 6, 7});
  const int position = b.AddAccessor(
      b.AddView(kTriangle), kFloat, 3, "VEC3",
      ",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" + std::to_string(sparse_indices) +
          ",\"componentType\":5123},\"values\":{\"bufferView\":" + std::to_string(sparse_values) + "}}");
  ExpectError(
      Write("sparse.gltf",
            b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}"))),
      "index 3 out of range of 3 elements");
}

TEST_F(GltfLoaderTest, IntegerAttributesMustBeNormalized) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int uv =
      b.AddAccessor(b.AddView(std::vector<uint8_t>{0, 0, 1, 0, 0, 1, 0, 0}), kUnsignedByte, 3, "VEC2");
  ExpectError(
      Write("uv.gltf", b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                             ",\"TEXCOORD_0\":" + std::to_string(uv) + "}}"))),
      "must be FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT");
}

}  // namespace
}  // namespace xs::scenes
