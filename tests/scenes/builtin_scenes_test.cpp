// The built-in scenes: every scene is a valid Scene (indices in range, finite values, unit normals, winding
// agreeing with the normals, unit tangents with w = +-1, valid material and texture references, non-empty
// images), deterministic, and framed by its camera; the outdoor scene has its sky, ground and objects. The
// hangar's own properties are in builtin_hangar_test.cpp, mesh_builder.h in mesh_builder_test.cpp.
#include "scenes/builtin_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "scenes/mesh_builder.h"
#include "scenes/unlit_draw.h"
#include "tests/scenes/builtin_scenes_test_util.h"

namespace xs::scenes {
namespace {

using builtin_test::Cast;
using builtin_test::ExpectInView;
using builtin_test::ExpectTangentsFollowTheTexture;
using builtin_test::FindMesh;
using builtin_test::kFrameAspect;
using builtin_test::OpaqueTriangles;
using builtin_test::Triangle;
using builtin_test::Triangles;

bool Finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// --- validity ----------------------------------------------------------------------------------------------

void ExpectValid(const Scene& scene) {
  SCOPED_TRACE(scene.source);
  ASSERT_FALSE(scene.meshes.empty());
  ASSERT_FALSE(scene.materials.empty());
  EXPECT_TRUE(scene.warnings.empty());
  EXPECT_LT(Triangles(scene), 60000u);

  for (const SceneImage& image : scene.images) {
    EXPECT_GT(image.pixels.width, 0) << image.name;
    EXPECT_GT(image.pixels.height, 0) << image.name;
    EXPECT_EQ(image.pixels.pixels.size(), static_cast<size_t>(image.pixels.width * image.pixels.height) * 4)
        << image.name;
  }
  const auto check_ref = [&](const SceneTextureRef& ref, const std::string& what) {
    if (!ref.present()) return;
    ASSERT_LT(static_cast<size_t>(ref.image), scene.images.size()) << what;
    EXPECT_GT(scene.images[static_cast<size_t>(ref.image)].pixels.width, 0) << what;
    EXPECT_LT(ref.sampler, static_cast<int>(scene.samplers.size())) << what;
    EXPECT_GE(ref.sampler, -1) << what;
    EXPECT_EQ(ref.texcoord, 0) << what;
  };
  std::set<std::string> material_names;
  for (const SceneMaterial& m : scene.materials) {
    SCOPED_TRACE(m.name);
    EXPECT_TRUE(material_names.insert(m.name).second) << "duplicate material name";
    for (int c = 0; c < 4; ++c) {
      EXPECT_GE(m.base_color_factor[c], 0.0f);
      EXPECT_LE(m.base_color_factor[c], 1.0f);
    }
    EXPECT_GE(m.metallic_factor, 0.0f);
    EXPECT_LE(m.metallic_factor, 1.0f);
    EXPECT_GE(m.roughness_factor, 0.0f);
    EXPECT_LE(m.roughness_factor, 1.0f);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(m.emissive_factor[c], 0.0f);
      EXPECT_LE(m.emissive_factor[c], 1.0f);
    }
    EXPECT_GE(m.emissive_strength, 1.0f);
    check_ref(m.base_color_texture, "base colour");
    check_ref(m.metallic_roughness_texture, "metallic-roughness");
    check_ref(m.normal_texture, "normal");
    check_ref(m.occlusion_texture, "occlusion");
    check_ref(m.emissive_texture, "emissive");
  }

  std::set<std::string> mesh_names;
  for (const MeshInstance& m : scene.meshes) {
    SCOPED_TRACE(m.name);
    EXPECT_TRUE(mesh_names.insert(m.name).second) << "duplicate mesh name";
    const size_t n = m.positions.size();
    ASSERT_GT(n, 0u);
    ASSERT_EQ(m.normals.size(), n);
    ASSERT_EQ(m.texcoords0.size(), n);
    ASSERT_EQ(m.colors.size(), n);
    EXPECT_TRUE(m.texcoords1.empty());
    ASSERT_GE(m.material, 0);
    ASSERT_LT(static_cast<size_t>(m.material), scene.materials.size());
    const bool normal_mapped = scene.materials[static_cast<size_t>(m.material)].normal_texture.present();
    ASSERT_EQ(m.tangents.size(), normal_mapped ? n : size_t{0});
    if (normal_mapped) ExpectTangentsFollowTheTexture(m);
    ASSERT_FALSE(m.indices.empty());
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (size_t v = 0; v < n; ++v) {
      ASSERT_TRUE(Finite(m.positions[v])) << v;
      ASSERT_NEAR(glm::length(m.normals[v]), 1.0f, 1e-4f) << v;
      ASSERT_TRUE(std::isfinite(m.texcoords0[v].x) && std::isfinite(m.texcoords0[v].y)) << v;
      ASSERT_EQ(m.colors[v], glm::vec4(1.0f)) << v;
      if (normal_mapped) {
        const glm::vec4 t = m.tangents[v];
        ASSERT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-4f) << v;
        ASSERT_TRUE(t.w == 1.0f || t.w == -1.0f) << v;
        ASSERT_NEAR(glm::dot(glm::vec3(t), m.normals[v]), 0.0f, 1e-4f) << v;
      }
    }
    for (size_t i = 0; i < m.indices.size(); i += 3) {
      ASSERT_LT(m.indices[i], n);
      ASSERT_LT(m.indices[i + 1], n);
      ASSERT_LT(m.indices[i + 2], n);
      const glm::vec3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]],
                      c = m.positions[m.indices[i + 2]];
      const glm::vec3 cross = glm::cross(b - a, c - a);
      ASSERT_GT(glm::length(cross), 1e-9f) << "degenerate triangle " << i / 3;
      for (int k = 0; k < 3; ++k) {
        ASSERT_GT(glm::dot(cross, m.normals[m.indices[i + static_cast<size_t>(k)]]), 0.0f)
            << "triangle " << i / 3 << " winds against its vertex normal " << k;
      }
    }
  }

  const SceneBounds bounds = ComputeBounds(scene.meshes);
  EXPECT_FALSE(scene.bounds.empty);
  EXPECT_EQ(scene.bounds.min, bounds.min);
  EXPECT_EQ(scene.bounds.max, bounds.max);

  const SceneCamera& cam = scene.camera;
  EXPECT_FALSE(cam.name.empty());
  if (cam.projection == CameraProjection::kPerspective) {
    EXPECT_GT(cam.yfov_rad, 0.3f);
    EXPECT_LT(cam.yfov_rad, 1.6f);
    EXPECT_TRUE(cam.zfar_m == 0.0f || cam.zfar_m > 100.0f * cam.znear_m);
  } else {  // the stops wedge: orthographic onto a flat wall
    EXPECT_GT(cam.ymag, 0.0f);
    EXPECT_GT(cam.zfar_m, cam.znear_m);
  }
  EXPECT_GT(cam.znear_m, 0.0f);
  EXPECT_NEAR(glm::length(cam.forward), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(cam.up), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(cam.forward, cam.up), 0.0f, 1e-5f);
  EXPECT_GT(cam.up.y, 0.9f);  // upright
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(cam.world_from_camera[2][k], -cam.forward[k], 1e-6f);
    EXPECT_NEAR(cam.world_from_camera[1][k], cam.up[k], 1e-6f);
    EXPECT_NEAR(cam.world_from_camera[3][k], cam.position[k], 1e-6f);
  }
  EXPECT_NEAR(glm::determinant(glm::mat3(cam.world_from_camera)), 1.0f, 1e-5f);
  ASSERT_EQ(scene.cameras.size(), 1u);
  EXPECT_EQ(scene.cameras[0].name, cam.name);
  EXPECT_TRUE(ClipFromWorld(cam, kFrameAspect).has_value());

  for (const SceneLight& light : scene.lights) {
    SCOPED_TRACE(light.name);
    EXPECT_TRUE(Finite(light.position) && Finite(light.color));
    EXPECT_GT(light.intensity, 0.0f);
    EXPECT_NEAR(glm::length(light.direction), 1.0f, 1e-5f);
    if (light.type == LightType::kSpot) {
      EXPECT_GE(light.inner_cone_rad, 0.0f);
      EXPECT_LT(light.inner_cone_rad, light.outer_cone_rad);
      EXPECT_LE(light.outer_cone_rad, 1.5707964f);
    }
  }
  const SceneEnvironment& env = scene.environment;
  if (scene.source == "stops") {  // the wedge: black uniform surround, no sun, no sky
    EXPECT_EQ(env.kind, EnvironmentKind::kUniform);
    EXPECT_EQ(env.uniform_radiance, glm::vec3(0.0f));
    EXPECT_FALSE(env.sun_light);
    return;
  }
  EXPECT_EQ(env.kind, EnvironmentKind::kPreetham);
  EXPECT_NEAR(glm::length(env.sun_direction), 1.0, 1e-12);
  EXPECT_GT(env.sun_direction.y, 0.0);
  EXPECT_GE(env.turbidity, 2.0);
  EXPECT_LE(env.turbidity, 10.0);
  EXPECT_TRUE(env.sun_light);
  // The ground below the horizon continues a sunlit ground plane: bright, not black, and not brighter
  // than white paper in full sun (0.8 x 120 klx / pi).
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(env.ground_radiance[c], 500.0f);
    EXPECT_LT(env.ground_radiance[c], 30000.0f);
  }
}

TEST(BuiltinScenes, ListStartsWithTheHangarAndEveryNameBuilds) {
  const std::vector<BuiltinSceneInfo>& list = BuiltinScenes();
  ASSERT_GE(list.size(), 2u);
  EXPECT_EQ(list[0].name, "hangar");
  std::set<std::string> names;
  for (const BuiltinSceneInfo& info : list) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_FALSE(info.description.empty()) << info.name;
    EXPECT_EQ(info.description.find('\n'), std::string::npos) << info.name;
    const std::optional<Scene> scene = MakeBuiltinScene(info.name);
    ASSERT_TRUE(scene.has_value()) << info.name;
    EXPECT_EQ(scene->source, info.name);
  }
  EXPECT_TRUE(names.count("outdoor"));
}

TEST(BuiltinScenes, UnknownNameIsNullopt) {
  EXPECT_FALSE(MakeBuiltinScene("").has_value());
  EXPECT_FALSE(MakeBuiltinScene("Hangar").has_value());
  EXPECT_FALSE(MakeBuiltinScene("hangar.gltf").has_value());
  EXPECT_FALSE(MakeBuiltinScene("nowhere").has_value());
}

TEST(BuiltinScenes, EverySceneIsValid) {
  for (const BuiltinSceneInfo& info : BuiltinScenes()) {
    const std::optional<Scene> scene = MakeBuiltinScene(info.name);
    ASSERT_TRUE(scene.has_value());
    ExpectValid(*scene);
  }
}

TEST(BuiltinScenes, TwoCallsAreIdentical) {
  for (const BuiltinSceneInfo& info : BuiltinScenes()) {
    SCOPED_TRACE(info.name);
    const Scene a = *MakeBuiltinScene(info.name), b = *MakeBuiltinScene(info.name);
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (size_t i = 0; i < a.meshes.size(); ++i) {
      EXPECT_EQ(a.meshes[i].name, b.meshes[i].name);
      EXPECT_EQ(a.meshes[i].positions, b.meshes[i].positions);
      EXPECT_EQ(a.meshes[i].normals, b.meshes[i].normals);
      EXPECT_EQ(a.meshes[i].tangents, b.meshes[i].tangents);
      EXPECT_EQ(a.meshes[i].texcoords0, b.meshes[i].texcoords0);
      EXPECT_EQ(a.meshes[i].indices, b.meshes[i].indices);
      EXPECT_EQ(a.meshes[i].material, b.meshes[i].material);
    }
    ASSERT_EQ(a.images.size(), b.images.size());
    for (size_t i = 0; i < a.images.size(); ++i)
      EXPECT_EQ(a.images[i].pixels.pixels, b.images[i].pixels.pixels);
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (size_t i = 0; i < a.lights.size(); ++i) {
      EXPECT_EQ(a.lights[i].position, b.lights[i].position);
      EXPECT_EQ(a.lights[i].intensity, b.lights[i].intensity);
    }
    EXPECT_EQ(a.camera.world_from_camera, b.camera.world_from_camera);
    EXPECT_EQ(a.environment.sun_direction, b.environment.sun_direction);
  }
}

// The textures are not flat: each image varies (a constant image would be a factor).
TEST(BuiltinScenes, ProceduralImagesVary) {
  const Scene scene = *MakeBuiltinScene("hangar");
  ASSERT_GE(scene.images.size(), 3u);
  for (const SceneImage& image : scene.images) {
    std::set<uint32_t> texels;
    for (size_t i = 0; i < image.pixels.pixels.size(); i += 4) {
      texels.insert(uint32_t{image.pixels.pixels[i]} | uint32_t{image.pixels.pixels[i + 1]} << 8 |
                    uint32_t{image.pixels.pixels[i + 2]} << 16);
    }
    EXPECT_GT(texels.size(), 20u) << image.name;
  }
}

// --- outdoor -----------------------------------------------------------------------------------------------

TEST(BuiltinOutdoor, SkyGroundObjectsAndAnEyeHeightCamera) {
  const Scene scene = *MakeBuiltinScene("outdoor");
  const double sun_elevation_deg = std::asin(scene.environment.sun_direction.y) * 180.0 / 3.14159265358979;
  EXPECT_NEAR(sun_elevation_deg, 35.0, 2.0);
  EXPECT_TRUE(scene.environment.background_visible);
  EXPECT_GT(scene.camera.position.y, 1.5f);
  EXPECT_LT(scene.camera.position.y, 1.9f);
  EXPECT_LT(scene.camera.forward.y, 0.0f);  // looking slightly down at the objects
  const MeshInstance* ground = FindMesh(scene, "outdoor/ground");
  ASSERT_NE(ground, nullptr);
  const SceneBounds g = ComputeBounds({*ground});
  EXPECT_GE(g.max.x - g.min.x, 58.0f);
  EXPECT_GE(g.max.z - g.min.z, 58.0f);
  EXPECT_EQ(g.min.y, 0.0f);
  EXPECT_EQ(g.max.y, 0.0f);
  EXPECT_GE(ground->indices.size() / 3, 6000u);  // ~1 m cells
  EXPECT_GE(scene.materials[static_cast<size_t>(ground->material)].roughness_factor, 0.9f);
  // Nothing below the ground; everything but the ground in view.
  EXPECT_GE(scene.bounds.min.y, 0.0f);
  std::vector<std::string> objects;
  for (const MeshInstance& m : scene.meshes) {
    if (m.name != "outdoor/ground" && m.name != "outdoor/yard wall") objects.push_back(m.name);
  }
  EXPECT_GE(objects.size(), 12u);
  ExpectInView(scene, objects);
  // Roughness and metallic vary; a mirror-like metal and a transparent object exist.
  std::set<float> dielectric_roughness, metal_roughness;
  int blend = 0, mirror = 0;
  for (const SceneMaterial& m : scene.materials) {
    (m.metallic_factor == 1.0f ? metal_roughness : dielectric_roughness).insert(m.roughness_factor);
    blend += m.alpha_mode == AlphaMode::kBlend;
    mirror += m.metallic_factor == 1.0f && m.roughness_factor <= 0.1f;
  }
  EXPECT_GE(dielectric_roughness.size(), 5u);
  EXPECT_GE(metal_roughness.size(), 5u);
  EXPECT_GE(blend, 1);
  EXPECT_GE(mirror, 1);
  // The sun is not blocked at the camera's feet: the scene's objects do not shade the viewer.
  const std::vector<Triangle> tris = OpaqueTriangles(scene);
  EXPECT_FALSE(Cast(tris, glm::dvec3(scene.camera.position.x, 1e-3, scene.camera.position.z),
                    scene.environment.sun_direction));
}

}  // namespace
}  // namespace xs::scenes
