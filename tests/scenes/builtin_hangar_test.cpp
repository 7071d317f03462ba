// The built-in hangar: camera and lights inside, materials covering gloss, roughness, transparency and
// emission, point lights of hundreds of nits, a closed shell whose only way out is its opening, the sun
// shining through that opening onto the floor (brute-force ray casting, no Embree), and a shell tessellated
// into half-metre cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "scenes/builtin_scenes.h"
#include "tests/scenes/builtin_scenes_test_util.h"

namespace xs::scenes {
namespace {

using builtin_test::Cast;
using builtin_test::ExpectInView;
using builtin_test::FindMesh;
using builtin_test::OpaqueTriangles;
using builtin_test::SphereDirections;
using builtin_test::Triangle;
using builtin_test::Triangles;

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

}  // namespace
}  // namespace xs::scenes
