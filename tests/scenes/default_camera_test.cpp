// OrbitCamera's framing rule checked through the projection (unlit_draw.h ClipFromWorld): points all over the
// bounding sphere land inside the view, and the sphere touches the limiting edge; camera selection.
#include "scenes/default_camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenes/unlit_draw.h"

namespace xs::scenes {
namespace {

struct Case {
  glm::vec3 lo, hi;
  double yaw, pitch, aspect;
};

TEST(DefaultCamera, BoundingSphereFitsTheViewForSizesOffsetsOrbitsAndAspects) {
  const Case cases[] = {
      {{-1, -1, -1}, {1, 1, 1}, 0, 0, 1152.0 / 640.0}, {{0, 0, 0}, {0.01f, 0.02f, 0.005f}, 30, 20, 2.0},
      {{100, 5, -300}, {160, 9, -250}, -75, -40, 1.0}, {{-2e3f, 0, -1e3f}, {2e3f, 50, 1e3f}, 180, 89, 1.5},
      {{3, 1, -2}, {4, 2, -1}, 45, 10, 0.5},           {{-1, -1, -1}, {1, 1, 1}, 0, 0, 9.0 / 16.0}};
  for (const Case& c : cases) {
    SceneBounds bounds;
    bounds.empty = false;
    bounds.min = c.lo;
    bounds.max = c.hi;
    const SceneCamera camera = OrbitCamera(bounds, c.yaw, c.pitch, c.aspect);
    const core::Expected<glm::mat4> clip = ClipFromWorld(camera, static_cast<float>(c.aspect));
    ASSERT_TRUE(clip) << clip.error().message;
    const glm::dvec3 centre = (glm::dvec3(c.lo) + glm::dvec3(c.hi)) * 0.5;
    const double r = glm::length(glm::dvec3(c.hi) - glm::dvec3(c.lo)) * 0.5;
    double max_x = 0.0, max_y = 0.0;
    constexpr int kPoints = 4000;  // a Fibonacci sphere
    for (int i = 0; i < kPoints; ++i) {
      const double y = 1.0 - 2.0 * (i + 0.5) / kPoints, s = std::sqrt(1.0 - y * y);
      const double a = i * std::numbers::pi * (3.0 - std::sqrt(5.0));
      const glm::dvec3 p = centre + r * glm::dvec3(s * std::cos(a), y, s * std::sin(a));
      const glm::dvec4 q = glm::dmat4(*clip) * glm::dvec4(p, 1.0);
      ASSERT_GT(q.w, 0.0);
      ASSERT_GE(q.z, -1e-6 * q.w) << "in front of the near plane";
      ASSERT_LE(q.z, q.w * (1.0 + 1e-6)) << "before the far plane";
      max_x = std::max(max_x, std::fabs(q.x / q.w));
      max_y = std::max(max_y, std::fabs(q.y / q.w));
    }
    EXPECT_LE(max_x, 1.0 + 1e-4) << c.aspect;
    EXPECT_LE(max_y, 1.0 + 1e-4) << c.aspect;
    EXPECT_GT(std::max(max_x, max_y), 0.97) << "the sphere fills the limiting axis";
    // Looks at the centre.
    const glm::dvec4 q = glm::dmat4(*clip) * glm::dvec4(centre, 1.0);
    EXPECT_NEAR(q.x / q.w, 0.0, 1e-4);
    EXPECT_NEAR(q.y / q.w, 0.0, 1e-4);
  }
}

TEST(DefaultCamera, ZeroOrbitAtLandscapeIsTheDefaultCamera) {
  SceneBounds bounds;
  bounds.empty = false;
  bounds.min = {-1, 0, -3};
  bounds.max = {2, 1, 0};
  const SceneCamera a = OrbitCamera(bounds, 0.0, 0.0, 1.8), b = DefaultCamera(bounds);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.forward, b.forward);
  EXPECT_EQ(a.up, b.up);
  EXPECT_EQ(a.znear_m, b.znear_m);
  EXPECT_EQ(a.zfar_m, b.zfar_m);
}

TEST(DefaultCamera, OrbitYawNinetyLooksAlongMinusX) {
  const SceneCamera camera = OrbitCamera(SceneBounds{}, 90.0, 0.0, 1.0);
  EXPECT_NEAR(camera.forward.x, -1.0f, 1e-6f);
  EXPECT_NEAR(camera.position.x, 1.0 / std::sin(std::numbers::pi / 8.0), 1e-5);
}

TEST(DefaultCamera, SelectsByIndexOrNameAndListsOtherwise) {
  Scene scene;
  SceneCamera a, b;
  a.name = "front";
  a.position = {0, 0, 5};
  b.name = "top";
  b.position = {0, 9, 0};
  scene.cameras = {a, b};
  EXPECT_EQ(SelectSceneCamera(scene, "1")->position, b.position);
  EXPECT_EQ(SelectSceneCamera(scene, "0")->position, a.position);
  EXPECT_EQ(SelectSceneCamera(scene, "top")->position, b.position);
  const core::Expected<SceneCamera> bad = SelectSceneCamera(scene, "2");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("1 'top'"), std::string::npos) << bad.error().message;
  EXPECT_FALSE(SelectSceneCamera(Scene{}, "0"));
}

}  // namespace
}  // namespace xs::scenes
