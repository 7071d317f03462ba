// The built-in scenes: every scene is a valid Scene (indices in range, finite values, unit normals, winding
// agreeing with the normals, unit tangents with w = +-1, valid material and texture references, non-empty
// images), deterministic, and framed by its camera; the hangar is a closed shell whose only way out is its
// opening, with the sun shining through that opening onto the floor (brute-force ray casting here, no
// Embree); the outdoor scene has its sky, ground and objects. Also mesh_builder.h: shared grid vertices and
// holes, and closed shapes whose signed volume shows they are closed and oriented outwards.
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

namespace xs::scenes {
namespace {

constexpr float kFrameAspect = 1152.0f / 640.0f;

bool Finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

size_t Triangles(const Scene& scene) {
  size_t n = 0;
  for (const MeshInstance& m : scene.meshes) n += m.indices.size() / 3;
  return n;
}

const MeshInstance* FindMesh(const Scene& scene, const std::string& name) {
  for (const MeshInstance& m : scene.meshes) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

// --- brute-force ray casting over the opaque meshes --------------------------------------------------------

struct Triangle {
  glm::dvec3 a, b, c;
};

// Every triangle of the opaque meshes, except the mesh named `except`.
std::vector<Triangle> OpaqueTriangles(const Scene& scene, const std::string& except = "") {
  std::vector<Triangle> out;
  for (const MeshInstance& m : scene.meshes) {
    if (scene.materials[static_cast<size_t>(m.material)].alpha_mode == AlphaMode::kBlend) continue;
    if (m.name == except) continue;
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
      out.push_back({glm::dvec3(m.positions[m.indices[i]]), glm::dvec3(m.positions[m.indices[i + 1]]),
                     glm::dvec3(m.positions[m.indices[i + 2]])});
    }
  }
  return out;
}

// Nearest hit distance of origin + t * dir (t > t_min) with any triangle (both sides), Moller-Trumbore.
std::optional<double> Cast(const std::vector<Triangle>& tris, glm::dvec3 origin, glm::dvec3 dir,
                           double t_min = 1e-6) {
  std::optional<double> best;
  for (const Triangle& tri : tris) {
    const glm::dvec3 e1 = tri.b - tri.a, e2 = tri.c - tri.a;
    const glm::dvec3 p = glm::cross(dir, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) continue;
    const double inv = 1.0 / det;
    const glm::dvec3 s = origin - tri.a;
    const double u = glm::dot(s, p) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(dir, q) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = glm::dot(e2, q) * inv;
    if (t > t_min && (!best || t < *best)) best = t;
  }
  return best;
}

// Deterministic directions over the unit sphere (a Fibonacci spiral).
std::vector<glm::dvec3> SphereDirections(int count) {
  std::vector<glm::dvec3> out;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double y = 1.0 - 2.0 * (i + 0.5) / count;
    const double r = std::sqrt(1.0 - y * y);
    out.push_back({r * std::cos(golden * i), y, r * std::sin(golden * i)});
  }
  return out;
}

// --- mesh_builder ----------------------------------------------------------------------------------------

// Signed volume by the divergence theorem: positive when every triangle winds counter-clockwise seen from
// outside, i.e. the surface is closed and oriented outwards.
double SignedVolume(const MeshInstance& m) {
  double volume = 0.0;
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const glm::dvec3 a(m.positions[m.indices[i]]), b(m.positions[m.indices[i + 1]]),
        c(m.positions[m.indices[i + 2]]);
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

// The tangent frames follow the texture (glTF): per triangle, with dP/du and dP/dv solved from its
// positions and texture coordinates, every vertex's tangent points along +u and its bitangent
// cross(n, t) * w along -v (up in the image). Triangles whose UVs are degenerate are skipped.
void ExpectTangentsFollowTheTexture(const MeshInstance& m) {
  ASSERT_EQ(m.tangents.size(), m.positions.size()) << m.name;
  int checked = 0;
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const uint32_t ia = m.indices[i], ib = m.indices[i + 1], ic = m.indices[i + 2];
    const glm::dvec3 e1 = glm::dvec3(m.positions[ib] - m.positions[ia]);
    const glm::dvec3 e2 = glm::dvec3(m.positions[ic] - m.positions[ia]);
    const glm::dvec2 d1 = glm::dvec2(m.texcoords0[ib] - m.texcoords0[ia]);
    const glm::dvec2 d2 = glm::dvec2(m.texcoords0[ic] - m.texcoords0[ia]);
    const double det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-12) continue;
    const glm::dvec3 dp_du = (e1 * d2.y - e2 * d1.y) / det;
    const glm::dvec3 dp_dv = (e2 * d1.x - e1 * d2.x) / det;
    for (uint32_t v : {ia, ib, ic}) {
      const glm::dvec3 n(m.normals[v]), t(m.tangents[v]);
      const glm::dvec3 bitangent = glm::cross(n, t) * static_cast<double>(m.tangents[v].w);
      ASSERT_GT(glm::dot(t, dp_du), 0.0) << m.name << " triangle " << i / 3;
      ASSERT_LT(glm::dot(bitangent, dp_dv), 0.0) << m.name << " triangle " << i / 3;
    }
    ++checked;
  }
  EXPECT_GT(checked, 0) << m.name;
}

TEST(MeshBuilder, TangentFramesFollowTheTextureOnEveryShape) {
  MeshInstance grid, box, sphere, capsule, torus, ellipsoid;
  mesh::AppendGridQuad(grid, mesh::MakeGridQuad({0, 0, 0}, {0, 0, -3}, {0, 2, 0}, 0.5f),
                       mesh::PlanarUv{{0, 0, -1}, {0, -1, 0}, 1.0f});
  mesh::AppendBox(box, mesh::RigidTransform({0, 1, 0}, {0, 1, 0}, 0.7f), {0.5f, 0.6f, 0.7f}, 0.25f, 1.0f);
  mesh::AppendSphere(sphere, {0, 0, 0}, 1.0f, 24, 12);
  mesh::AppendCapsule(capsule, {0, 0, 0}, {0.3f, 1.0f, 0.2f}, 0.2f, 24, 6);
  mesh::AppendTorus(torus, mesh::RigidTransform({0, 0, 0}, {1, 0, 0}, 1.2f), 1.0f, 0.3f, 32, 16);
  mesh::AppendEllipsoid(ellipsoid, glm::scale(glm::mat4(1.0f), glm::vec3(0.5f, 2.0f, 1.0f)), 24, 12);
  for (const MeshInstance* m : {&grid, &box, &sphere, &capsule, &torus, &ellipsoid}) {
    ExpectTangentsFollowTheTexture(*m);
  }
}

TEST(MeshBuilder, GridQuadSharesVerticesAndLeavesOutHoles) {
  MeshInstance m;
  mesh::GridQuad quad = mesh::MakeGridQuad({0, 0, 0}, {4, 0, 0}, {0, 0, -2}, 0.5f);  // faces +Y
  EXPECT_EQ(quad.cells_u, 8);
  EXPECT_EQ(quad.cells_v, 4);
  quad.holes.push_back({1.0f, 0.5f, 2.0f, 1.5f});  // 2 x 2 cells
  mesh::AppendGridQuad(m, quad, mesh::PlanarUv{});
  EXPECT_EQ(m.indices.size() / 3, 2u * (32 - 4));
  EXPECT_EQ(m.positions.size(), 9u * 5u - 1u);  // the vertex in the middle of the hole is not emitted
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
  for (const glm::vec4& t : m.tangents) EXPECT_EQ(t, glm::vec4(1, 0, 0, 1));

  // Graded: 2 cells of 1 m then 4 of 0.25 m along u; the lattice stays regular.
  MeshInstance graded;
  mesh::GridQuad g;
  g.edge_u = {3, 0, 0};
  g.edge_v = {0, 0, -1};
  const mesh::GridSpan spans[] = {{2.0f, 1.0f}, {1.0f, 0.25f}};
  g.u_stops_m = mesh::GradedStops(spans);
  EXPECT_EQ(g.u_stops_m, (std::vector<float>{0.0f, 1.0f, 2.0f, 2.25f, 2.5f, 2.75f, 3.0f}));
  g.cells_v = 2;
  mesh::AppendGridQuad(graded, g, mesh::PlanarUv{});
  EXPECT_EQ(graded.positions.size(), 7u * 3u);
  EXPECT_EQ(graded.indices.size() / 3, 2u * 6u * 2u);
  EXPECT_NE(std::find(graded.positions.begin(), graded.positions.end(), glm::vec3(2.25f, 0.0f, -0.5f)),
            graded.positions.end());
}

TEST(MeshBuilder, ClosedShapesAreOrientedOutwardsWithTheRightVolume) {
  const double pi = 3.14159265358979323846;
  {
    MeshInstance m;
    mesh::AppendSphere(m, {1, 2, 3}, 0.5f, 64, 32);
    EXPECT_NEAR(SignedVolume(m), 4.0 / 3.0 * pi * 0.125, 0.01 * 4.0 / 3.0 * pi * 0.125);
  }
  {
    MeshInstance m;
    mesh::AppendCapsule(m, {0, 0, 0}, {1, 1, 0}, 0.25f, 64, 16);
    const double expected = pi * 0.0625 * std::sqrt(2.0) + 4.0 / 3.0 * pi * 0.015625;
    EXPECT_NEAR(SignedVolume(m), expected, 0.01 * expected);
  }
  {
    MeshInstance m;
    mesh::AppendTorus(m, mesh::RigidTransform({0, 1, 0}, {1, 0, 0}, 1.0f), 1.0f, 0.25f, 96, 48);
    const double expected = 2.0 * pi * pi * 1.0 * 0.0625;
    EXPECT_NEAR(SignedVolume(m), expected, 0.01 * expected);
  }
  {
    MeshInstance m;
    mesh::AppendBox(m, mesh::RigidTransform({5, 0, 0}, {0, 1, 0}, 0.3f), {0.5f, 1.0f, 1.5f}, 0.5f, 1.0f);
    EXPECT_NEAR(SignedVolume(m), 6.0, 1e-4);
  }
  {
    MeshInstance m;
    const glm::mat4 ellipsoid =
        glm::scale(mesh::RigidTransform({0, 0, 0}, {0, 0, 1}, 0.4f), glm::vec3(1, 2, 0.5));
    mesh::AppendEllipsoid(m, ellipsoid, 64, 32);
    EXPECT_NEAR(SignedVolume(m), 4.0 / 3.0 * pi, 0.01 * 4.0 / 3.0 * pi);
    for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  }
}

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

// Every mesh but the big enclosing ones has its bounding-box centre in front of the camera and inside the
// default 1152x640 frame (the scene's objects are in view).
void ExpectInView(const Scene& scene, const std::vector<std::string>& names) {
  const glm::mat4 clip_from_world = *ClipFromWorld(scene.camera, kFrameAspect);
  for (const std::string& name : names) {
    const MeshInstance* m = FindMesh(scene, name);
    ASSERT_NE(m, nullptr) << name;
    const SceneBounds b = ComputeBounds({*m});
    const glm::vec4 clip = clip_from_world * glm::vec4((b.min + b.max) * 0.5f, 1.0f);
    ASSERT_GT(clip.w, 0.0f) << name;
    EXPECT_LT(std::abs(clip.x / clip.w), 1.0f) << name;
    EXPECT_LT(std::abs(clip.y / clip.w), 1.0f) << name;
  }
}

// --- hangar ------------------------------------------------------------------------------------------------

using L = HangarLayout;

bool InsideShell(glm::vec3 p) {
  return std::abs(p.x) < L::kHalfWidthM && p.y > 0.0f && p.y < L::kHeightM && std::abs(p.z) < L::kHalfDepthM;
}

// Where a ray crosses the far wall's plane, and whether that is inside the opening.
bool CrossesOpening(glm::dvec3 origin, glm::dvec3 dir) {
  if (dir.z >= 0.0) return false;
  const double t = (-L::kHalfDepthM - origin.z) / dir.z;
  const glm::dvec3 p = origin + t * dir;
  return std::abs(p.x) < L::kOpeningHalfWidthM && p.y > 0.0 && p.y < L::kOpeningHeightM;
}

TEST(BuiltinHangar, CameraAndLightsAreInsideAndTheCameraFacesTheOpening) {
  const Scene scene = *MakeBuiltinScene("hangar");
  EXPECT_TRUE(InsideShell(scene.camera.position));
  EXPECT_GT(scene.camera.position.z, 0.5f * L::kHalfDepthM);  // in the back half, near the back wall
  EXPECT_LT(scene.camera.forward.z, -0.95f);                  // looking at the far wall
  EXPECT_TRUE(CrossesOpening(glm::dvec3(scene.camera.position), glm::dvec3(scene.camera.forward)));
  int points = 0, spots = 0;
  for (const SceneLight& light : scene.lights) {
    EXPECT_TRUE(InsideShell(light.position)) << light.name;
    points += light.type == LightType::kPoint;
    spots += light.type == LightType::kSpot;
  }
  EXPECT_GE(points, 3);
  EXPECT_LE(points, 4);
  EXPECT_GE(spots, 1);
  ExpectInView(scene, {"hangar/warm wall lamp bulb", "hangar/cool wall lamp bulb", "hangar/hotspot bulb",
                       "hangar/figure armour", "hangar/figure visor and metal", "hangar/amber pane",
                       "hangar/teal pane", "hangar/emissive strip", "hangar/polished strip"});
}

TEST(BuiltinHangar, MaterialsCoverGlossRoughnessTransparencyAndEmission) {
  const Scene scene = *MakeBuiltinScene("hangar");
  int blend = 0, glossy_metal = 0, rough = 0, bloom = 0, normal_mapped = 0;
  for (const SceneMaterial& m : scene.materials) {
    if (m.alpha_mode == AlphaMode::kBlend) {
      ++blend;
      EXPECT_GE(m.base_color_factor.a, 0.25f) << m.name;
      EXPECT_LE(m.base_color_factor.a, 0.5f) << m.name;
    }
    glossy_metal += m.metallic_factor == 1.0f && m.roughness_factor <= 0.3f;
    rough += m.roughness_factor >= 0.9f;
    bloom += m.emissive_strength > 1.0f && glm::length(m.emissive_factor) > 0.0f;
    normal_mapped += m.normal_texture.present() && m.metallic_roughness_texture.present();
  }
  EXPECT_GE(blend, 2);
  EXPECT_GE(glossy_metal, 1);
  EXPECT_GE(rough, 2);
  EXPECT_GE(bloom, 1);
  EXPECT_GE(normal_mapped, 1);
}

// The point lights give a few hundred cd/m^2 on the nearest wall, floor or ceiling (white Lambertian at
// albedo 0.35: L = 0.35 I / (pi d^2)), except the hotspot, which must clip (well over 1000 cd/m^2).
TEST(BuiltinHangar, PointLightsGiveHundredsOfNitsNearbyAndOneHotspot) {
  const Scene scene = *MakeBuiltinScene("hangar");
  int hotspots = 0;
  for (const SceneLight& light : scene.lights) {
    if (light.type != LightType::kPoint) continue;
    const glm::vec3 p = light.position;
    const float d = std::min({L::kHalfWidthM - std::abs(p.x), p.y, L::kHeightM - p.y});
    const double nits = 0.35 * light.intensity / (3.14159265358979 * d * d);
    if (nits > 1000.0) {
      ++hotspots;
    } else {
      EXPECT_GT(nits, 100.0) << light.name;
    }
  }
  EXPECT_EQ(hotspots, 1);
}

// Checked on the inner shell alone: the exterior skin would catch rays leaking through cracks.
TEST(BuiltinHangar, TheOpeningIsTheOnlyWayOut) {
  const Scene scene = *MakeBuiltinScene("hangar");
  const std::vector<Triangle> tris = OpaqueTriangles(scene, "hangar/exterior");
  const glm::dvec3 eye(scene.camera.position);
  // Some ray from the camera leaves through the far wall's opening and hits nothing at all (the sky).
  int to_sky = 0;
  for (int iy = 0; iy <= 6; ++iy) {
    for (int ix = 0; ix <= 10; ++ix) {
      const glm::dvec3 target(-4.5 + 0.9 * ix, 0.5 + 0.9 * iy, -L::kHalfDepthM);
      const glm::dvec3 dir = glm::normalize(target - eye);
      if (!Cast(tris, eye, dir)) {
        ++to_sky;
        EXPECT_TRUE(CrossesOpening(eye, dir));
      }
    }
  }
  EXPECT_GT(to_sky, 10);
  // Every ray that escapes, in 2000 directions over the sphere, crosses the opening (no cracks, no gaps
  // between the walls, the bays and the reveals).
  int escaped = 0;
  for (const glm::dvec3& dir : SphereDirections(2000)) {
    if (Cast(tris, eye, dir)) continue;
    ++escaped;
    EXPECT_TRUE(CrossesOpening(eye, dir)) << dir.x << " " << dir.y << " " << dir.z;
  }
  EXPECT_GT(escaped, 0);
  // From inside the left bay, rays escape only through the opening too.
  for (const glm::dvec3& dir : SphereDirections(500)) {
    const glm::dvec3 origin(-L::kHalfWidthM - 3.0, 2.0, 0.5 * (L::kBayZ0M + L::kBayZ1M));
    if (!Cast(tris, origin, dir)) {
      EXPECT_TRUE(CrossesOpening(origin, dir));
    }
  }
}

// The sun shines in through the opening: some floor vertices see it (and their ray to the sun crosses the
// opening), most do not (walls and ceiling block it, the deep bays are all in shade).
TEST(BuiltinHangar, SunlightEntersThroughTheOpeningOntoTheFloor) {
  const Scene scene = *MakeBuiltinScene("hangar");
  const std::vector<Triangle> tris = OpaqueTriangles(scene);
  const glm::dvec3 sun = scene.environment.sun_direction;
  int lit = 0, shaded = 0, lit_in_bays = 0;
  for (const char* name : {"hangar/floor", "hangar/polished strip"}) {
    const MeshInstance* floor = FindMesh(scene, name);
    ASSERT_NE(floor, nullptr);
    for (size_t v = 0; v < floor->positions.size(); v += 3) {
      const glm::dvec3 p(floor->positions[v]);
      if (p.z <= -L::kHalfDepthM + 1e-3) continue;  // the threshold row under the opening
      if (Cast(tris, p + 1e-4 * glm::dvec3(0, 1, 0), sun)) {
        ++shaded;
      } else {
        ++lit;
        EXPECT_TRUE(CrossesOpening(p, sun)) << p.x << " " << p.z;
        lit_in_bays += std::abs(p.x) > L::kHalfWidthM;
      }
    }
  }
  EXPECT_GT(lit, 50);
  EXPECT_GT(shaded, 3 * lit);
  EXPECT_EQ(lit_in_bays, 0);
  // The figure stands in the sun, in front of the opening.
  const MeshInstance* figure = FindMesh(scene, "hangar/figure armour");
  ASSERT_NE(figure, nullptr);
  const SceneBounds b = ComputeBounds({*figure});
  EXPECT_LT(b.max.x, L::kOpeningHalfWidthM);
  EXPECT_GT(b.min.x, -L::kOpeningHalfWidthM);
  EXPECT_GT(b.max.y, 1.8f);
  EXPECT_LT(b.max.y, 2.3f);
  EXPECT_LT(b.max.z, scene.camera.position.z - 10.0f);
  // Silhouetted: seen from the camera, its head is against the opening.
  const glm::dvec3 eye(scene.camera.position);
  const glm::dvec3 head(0.5 * (b.min.x + b.max.x), b.max.y - 0.1, 0.5 * (b.min.z + b.max.z));
  EXPECT_TRUE(CrossesOpening(eye, glm::normalize(head - eye)));
}

// The shell is tessellated finely enough for per-vertex PRT and sun visibility: no edge of the floor,
// walls or ceiling is longer than 0.75 m.
TEST(BuiltinHangar, ShellIsTessellatedIntoHalfMetreCells) {
  const Scene scene = *MakeBuiltinScene("hangar");
  for (const char* name : {"hangar/floor", "hangar/polished strip", "hangar/concrete walls",
                           "hangar/metal wall panels", "hangar/ceiling"}) {
    const MeshInstance* m = FindMesh(scene, name);
    ASSERT_NE(m, nullptr) << name;
    float longest = 0.0f;
    for (size_t i = 0; i < m->indices.size(); i += 3) {
      for (int k = 0; k < 3; ++k) {
        const glm::vec3 a = m->positions[m->indices[i + static_cast<size_t>(k)]];
        const glm::vec3 b = m->positions[m->indices[i + static_cast<size_t>((k + 1) % 3)]];
        longest = std::max(longest, glm::length(b - a));
      }
    }
    EXPECT_LT(longest, 0.75f) << name;  // a 0.5 m cell's diagonal is 0.71 m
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
