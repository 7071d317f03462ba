// glTF loader audit: every feature a common exporter writes (all texture slots, alpha modes, Blender's
// extensions, quantization, spot cones, a Blender-style .glb end to end). The remaining malformed cases are
// in gltf_audit_malformed_test.cpp.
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

// ---- Audit: every feature a common exporter writes
// ---------------------------------------------------------

TEST_F(GltfLoaderTest, AllFiveTextureSlotsWithSamplersTexcoordsAndTransforms) {
  const core::ImageRgba8 red{1, 1, {255, 0, 0, 255}};
  const core::ImageRgba8 green{1, 1, {0, 255, 0, 255}};
  ASSERT_TRUE(
      core::WriteImagePng8((dir_ / "base color.png").string(), red).has_value());  // a space, as Blender
  ASSERT_TRUE(core::WriteImagePng8((dir_ / "inline.png").string(), green).has_value());
  const std::string inline_png = "data:image/png;base64," + Base64(ReadBytes((dir_ / "inline.png").string()));
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int normal = b.Floats(kUpNormals3, "VEC3");
  const int uv0 = b.Floats({0, 0, 1, 0, 0, 1}, "VEC2");
  const int uv1 = b.Floats({0.5f, 0.5f, 1, 0.5f, 0.5f, 1}, "VEC2");
  const std::string primitive = "{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                ",\"NORMAL\":" + std::to_string(normal) +
                                ",\"TEXCOORD_0\":" + std::to_string(uv0) +
                                ",\"TEXCOORD_1\":" + std::to_string(uv1) + "},\"material\":0}";
  const std::string more =
      "\"extensionsUsed\":[\"KHR_texture_transform\"],"
      "\"images\":[{\"uri\":\"base%20color.png\"},{\"name\":\"inline\",\"uri\":\"" +
      inline_png +
      "\"}],"
      "\"samplers\":[{\"magFilter\":9729,\"minFilter\":9985,\"wrapS\":10497,\"wrapT\":33071},{}],"
      "\"textures\":[{\"source\":0,\"sampler\":0},{\"source\":1,\"sampler\":1},{\"source\":1},"
      "{\"source\":0,\"sampler\":1},{\"source\":1,\"sampler\":0}],"
      "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0},"
      "\"metallicRoughnessTexture\":{\"index\":1,\"texCoord\":1},\"metallicFactor\":0,\"roughnessFactor\":0."
      "5},"
      "\"normalTexture\":{\"index\":2,\"scale\":0.5,\"extensions\":{\"KHR_texture_transform\":"
      "{\"rotation\":0.25}}},"
      "\"occlusionTexture\":{\"index\":3,\"texCoord\":1,\"strength\":0.3},"
      "\"emissiveTexture\":{\"index\":4,\"extensions\":{\"KHR_texture_transform\":{\"scale\":[4,4],"
      "\"offset\":[0.1,0.2]}}},\"emissiveFactor\":[1,1,1]}]";
  const Scene scene = Load(Write("slots.gltf", b.WithDataUri(OneMesh(primitive, "", more))));
  EXPECT_TRUE(scene.warnings.empty()) << AllWarnings(scene);
  ASSERT_EQ(scene.images.size(), 2u);
  EXPECT_EQ(scene.images[0].name, "base%20color.png");
  EXPECT_EQ(scene.images[0].pixels.pixels, red.pixels);
  EXPECT_EQ(scene.images[1].name, "inline");
  EXPECT_EQ(scene.images[1].pixels.pixels, green.pixels);
  ASSERT_EQ(scene.samplers.size(), 2u);
  EXPECT_EQ(scene.samplers[0].mag_filter, GltfFilter::kLinear);
  EXPECT_EQ(scene.samplers[0].min_filter, GltfFilter::kLinearMipmapNearest);
  EXPECT_EQ(scene.samplers[0].wrap_s, GltfWrap::kRepeat);
  EXPECT_EQ(scene.samplers[0].wrap_t, GltfWrap::kClampToEdge);
  EXPECT_EQ(scene.samplers[1].mag_filter, GltfFilter::kUnset);  // {}: the glTF defaults
  EXPECT_EQ(scene.samplers[1].min_filter, GltfFilter::kUnset);
  EXPECT_EQ(scene.samplers[1].wrap_s, GltfWrap::kRepeat);
  ASSERT_EQ(scene.materials.size(), 1u);
  const SceneMaterial& m = scene.materials[0];
  EXPECT_EQ(m.base_color_texture.image, 0);
  EXPECT_EQ(m.base_color_texture.sampler, 0);
  EXPECT_EQ(m.base_color_texture.texcoord, 0);
  EXPECT_EQ(m.metallic_roughness_texture.image, 1);
  EXPECT_EQ(m.metallic_roughness_texture.sampler, 1);
  EXPECT_EQ(m.metallic_roughness_texture.texcoord, 1);  // a light-map style second UV set
  EXPECT_EQ(m.metallic_factor, 0.0f);
  EXPECT_EQ(m.roughness_factor, 0.5f);
  EXPECT_EQ(m.normal_texture.image, 1);
  EXPECT_EQ(m.normal_texture.sampler, -1);  // no sampler: glTF defaults
  EXPECT_EQ(m.normal_texture.scale, 0.5f);
  EXPECT_EQ(m.normal_texture.transform.rotation_rad, 0.25f);
  EXPECT_EQ(m.normal_texture.transform.scale, glm::vec2(1, 1));
  EXPECT_EQ(m.occlusion_texture.image, 0);
  EXPECT_EQ(m.occlusion_texture.texcoord, 1);
  EXPECT_EQ(m.occlusion_texture.scale, 0.3f);
  EXPECT_EQ(m.emissive_texture.image, 1);
  EXPECT_EQ(m.emissive_texture.sampler, 0);
  EXPECT_EQ(m.emissive_texture.transform.scale, glm::vec2(4, 4));
  EXPECT_EQ(m.emissive_texture.transform.offset, glm::vec2(0.1f, 0.2f));
  EXPECT_EQ(m.emissive_factor, glm::vec3(1, 1, 1));
  EXPECT_EQ(m.emissive_strength, 1.0f);  // no KHR_materials_emissive_strength
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_EQ(scene.meshes[0].texcoords1.size(), 3u);
  EXPECT_EQ(scene.meshes[0].texcoords1[2], glm::vec2(0.5f, 1));
}

TEST_F(GltfLoaderTest, AlphaModes) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  std::string primitives;
  for (int i = 0; i < 5; ++i) {
    primitives += std::string(i ? "," : "") + "{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                  "},\"material\":" + std::to_string(i) + "}";
  }
  const std::string body =
      "\"meshes\":[{\"primitives\":[" + primitives +
      "]}],\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}],"
      "\"materials\":[{},{\"alphaMode\":\"OPAQUE\",\"alphaCutoff\":0.9},{\"alphaMode\":\"MASK\"},"
      "{\"alphaMode\":\"BLEND\",\"doubleSided\":true},{\"alphaMode\":\"ADDITIVE\"}]";
  const Scene scene = Load(Write("alpha.gltf", b.WithDataUri(body)));
  ASSERT_EQ(scene.materials.size(), 5u);
  EXPECT_EQ(scene.materials[0].alpha_mode, AlphaMode::kOpaque);
  EXPECT_EQ(scene.materials[0].alpha_cutoff, 0.5f);
  EXPECT_FALSE(scene.materials[0].double_sided);
  EXPECT_EQ(scene.materials[1].alpha_mode, AlphaMode::kOpaque);
  EXPECT_EQ(scene.materials[2].alpha_mode, AlphaMode::kMask);
  EXPECT_EQ(scene.materials[2].alpha_cutoff, 0.5f);  // the spec's default cutoff
  EXPECT_EQ(scene.materials[3].alpha_mode, AlphaMode::kBlend);
  EXPECT_TRUE(scene.materials[3].double_sided);
  EXPECT_EQ(scene.materials[4].alpha_mode, AlphaMode::kOpaque);
  ASSERT_EQ(scene.meshes.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(scene.meshes[static_cast<std::size_t>(i)].material, i);
  ASSERT_EQ(scene.warnings.size(), 1u) << AllWarnings(scene);
  EXPECT_EQ(scene.warnings[0], "material 4: unknown alphaMode 'ADDITIVE', using OPAQUE");
}

// What Blender 3.x/4.x writes for a Principled BSDF with specular, IOR and transmission, a WebP texture with
// a PNG fallback and a Basis Universal texture without one: material extensions used but not required.
TEST_F(GltfLoaderTest, BlenderStyleExtensionsAndExtensionOnlyTextureSources) {
  const core::ImageRgba8 grey{1, 1, {128, 128, 128, 255}};
  ASSERT_TRUE(core::WriteImagePng8((dir_ / "fallback.png").string(), grey).has_value());
  Write("albedo.webp", "RIFF\x10\0\0\0WEBPVP8 not really");
  Write("rough.ktx2", "\xABKTX 20\xBB\r\n\x1A\n not really");
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int uv = b.Floats({0, 0, 1, 0, 0, 1}, "VEC2");
  const std::string primitive = "{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                ",\"TEXCOORD_0\":" + std::to_string(uv) + "},\"material\":0}";
  const std::string more =
      "\"extensionsUsed\":[\"KHR_materials_specular\",\"KHR_materials_ior\",\"KHR_materials_transmission\","
      "\"KHR_materials_emissive_strength\",\"KHR_texture_transform\",\"EXT_texture_webp\","
      "\"KHR_texture_basisu\"],"
      "\"images\":[{\"uri\":\"fallback.png\"},{\"uri\":\"albedo.webp\",\"mimeType\":\"image/webp\"},"
      "{\"uri\":\"rough.ktx2\",\"mimeType\":\"image/ktx2\"}],"
      "\"textures\":[{\"source\":0,\"extensions\":{\"EXT_texture_webp\":{\"source\":1}}},"
      "{\"extensions\":{\"KHR_texture_basisu\":{\"source\":2}}}],"
      "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0},"
      "\"metallicRoughnessTexture\":{\"index\":1}},\"occlusionTexture\":{\"index\":1},"
      "\"emissiveFactor\":[1,1,1],"
      "\"extensions\":{\"KHR_materials_specular\":{\"specularFactor\":0.5},"
      "\"KHR_materials_ior\":{\"ior\":1.45},\"KHR_materials_transmission\":{\"transmissionFactor\":0.2},"
      "\"KHR_materials_emissive_strength\":{\"emissiveStrength\":7},"
      "\"KHR_materials_clearcoat\":{\"clearcoatFactor\":1}}}]";  // clearcoat: on the object, undeclared
  const Scene scene = Load(Write("blender.gltf", b.WithDataUri(OneMesh(primitive, "", more))));
  // One line for every unsupported extension, declared or not.
  EXPECT_EQ(CountPrefixed(scene.warnings, "unsupported extensions ignored: "), 1) << AllWarnings(scene);
  EXPECT_EQ(CountPrefixed(scene.warnings,
                          "unsupported extensions ignored: EXT_texture_webp, KHR_materials_clearcoat, "
                          "KHR_materials_ior, KHR_materials_specular, KHR_materials_transmission, "
                          "KHR_texture_basisu"),
            1)
      << AllWarnings(scene);
  // The WebP texture falls back to its PNG source; the Basis texture has none, warned once for two uses.
  const SceneMaterial& m = scene.materials[0];
  EXPECT_EQ(m.base_color_texture.image, 0);
  EXPECT_EQ(scene.images[0].pixels.pixels, grey.pixels);
  EXPECT_FALSE(m.metallic_roughness_texture.present());
  EXPECT_FALSE(m.occlusion_texture.present());
  EXPECT_EQ(
      CountPrefixed(scene.warnings,
                    "texture 1 has no PNG or JPEG source (only KHR_texture_basisu), ignored wherever used"),
      1)
      << AllWarnings(scene);
  EXPECT_EQ(m.emissive_strength, 7.0f);
  // The WebP and KTX2 images themselves cannot be decoded: kept empty, one warning each.
  EXPECT_EQ(scene.images[1].pixels.width, 0);
  EXPECT_EQ(scene.images[2].pixels.width, 0);
  EXPECT_EQ(CountPrefixed(scene.warnings, "image 1 ('albedo.webp') not decoded"), 1) << AllWarnings(scene);
  EXPECT_EQ(CountPrefixed(scene.warnings, "image 2 ('rough.ktx2') not decoded"), 1) << AllWarnings(scene);
  EXPECT_EQ(scene.warnings.size(), 4u) << AllWarnings(scene);

  // The same Basis texture as a required extension is an error.
  const std::string required = more + ",\"extensionsRequired\":[\"KHR_texture_basisu\"]";
  ExpectError(Write("basisu.gltf", b.WithDataUri(OneMesh(primitive, "", required))),
              "requires unsupported extension(s): KHR_texture_basisu");
}

TEST_F(GltfLoaderTest, UrisArePercentDecodedAndRelativeToTheFileOnly) {
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const std::string mesh = OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}");
  WriteBytes("my data.bin", b.bin());
  WriteBytes("a+b.bin", b.bin());
  EXPECT_EQ(Load(Write("percent.gltf", b.Json(mesh, "my%20data.bin"))).meshes.size(), 1u);
  EXPECT_EQ(Load(Write("plus.gltf", b.Json(mesh, "a+b.bin"))).meshes.size(), 1u);  // '+' is a plus
  EXPECT_EQ(Load(Write("encoded_plus.gltf", b.Json(mesh, "a%2Bb.bin"))).meshes.size(), 1u);
  // Not in the glTF file's folder but in the working directory: not found.
  fs::create_directories(dir_ / "sub");
  WriteBytes("cwd_only.bin", b.bin());
  const std::string path = Write("sub/cwd.gltf", b.Json(mesh, "cwd_only.bin"));
  const fs::path previous = fs::current_path();
  fs::current_path(dir_);
  core::Expected<Scene> scene = LoadGltf(path);
  fs::current_path(previous);
  ASSERT_FALSE(scene.has_value());
  EXPECT_NE(scene.error().message.find("cwd_only.bin"), std::string::npos) << scene.error().message;
  // A bad escape names no file and does not crash.
  // (tinygltf 2.7 decodes "%zz" as a NUL, which the message shows escaped.)
  ExpectError(Write("escape.gltf", b.Json(mesh, "bad%zzname.bin")), "File not found : bad\\x00name.bin");
}

TEST_F(GltfLoaderTest, NormalizedByteTexcoordsShortColoursInterleaved) {
  // One interleaved view, as some exporters write it: UNSIGNED_BYTE normalized VEC2 texcoords at offset 0,
  // UNSIGNED_SHORT normalized VEC4 colours at offset 4, stride 12.
  std::vector<uint8_t> interleaved;
  const auto put16 = [&](uint16_t v) {
    interleaved.push_back(static_cast<uint8_t>(v & 0xFF));
    interleaved.push_back(static_cast<uint8_t>(v >> 8));
  };
  const uint8_t uvs[3][2] = {{0, 0}, {255, 0}, {0, 51}};
  const uint16_t colors[3][4] = {{65535, 0, 0, 65535}, {0, 32768, 0, 65535}, {0, 0, 13107, 0}};
  for (int v = 0; v < 3; ++v) {
    interleaved.push_back(uvs[v][0]);
    interleaved.push_back(uvs[v][1]);
    interleaved.push_back(0);
    interleaved.push_back(0);
    for (uint16_t c : colors[v]) put16(c);
  }
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int view = b.AddView(interleaved, 12);
  const int uv = b.AddAccessor(view, kUnsignedByte, 3, "VEC2", ",\"normalized\":true");
  const int color = b.AddAccessor(view, kUnsignedShort, 3, "VEC4", ",\"normalized\":true,\"byteOffset\":4");
  const int rgb = b.AddAccessor(b.AddView(std::vector<uint8_t>{255, 255, 255, 0, 0, 0, 10, 20, 30}),
                                kUnsignedByte, 3, "VEC3", ",\"normalized\":true");
  const int indices = b.AddAccessor(b.AddView(std::vector<uint8_t>{0, 1, 2}), kUnsignedByte, 3, "SCALAR");
  const std::string attributes = "{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                 ",\"NORMAL\":" + std::to_string(b.Floats(kUpNormals3, "VEC3"));
  const std::string body =
      "\"meshes\":[{\"primitives\":[" + attributes + ",\"TEXCOORD_0\":" + std::to_string(uv) +
      ",\"TEXCOORD_1\":" + std::to_string(uv) + ",\"COLOR_0\":" + std::to_string(color) +
      "},\"indices\":" + std::to_string(indices) + "}," + attributes + ",\"COLOR_0\":" + std::to_string(rgb) +
      "}}]}],\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]";
  const Scene scene = Load(Write("normalized.gltf", b.WithDataUri(body)));
  ASSERT_EQ(scene.meshes.size(), 2u);
  const MeshInstance& mesh = scene.meshes[0];
  EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
  ASSERT_EQ(mesh.texcoords0.size(), 3u);
  EXPECT_EQ(mesh.texcoords0[1], glm::vec2(1, 0));
  EXPECT_EQ(mesh.texcoords0[2], glm::vec2(0, 0.2f));
  EXPECT_EQ(mesh.texcoords1, mesh.texcoords0);
  EXPECT_EQ(mesh.colors[0], glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(mesh.colors[1], glm::vec4(0, 32768.0f / 65535.0f, 0, 1));
  EXPECT_EQ(mesh.colors[2], glm::vec4(0, 0, 0.2f, 0));
  const MeshInstance& flat = scene.meshes[1];
  EXPECT_EQ(flat.colors[0], glm::vec4(1, 1, 1, 1));  // VEC3: alpha 1
  EXPECT_EQ(flat.colors[2], glm::vec4(10.0f / 255.0f, 20.0f / 255.0f, 30.0f / 255.0f, 1));
  EXPECT_TRUE(scene.warnings.empty()) << AllWarnings(scene);
}

// gltfpack / glTF-Transform output: KHR_mesh_quantization (required), integer positions dequantized by the
// node's transform, normalized BYTE normals, integer texcoords.
TEST_F(GltfLoaderTest, MeshQuantization) {
  GltfBuilder b;
  // SHORT VEC3 positions padded to a 4-byte stride of 8, as the extension requires.
  const std::vector<int16_t> positions = {0, 0, 0, 0, 1000, 0, 0, 0, 0, -2000, 0, 0};
  const int position = b.AddAccessor(b.AddView(positions, 8), 5122, 3, "VEC3");
  const std::vector<int8_t> normals = {0, 0, 127, 0, -128, 0, 0, 0, 0, 127, 127, 0};
  const int normal = b.AddAccessor(b.AddView(normals, 4), 5120, 3, "VEC3", ",\"normalized\":true");
  const int uv = b.AddAccessor(b.AddView(std::vector<uint16_t>{0, 0, 2, 0, 0, 4}), kUnsignedShort, 3, "VEC2");
  const std::string primitive = "{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                ",\"NORMAL\":" + std::to_string(normal) +
                                ",\"TEXCOORD_0\":" + std::to_string(uv) + "}}";
  const std::string declared =
      "\"extensionsUsed\":[\"KHR_mesh_quantization\"],\"extensionsRequired\":[\"KHR_mesh_quantization\"]";
  const Scene scene = Load(
      Write("quantized.gltf", b.WithDataUri(OneMesh(primitive, ",\"scale\":[0.001,0.001,0.001]", declared))));
  EXPECT_TRUE(scene.warnings.empty()) << AllWarnings(scene);
  ASSERT_EQ(scene.meshes.size(), 1u);
  const MeshInstance& mesh = scene.meshes[0];
  ExpectVec3Near(mesh.positions[1], {1, 0, 0}, 1e-6f);
  ExpectVec3Near(mesh.positions[2], {0, -2, 0}, 1e-6f);
  EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(mesh.normals[1], glm::vec3(-1, 0, 0));  // -128 -> -1
  ExpectVec3Near(mesh.normals[2], glm::normalize(glm::vec3(0, 1, 1)));
  EXPECT_EQ(mesh.texcoords0[1], glm::vec2(2, 0));
  EXPECT_EQ(mesh.texcoords0[2], glm::vec2(0, 4));
  // Without the extension the same encodings are errors.
  ExpectError(Write("undeclared.gltf", b.WithDataUri(OneMesh(primitive))),
              "POSITION (accessor 0): componentType 5122 must be FLOAT");
}

TEST_F(GltfLoaderTest, SpotConesAsBlenderWritesThem) {
  const std::string body =
      "\"extensionsUsed\":[\"KHR_lights_punctual\"],"
      "\"extensions\":{\"KHR_lights_punctual\":{\"lights\":["
      "{\"type\":\"spot\",\"spot\":{\"innerConeAngle\":0.5,\"outerConeAngle\":0.5}},"  // spot blend 0
      "{\"type\":\"spot\",\"spot\":{\"outerConeAngle\":1.5707963705062866}},"          // float(pi/2)
      "{\"type\":\"spot\",\"spot\":{\"innerConeAngle\":0.7,\"outerConeAngle\":0.6}},"
      "{\"type\":\"spot\",\"spot\":{}}]}},"
      "\"nodes\":[{\"extensions\":{\"KHR_lights_punctual\":{\"light\":0}}},"
      "{\"extensions\":{\"KHR_lights_punctual\":{\"light\":1}}},"
      "{\"extensions\":{\"KHR_lights_punctual\":{\"light\":2}}},"
      "{\"extensions\":{\"KHR_lights_punctual\":{\"light\":3}}}],\"scenes\":[{\"nodes\":[0,1,2,3]}]";
  GltfBuilder b;
  b.Floats(kTriangle, "VEC3");
  const Scene scene = Load(Write("spots.gltf", b.WithDataUri(body)));
  ASSERT_EQ(scene.lights.size(), 4u);
  EXPECT_EQ(scene.lights[0].inner_cone_rad, 0.5f);
  EXPECT_EQ(scene.lights[0].outer_cone_rad, 0.5f);
  EXPECT_EQ(scene.lights[1].inner_cone_rad, 0.0f);
  EXPECT_EQ(scene.lights[1].outer_cone_rad, static_cast<float>(1.5707963267948966));
  EXPECT_EQ(scene.lights[2].inner_cone_rad, 0.0f);  // inner > outer: the defaults, warned
  EXPECT_EQ(scene.lights[2].outer_cone_rad, 0.78539816f);
  EXPECT_EQ(scene.lights[3].outer_cone_rad, 0.78539816f);  // the spec's defaults
  ASSERT_EQ(scene.warnings.size(), 1u) << AllWarnings(scene);
  EXPECT_EQ(scene.warnings[0].rfind("light 2: spot cone angles", 0), 0u) << scene.warnings[0];
}

TEST_F(GltfLoaderTest, TextureReadingAMissingTexcoordSetIsWarned) {
  const core::ImageRgba8 pixel{1, 1, {1, 2, 3, 255}};
  ASSERT_TRUE(core::WriteImagePng8((dir_ / "lightmap.png").string(), pixel).has_value());
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int uv = b.Floats({0, 0, 1, 0, 0, 1}, "VEC2");
  const std::string more =
      "\"images\":[{\"uri\":\"lightmap.png\"}],\"textures\":[{\"source\":0}],"
      "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}},"
      "\"occlusionTexture\":{\"index\":0,\"texCoord\":1},\"emissiveTexture\":{\"index\":0,\"texCoord\":1}}]";
  const Scene scene =
      Load(Write("lightmap.gltf",
                 b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                           ",\"TEXCOORD_0\":" + std::to_string(uv) + "},\"material\":0}",
                                       "", more))));
  ASSERT_EQ(scene.warnings.size(), 1u) << AllWarnings(scene);
  EXPECT_EQ(
      scene.warnings[0],
      "mesh 0 primitive 0: material 0 samples TEXCOORD_1 (occlusionTexture, emissiveTexture), which the "
      "primitive does not have");
  EXPECT_TRUE(scene.materials[0].occlusion_texture.present());  // kept: the reference is the material's
}

// The shape of a .glb from Blender's exporter: generator string, material extensions used but not required,
// a camera and a light on their own rotated nodes, a child mesh node, uint16 indices, POSITION/NORMAL/
// TEXCOORD_0 in separate views, a PNG in a bufferView, a sampler with mipmaps.
TEST_F(GltfLoaderTest, BlenderStyleGlbEndToEnd) {
  const core::ImageRgba8 pixel{1, 1, {200, 100, 50, 255}};
  const std::string png_path = (dir_ / "albedo.png").string();
  ASSERT_TRUE(core::WriteImagePng8(png_path, pixel).has_value());
  GltfBuilder b;
  const int position = b.Floats({-1, 0, 1, 1, 0, 1, 1, 0, -1, -1, 0, -1}, "VEC3");
  const int normal = b.Floats({0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0}, "VEC3");
  const int uv = b.Floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
  const int indices = b.Indices16({0, 1, 2, 0, 2, 3});
  const int image_view = b.AddView(ReadBytes(png_path));
  const std::string body =
      "\"extensionsUsed\":[\"KHR_lights_punctual\",\"KHR_materials_specular\",\"KHR_materials_ior\"],"
      "\"extensions\":{\"KHR_lights_punctual\":{\"lights\":[{\"name\":\"Sun\",\"type\":\"directional\","
      "\"color\":[1,0.95,0.9],\"intensity\":5}]}},"
      "\"scene\":0,\"scenes\":[{\"name\":\"Scene\",\"nodes\":[0,1,2]}],"
      "\"nodes\":[{\"name\":\"Camera\",\"camera\":0,\"rotation\":[-0.3826834,0,0,0.9238795],"
      "\"translation\":[0,5,5]},"
      "{\"name\":\"Light\",\"extensions\":{\"KHR_lights_punctual\":{\"light\":0}},"
      "\"rotation\":[-0.7071068,0,0,0.7071068],\"translation\":[0,10,0]},"
      "{\"name\":\"Root\",\"children\":[3]},{\"name\":\"Plane\",\"mesh\":0,\"scale\":[2,2,2]}],"
      "\"cameras\":[{\"name\":\"Camera\",\"type\":\"perspective\",\"perspective\":{\"aspectRatio\":1.7777778,"
      "\"yfov\":0.39959651,\"zfar\":100,\"znear\":0.1}}],"
      "\"materials\":[{\"name\":\"Material\",\"doubleSided\":true,\"extensions\":{"
      "\"KHR_materials_specular\":{\"specularColorFactor\":[1,1,1]},\"KHR_materials_ior\":{\"ior\":1.45}},"
      "\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0},\"metallicFactor\":0,"
      "\"roughnessFactor\":0.5}}],"
      "\"meshes\":[{\"name\":\"Plane\",\"primitives\":[{\"attributes\":{\"POSITION\":" +
      std::to_string(position) + ",\"NORMAL\":" + std::to_string(normal) +
      ",\"TEXCOORD_0\":" + std::to_string(uv) + "},\"indices\":" + std::to_string(indices) +
      ",\"material\":0}]}],"
      "\"textures\":[{\"sampler\":0,\"source\":0}],"
      "\"images\":[{\"bufferView\":" +
      std::to_string(image_view) +
      ",\"mimeType\":\"image/png\",\"name\":\"albedo\"}],"
      "\"samplers\":[{\"magFilter\":9729,\"minFilter\":9987}]";
  const Scene scene = Load(WriteBytes("blender.glb", b.Glb(body)));
  ASSERT_EQ(scene.warnings.size(), 1u) << AllWarnings(scene);
  EXPECT_EQ(scene.warnings[0], "unsupported extensions ignored: KHR_materials_ior, KHR_materials_specular");
  ASSERT_EQ(scene.meshes.size(), 1u);
  const MeshInstance& plane = scene.meshes[0];
  EXPECT_EQ(plane.name, "Plane/Plane/primitive 0");
  EXPECT_EQ(plane.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(plane.positions[0], glm::vec3(-2, 0, 2));
  EXPECT_EQ(plane.normals[0], glm::vec3(0, 1, 0));
  EXPECT_EQ(plane.texcoords0[2], glm::vec2(1, 0));
  const SceneMaterial& m = scene.materials[static_cast<std::size_t>(plane.material)];
  EXPECT_EQ(m.name, "Material");
  EXPECT_TRUE(m.double_sided);
  EXPECT_EQ(m.roughness_factor, 0.5f);
  ASSERT_TRUE(m.base_color_texture.present());
  EXPECT_EQ(scene.images[static_cast<std::size_t>(m.base_color_texture.image)].pixels.pixels, pixel.pixels);
  EXPECT_EQ(scene.samplers[static_cast<std::size_t>(m.base_color_texture.sampler)].min_filter,
            GltfFilter::kLinearMipmapLinear);
  ASSERT_TRUE(scene.camera.from_file);
  EXPECT_EQ(scene.camera.name, "Camera");
  EXPECT_NEAR(scene.camera.yfov_rad, 0.39959651f, 1e-7f);
  ExpectVec3Near(scene.camera.position, {0, 5, 5});
  ExpectVec3Near(scene.camera.forward, glm::normalize(glm::vec3(0, -1, -1)));  // 45 degrees down
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0].name, "Sun");
  EXPECT_EQ(scene.lights[0].type, LightType::kDirectional);
  EXPECT_EQ(scene.lights[0].intensity, 5.0f);
  ExpectVec3Near(scene.lights[0].direction, {0, -1, 0});
}

// Exporters on Windows may start the JSON with a UTF-8 byte-order mark, and non-ASCII file names arrive
// percent-encoded as UTF-8.
TEST_F(GltfLoaderTest, Utf8ByteOrderMarkAndNonAsciiUris) {
  const core::ImageRgba8 pixel{1, 1, {9, 8, 7, 255}};
  ASSERT_TRUE(core::WriteImagePng8((dir_ / "textur\xE2\x82\xAC.png").string(), pixel).has_value());
  GltfBuilder b;
  const int position = b.Floats(kTriangle, "VEC3");
  const int uv = b.Floats({0, 0, 1, 0, 0, 1}, "VEC2");
  const std::string more =
      "\"images\":[{\"uri\":\"textur%E2%82%AC.png\"}],\"textures\":[{\"source\":0}],"
      "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}]";
  const Scene scene = Load(Write(
      "bom.gltf", "\xEF\xBB\xBF" +
                      b.WithDataUri(OneMesh("{\"attributes\":{\"POSITION\":" + std::to_string(position) +
                                                ",\"TEXCOORD_0\":" + std::to_string(uv) + "},\"material\":0}",
                                            "", more))));
  EXPECT_TRUE(scene.warnings.empty()) << AllWarnings(scene);
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].pixels.pixels, pixel.pixels);
  EXPECT_TRUE(scene.materials[0].base_color_texture.present());
}

}  // namespace
}  // namespace xs::scenes
