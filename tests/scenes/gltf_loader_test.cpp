// glTF loader, well-formed files: small files built here (tests/scenes/gltf_test_builder.h), checked
// numerically after flattening.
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

// ---- Well-formed files ------------------------------------------------------------------------------------

TEST_F(GltfLoaderTest, TriangleWithDataUri) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const std::string path =
      Write("triangle.gltf",
            b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}")));
  const Scene scene = Load(path);
  ASSERT_EQ(scene.meshes.size(), 1u);
  const MeshInstance& mesh = scene.meshes[0];
  ASSERT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
  // No NORMAL: flat normals of the counter-clockwise triangle in the XY plane.
  ASSERT_EQ(mesh.normals.size(), 3u);
  EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));
  EXPECT_TRUE(mesh.tangents.empty());
  EXPECT_TRUE(mesh.texcoords0.empty());
  ASSERT_EQ(mesh.colors.size(), 3u);
  EXPECT_EQ(mesh.colors[2], glm::vec4(1.0f));
  // The glTF default material, appended.
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(mesh.material, 0);
  EXPECT_EQ(scene.materials[0].name, "default");
  EXPECT_EQ(scene.materials[0].base_color_factor, glm::vec4(1.0f));
  EXPECT_EQ(scene.materials[0].metallic_factor, 1.0f);
  // No camera in the file: the default one, from +Z.
  EXPECT_TRUE(scene.cameras.empty());
  EXPECT_FALSE(scene.camera.from_file);
  EXPECT_FALSE(scene.bounds.empty);
  EXPECT_EQ(scene.bounds.max, glm::vec3(1, 1, 0));
  EXPECT_GT(scene.camera.position.z, 1.0f);
  EXPECT_EQ(scene.camera.forward, glm::vec3(0, 0, -1));
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings[0];
  EXPECT_EQ(scene.source, path);
}

TEST_F(GltfLoaderTest, IndexedQuadInANodeHierarchyWithExternalBuffer) {
  GltfBuilder b;
  const int position = b.Floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
  const int normal = b.Floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int indices = b.Indices16({0, 1, 2, 0, 2, 3});
  WriteBytes("quad.bin", b.bin());
  const std::string body =
      "\"meshes\":[{\"name\":\"quad\",\"primitives\":[{\"attributes\":{\"POSITION\":" +
      std::to_string(position) + ",\"NORMAL\":" + std::to_string(normal) +
      "},\"indices\":" + std::to_string(indices) +
      "}]}],"
      "\"nodes\":[{\"name\":\"parent\",\"translation\":[1,2,3],\"scale\":[2,2,2],\"children\":[1]},"
      "{\"name\":\"child\",\"rotation\":[0,0.70710678118654752,0,0.70710678118654752],\"mesh\":0},"
      "{\"matrix\":[1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1],\"mesh\":0}],"
      "\"scenes\":[{\"nodes\":[0,2]}],\"scene\":0";
  const Scene scene = Load(Write("quad.gltf", b.Json(body, "quad.bin")));
  ASSERT_EQ(scene.meshes.size(), 2u);
  const MeshInstance& rotated = scene.meshes[0];  // node 1 comes before node 2 in traversal order
  EXPECT_EQ(rotated.node, 1);
  EXPECT_EQ(rotated.name, "child/quad/primitive 0");
  EXPECT_EQ(rotated.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  // world = T(1,2,3) * S(2) * Ry(90 deg): (x, y, z) -> (1 + 2z, 2 + 2y, 3 - 2x).
  ExpectVec3Near(rotated.positions[0], {1, 2, 3});
  ExpectVec3Near(rotated.positions[1], {1, 2, 1});
  ExpectVec3Near(rotated.positions[2], {1, 4, 1});
  ExpectVec3Near(rotated.positions[3], {1, 4, 3});
  ExpectVec3Near(rotated.normals[0], {1, 0, 0});
  ExpectVec3Near(glm::vec3(rotated.world_from_local[3]), {1, 2, 3});
  const MeshInstance& moved = scene.meshes[1];
  EXPECT_EQ(moved.node, 2);
  EXPECT_EQ(moved.positions[2], glm::vec3(11, 1, 0));
  EXPECT_EQ(moved.normals[2], glm::vec3(0, 0, 1));
  EXPECT_EQ(scene.bounds.min, glm::vec3(1, 0, 0));
  EXPECT_EQ(scene.bounds.max, glm::vec3(11, 4, 3));
}

TEST_F(GltfLoaderTest, IndexComponentTypesAgree) {
  for (const int type : {kUnsignedByte, kUnsignedShort, kUnsignedInt}) {
    GltfBuilder b;
    const int position = b.Floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
    int view = 0;
    if (type == kUnsignedByte) view = b.AddView(std::vector<uint8_t>{0, 2, 3, 0, 1, 2});
    if (type == kUnsignedShort) view = b.AddView(std::vector<uint16_t>{0, 2, 3, 0, 1, 2});
    if (type == kUnsignedInt) view = b.AddView(std::vector<uint32_t>{0, 2, 3, 0, 1, 2});
    const int indices = b.AddAccessor(view, type, 6, "SCALAR");
    const Scene scene = Load(Write(
        "indices.gltf", b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                              "},\"indices\":" + std::to_string(indices) + "}"))));
    ASSERT_EQ(scene.meshes.size(), 1u);
    // Unwelded for flat normals: corner k takes the position of index k.
    ASSERT_EQ(scene.meshes[0].positions.size(), 6u);
    EXPECT_EQ(scene.meshes[0].positions[1], glm::vec3(1, 1, 0)) << type;
    EXPECT_EQ(scene.meshes[0].positions[4], glm::vec3(1, 0, 0)) << type;
  }
}

TEST_F(GltfLoaderTest, StripAndFanBecomeTriangleLists) {
  GltfBuilder b;
  const int position = b.Floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0}, "VEC3");
  const int normal = b.Floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int reversed =
      b.AddAccessor(b.AddView(std::vector<uint8_t>{4, 3, 2, 1, 0}), kUnsignedByte, 5, "SCALAR");
  const std::string attributes = "\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                 ",\"NORMAL\":" + std::to_string(normal) + "}";
  const std::string body = "\"meshes\":[{\"primitives\":[{" + attributes + ",\"mode\":5},{" + attributes +
                           ",\"mode\":6},{" + attributes +
                           ",\"mode\":5,\"indices\":" + std::to_string(reversed) +
                           "}]}],\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]";
  const Scene scene = Load(Write("strip_fan.gltf", b.WithDataUri(body)));
  ASSERT_EQ(scene.meshes.size(), 3u);
  // Strip: (v_i, v_{i+1+i%2}, v_{i+2-i%2}).
  EXPECT_EQ(scene.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
  // Fan: (v_{i+1}, v_{i+2}, v_0).
  EXPECT_EQ(scene.meshes[1].indices, (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
  // Indexed strip 4 3 2 1 0.
  EXPECT_EQ(scene.meshes[2].indices, (std::vector<uint32_t>{4, 3, 2, 3, 1, 2, 2, 1, 0}));
}

TEST_F(GltfLoaderTest, NormalizedIntegerColoursAndTexcoords) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int normal = b.Floats(kUpNormals3, "VEC3");
  const int color =
      b.AddAccessor(b.AddView(std::vector<uint8_t>{255, 0, 0, 255, 0, 128, 0, 255, 0, 0, 51, 0}),
                    kUnsignedByte, 3, "VEC4", ",\"normalized\":true");
  const int uv = b.AddAccessor(b.AddView(std::vector<uint16_t>{0, 0, 65535, 0, 0, 32768}), kUnsignedShort, 3,
                               "VEC2", ",\"normalized\":true");
  const int uv1 = b.Floats({0.25f, 0.5f, 1, 1, 0, 0}, "VEC2");
  const Scene scene = Load(Write(
      "colors.gltf", b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                           ",\"NORMAL\":" + std::to_string(normal) + ",\"COLOR_0\":" +
                                           std::to_string(color) + ",\"TEXCOORD_0\":" + std::to_string(uv) +
                                           ",\"TEXCOORD_1\":" + std::to_string(uv1) + "}}"))));
  ASSERT_EQ(scene.meshes.size(), 1u);
  const MeshInstance& mesh = scene.meshes[0];
  ASSERT_EQ(mesh.colors.size(), 3u);
  EXPECT_EQ(mesh.colors[0], glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(mesh.colors[1], glm::vec4(0, 128.0f / 255.0f, 0, 1));
  EXPECT_EQ(mesh.colors[2], glm::vec4(0, 0, 51.0f / 255.0f, 0));
  ASSERT_EQ(mesh.texcoords0.size(), 3u);
  EXPECT_EQ(mesh.texcoords0[1], glm::vec2(1, 0));
  EXPECT_EQ(mesh.texcoords0[2], glm::vec2(0, 32768.0f / 65535.0f));
  ASSERT_EQ(mesh.texcoords1.size(), 3u);
  EXPECT_EQ(mesh.texcoords1[0], glm::vec2(0.25f, 0.5f));
}

TEST_F(GltfLoaderTest, InterleavedAttributesWithByteStride) {
  // POSITION and NORMAL interleaved, 24-byte stride; COLOR_0 as VEC3 floats gets alpha 1.
  const std::vector<float> interleaved = {0, 0, 0, 0, 0, 1, 2, 0, 0, 0, 0, 1, 0, 2, 0, 0, 0, 1};
  GltfBuilder b;
  const int view = b.AddView(interleaved, 24);
  const int position = b.AddAccessor(view, kFloat, 3, "VEC3");
  const int normal = b.AddAccessor(view, kFloat, 3, "VEC3", ",\"byteOffset\":12");
  const int color = b.Floats({0.5f, 0.25f, 1, 0, 0, 0, 1, 1, 1}, "VEC3");
  const Scene scene = Load(
      Write("stride.gltf", b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                                 ",\"NORMAL\":" + std::to_string(normal) +
                                                 ",\"COLOR_0\":" + std::to_string(color) + "}}"))));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].positions[1], glm::vec3(2, 0, 0));
  EXPECT_EQ(scene.meshes[0].positions[2], glm::vec3(0, 2, 0));
  EXPECT_EQ(scene.meshes[0].normals[2], glm::vec3(0, 0, 1));
  EXPECT_EQ(scene.meshes[0].colors[0], glm::vec4(0.5f, 0.25f, 1, 1));
}

TEST_F(GltfLoaderTest, SparseAccessors) {
  GltfBuilder b;
  const int sparse_indices = b.AddView(std::vector<uint8_t>{1});
  const int sparse_values = b.AddView(std::vector<float>{5, 6, 7});
  const std::string sparse =
      ",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" + std::to_string(sparse_indices) +
      ",\"componentType\":5121},\"values\":{\"bufferView\":" + std::to_string(sparse_values) + "}}";
  const int position = b.AddAccessor(b.AddView(kTriangle), kFloat, 3, "VEC3", sparse);
  const int zero_normals =
      b.AddAccessor(-1, kFloat, 3, "VEC3",
                    ",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" + std::to_string(sparse_indices) +
                        ",\"componentType\":5121},\"values\":{\"bufferView\":" +
                        std::to_string(b.AddView(std::vector<float>{0, 0, 2})) + "}}");
  const Scene scene = Load(
      Write("sparse.gltf", b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                                 ",\"NORMAL\":" + std::to_string(zero_normals) + "}}"))));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].positions[0], glm::vec3(0, 0, 0));
  EXPECT_EQ(scene.meshes[0].positions[1], glm::vec3(5, 6, 7));
  EXPECT_EQ(scene.meshes[0].positions[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(scene.meshes[0].normals[0], glm::vec3(0, 0, 0));  // zeros, no bufferView
  EXPECT_EQ(scene.meshes[0].normals[1], glm::vec3(0, 0, 1));  // the sparse value, normalised
}

TEST_F(GltfLoaderTest, MirroringTransformKeepsFrontFacesCounterClockwise) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int normal = b.Floats(kUpNormals3, "VEC3");
  const int tangent = b.Floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
  const Scene scene = Load(
      Write("mirror.gltf", b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                                     ",\"NORMAL\":" + std::to_string(normal) +
                                                     ",\"TANGENT\":" + std::to_string(tangent) + "}}",
                                                 ",\"scale\":[-1,1,1]"))));
  ASSERT_EQ(scene.meshes.size(), 1u);
  const MeshInstance& mesh = scene.meshes[0];
  EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 2, 1}));
  EXPECT_EQ(mesh.positions[1], glm::vec3(-1, 0, 0));
  EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));
  const glm::vec3 geometric = glm::cross(mesh.positions[mesh.indices[1]] - mesh.positions[mesh.indices[0]],
                                         mesh.positions[mesh.indices[2]] - mesh.positions[mesh.indices[0]]);
  EXPECT_GT(glm::dot(geometric, mesh.normals[0]), 0.0f);
  ASSERT_EQ(mesh.tangents.size(), 3u);
  EXPECT_EQ(mesh.tangents[0], glm::vec4(-1, 0, 0, -1));  // mirrored tangent, flipped handedness
}

TEST_F(GltfLoaderTest, MaterialWithExternalPngTextureAndExtensions) {
  const core::ImageRgba8 checker{2, 2, {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128}};
  ASSERT_TRUE(core::WriteImagePng8((dir_ / "checker.png").string(), checker).has_value());
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int uv = b.Floats({0, 0, 1, 0, 0, 1}, "VEC2");
  const std::string primitive = "{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                ",\"TEXCOORD_0\":" + std::to_string(uv) +
                                ",\"TEXCOORD_1\":" + std::to_string(uv) + "},\"material\":0}";
  const std::string more =
      "\"extensionsUsed\":[\"KHR_texture_transform\",\"KHR_materials_emissive_strength\"],"
      "\"images\":[{\"uri\":\"checker.png\"}],"
      "\"samplers\":[{\"magFilter\":9728,\"minFilter\":9987,\"wrapS\":33071,\"wrapT\":33648}],"
      "\"textures\":[{\"source\":0,\"sampler\":0}],"
      "\"materials\":[{\"name\":\"painted\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,0.5,0.5,1],"
      "\"baseColorTexture\":{\"index\":0,\"extensions\":{\"KHR_texture_transform\":{\"offset\":[0.5,0.25],"
      "\"rotation\":1.5,\"scale\":[2,3],\"texCoord\":1}}},\"metallicFactor\":0.25,\"roughnessFactor\":0.75},"
      "\"normalTexture\":{\"index\":0,\"scale\":0.5},\"occlusionTexture\":{\"index\":0,\"strength\":0.8},"
      "\"emissiveFactor\":[1,0.5,0],\"emissiveTexture\":{\"index\":0},"
      "\"extensions\":{\"KHR_materials_emissive_strength\":{\"emissiveStrength\":4}},"
      "\"alphaMode\":\"MASK\",\"alphaCutoff\":0.25,\"doubleSided\":true}]";
  const Scene scene = Load(Write("textured.gltf", b.WithDataUri(OneMesh(primitive, "", more))));
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings[0];
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].name, "checker.png");
  EXPECT_EQ(scene.images[0].pixels.width, 2);
  EXPECT_EQ(scene.images[0].pixels.pixels, checker.pixels);
  ASSERT_EQ(scene.samplers.size(), 1u);
  EXPECT_EQ(scene.samplers[0].mag_filter, GltfFilter::kNearest);
  EXPECT_EQ(scene.samplers[0].min_filter, GltfFilter::kLinearMipmapLinear);
  EXPECT_EQ(scene.samplers[0].wrap_s, GltfWrap::kClampToEdge);
  EXPECT_EQ(scene.samplers[0].wrap_t, GltfWrap::kMirroredRepeat);
  ASSERT_EQ(scene.materials.size(), 1u);
  const SceneMaterial& m = scene.materials[0];
  EXPECT_EQ(m.name, "painted");
  EXPECT_EQ(m.base_color_factor, glm::vec4(0.5f, 0.5f, 0.5f, 1));
  EXPECT_EQ(m.base_color_texture.image, 0);
  EXPECT_EQ(m.base_color_texture.sampler, 0);
  EXPECT_EQ(m.base_color_texture.texcoord, 1);  // overridden by KHR_texture_transform
  EXPECT_EQ(m.base_color_texture.transform.offset, glm::vec2(0.5f, 0.25f));
  EXPECT_EQ(m.base_color_texture.transform.rotation_rad, 1.5f);
  EXPECT_EQ(m.base_color_texture.transform.scale, glm::vec2(2, 3));
  EXPECT_EQ(m.metallic_factor, 0.25f);
  EXPECT_EQ(m.roughness_factor, 0.75f);
  EXPECT_FALSE(m.metallic_roughness_texture.present());
  EXPECT_EQ(m.normal_texture.scale, 0.5f);
  EXPECT_EQ(m.occlusion_texture.scale, 0.8f);
  EXPECT_EQ(m.emissive_factor, glm::vec3(1, 0.5f, 0));
  EXPECT_TRUE(m.emissive_texture.present());
  EXPECT_EQ(m.emissive_strength, 4.0f);
  EXPECT_EQ(m.alpha_mode, AlphaMode::kMask);
  EXPECT_EQ(m.alpha_cutoff, 0.25f);
  EXPECT_TRUE(m.double_sided);
  EXPECT_EQ(scene.meshes[0].material, 0);
}

TEST_F(GltfLoaderTest, MissingImageIsAWarningAndNoTexture) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const std::string more =
      "\"images\":[{\"uri\":\"absent.png\"}],\"textures\":[{\"source\":0}],"
      "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}]";
  const Scene scene = Load(Write(
      "noimage.gltf",
      b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "},\"material\":0}",
                            "", more))));
  EXPECT_FALSE(scene.materials[0].base_color_texture.present());
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].pixels.width, 0);
  ASSERT_EQ(scene.warnings.size(), 1u) << AllWarnings(scene);  // not also tinygltf's two lines
  EXPECT_EQ(scene.warnings[0],
            "image 0 ('absent.png') not decoded (not found or unreadable); textures using it are ignored");
}

TEST_F(GltfLoaderTest, GlbWithEmbeddedPng) {
  const core::ImageRgba8 pixel{2, 2, {10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255, 100, 110, 120, 255}};
  const std::string png_path = (dir_ / "embedded.png").string();
  ASSERT_TRUE(core::WriteImagePng8(png_path, pixel).has_value());
  std::ifstream png_file(png_path, std::ios::binary);
  const std::vector<uint8_t> png((std::istreambuf_iterator<char>(png_file)),
                                 std::istreambuf_iterator<char>());
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int image_view = b.AddView(png);
  const std::string more = "\"images\":[{\"name\":\"embedded\",\"bufferView\":" + std::to_string(image_view) +
                           ",\"mimeType\":\"image/png\"}],\"textures\":[{\"source\":0}],"
                           "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}]";
  const std::vector<uint8_t> glb = b.Glb(
      OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "},\"material\":0}", "", more));
  const Scene scene = Load(WriteBytes("scene.glb", glb));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].positions[1], glm::vec3(1, 0, 0));
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].name, "embedded");
  EXPECT_EQ(scene.images[0].pixels.pixels, pixel.pixels);
  EXPECT_EQ(scene.materials[0].base_color_texture.image, 0);
}

TEST_F(GltfLoaderTest, CamerasAndPunctualLights) {
  const std::string body =
      "\"extensionsUsed\":[\"KHR_lights_punctual\"],"
      "\"extensions\":{\"KHR_lights_punctual\":{\"lights\":["
      "{\"type\":\"spot\",\"color\":[1,0.5,0.25],\"intensity\":100,\"range\":10,"
      "\"spot\":{\"innerConeAngle\":0.1,\"outerConeAngle\":0.5}},"
      "{\"type\":\"directional\",\"intensity\":3}]}},"
      "\"cameras\":[{\"type\":\"perspective\",\"perspective\":{\"yfov\":0.8,\"znear\":0.01,\"zfar\":100,"
      "\"aspectRatio\":1.5}},{\"type\":\"orthographic\",\"orthographic\":{\"xmag\":2,\"ymag\":1,\"znear\":0,"
      "\"zfar\":50}}],"
      "\"nodes\":[{\"camera\":0,\"translation\":[0,1,5]},"
      "{\"rotation\":[-0.70710678118654752,0,0,0.70710678118654752],\"translation\":[0,4,0],"
      "\"extensions\":{\"KHR_lights_punctual\":{\"light\":0}}},"
      "{\"extensions\":{\"KHR_lights_punctual\":{\"light\":1}},\"children\":[3]},{\"camera\":1}],"
      "\"scenes\":[{\"nodes\":[0,1,2]}]";
  GltfBuilder b;
  b.Floats(kTriangle, "VEC3");
  const Scene scene = Load(Write("lights.gltf", b.WithDataUri(body)));
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings[0];
  ASSERT_EQ(scene.cameras.size(), 2u);
  EXPECT_TRUE(scene.camera.from_file);
  EXPECT_EQ(scene.camera.projection, CameraProjection::kPerspective);
  EXPECT_EQ(scene.camera.yfov_rad, 0.8f);
  EXPECT_EQ(scene.camera.aspect_ratio, 1.5f);
  EXPECT_EQ(scene.camera.znear_m, 0.01f);
  EXPECT_EQ(scene.camera.zfar_m, 100.0f);
  EXPECT_EQ(scene.camera.position, glm::vec3(0, 1, 5));
  EXPECT_EQ(scene.camera.forward, glm::vec3(0, 0, -1));
  EXPECT_EQ(scene.cameras[1].projection, CameraProjection::kOrthographic);
  EXPECT_EQ(scene.cameras[1].xmag, 2.0f);
  ASSERT_EQ(scene.lights.size(), 2u);
  const SceneLight& spot = scene.lights[0];
  EXPECT_EQ(spot.type, LightType::kSpot);
  EXPECT_EQ(spot.color, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(spot.intensity, 100.0f);
  EXPECT_EQ(spot.range_m, 10.0f);
  EXPECT_EQ(spot.inner_cone_rad, 0.1f);
  EXPECT_EQ(spot.outer_cone_rad, 0.5f);
  EXPECT_EQ(spot.position, glm::vec3(0, 4, 0));
  ExpectVec3Near(spot.direction, {0, -1, 0});  // -90 degrees about X turns -Z down
  EXPECT_EQ(scene.lights[1].type, LightType::kDirectional);
  EXPECT_EQ(scene.lights[1].range_m, 0.0f);
  EXPECT_EQ(scene.lights[1].outer_cone_rad, 0.78539816f);
}

TEST_F(GltfLoaderTest, PointsAndLinesAreSkippedWithAWarning) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const std::string attributes = "\"attributes\":{\"POSITION\":" + std::to_string(position) + "}";
  const std::string body = "\"meshes\":[{\"primitives\":[{" + attributes + ",\"mode\":0},{" + attributes +
                           ",\"mode\":1},{" + attributes +
                           "}]}],\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]";
  const Scene scene = Load(Write("points.gltf", b.WithDataUri(body)));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].primitive, 2);
  ASSERT_EQ(scene.warnings.size(), 2u);
  EXPECT_EQ(scene.warnings[0], "mesh 0 primitive 0: mode POINTS is not triangles, skipped");
  EXPECT_EQ(scene.warnings[1], "mesh 0 primitive 1: mode LINES is not triangles, skipped");
}

TEST_F(GltfLoaderTest, UnsupportedUsedExtensionsAreOneWarningLine) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const Scene scene = Load(Write(
      "used.gltf", b.WithDataUri(OneMesh(
                       "{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}", "",
                       "\"extensionsUsed\":[\"KHR_texture_transform\",\"EXT_foo\",\"KHR_materials_sheen\"],"
                       "\"extensionsRequired\":[\"KHR_texture_transform\"]"))));
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_EQ(scene.warnings[0], "unsupported extensions ignored: EXT_foo, KHR_materials_sheen");
}

TEST_F(GltfLoaderTest, DefaultCameraFramesTheBounds) {
  SceneBounds bounds;
  bounds.empty = false;
  bounds.min = glm::vec3(-1, -1, -1);
  bounds.max = glm::vec3(3, 1, 1);
  const SceneCamera camera = DefaultCamera(bounds);
  const double radius = std::sqrt(16.0 + 4.0 + 4.0) / 2.0;
  const double distance = radius / std::sin(0.78539816339744831 / 2.0);
  EXPECT_FALSE(camera.from_file);
  EXPECT_EQ(camera.projection, CameraProjection::kPerspective);
  EXPECT_FLOAT_EQ(camera.yfov_rad, 0.78539816f);
  EXPECT_EQ(camera.aspect_ratio, 0.0f);
  ExpectVec3Near(camera.position, {1, 0, static_cast<float>(distance)});
  EXPECT_EQ(camera.forward, glm::vec3(0, 0, -1));
  EXPECT_EQ(camera.up, glm::vec3(0, 1, 0));
  EXPECT_NEAR(camera.znear_m, (distance - radius) / 2.0, 1e-5);
  EXPECT_NEAR(camera.zfar_m, (distance + radius) * 2.0, 1e-4);
  const SceneCamera empty = DefaultCamera(SceneBounds{});
  EXPECT_GT(empty.position.z, 1.0f);
  EXPECT_GT(empty.znear_m, 0.0f);
}

TEST_F(GltfLoaderTest, UvTransformMatchesTheExtensionReadme) {
  TextureTransform transform;
  transform.offset = glm::vec2(0.5f, 0.25f);
  transform.rotation_rad = 1.5707963f;
  transform.scale = glm::vec2(2, 1);
  const glm::vec3 uv = UvTransformMatrix(transform) * glm::vec3(1, 0, 1);
  // S: (2, 0); R (mat3(cos, sin, 0, -sin, cos, 0, ...)): (0, 2); T: (0.5, 2.25).
  EXPECT_NEAR(uv.x, 0.5f, 1e-6f);
  EXPECT_NEAR(uv.y, 2.25f, 1e-6f);
  EXPECT_EQ(UvTransformMatrix(TextureTransform{}), glm::mat3(1.0f));
}

}  // namespace
}  // namespace xs::scenes
