// SkyBackgroundShader (sky_background_shader.h): the per-pixel view ray of a D3D perspective camera (built
// here exactly as scenes/unlit_draw.cpp ClipFromWorld builds it: right-handed view, clip z in [0, w]) is
// checked against a ray computed independently from the camera's basis and field of view: the centre of an
// odd-sized target looks along the camera's forward, mirrored pixels see a mirror-symmetric sky, every
// pixel's radiance is SkyEvaluator's along that ray times radiance_scale, the sun's disk appears on exactly
// the pixels whose ray lies within its angular radius (and never below the horizon), exposure multiplies in
// binary32, orthographic cameras use one ray, and Shade through the Renderer reads the pixel centres.
#include "shaders_cpp/pixel/sky_background_shader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "raster/renderer.h"
#include "shaders_cpp/math/sky_map.h"
#include "shaders_cpp/math/sun_disk.h"

namespace xs::shaders {
namespace {

struct Camera {
  glm::vec3 position{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float yfov_rad = 0.9f;
  float znear_m = 0.1f;  // infinite far plane
};

// scenes/unlit_draw.cpp ViewFromWorld and ClipFromView (perspective, zfar = 0), in binary32 as there.
glm::mat4 ClipFromWorld(const Camera& camera, float aspect) {
  const glm::vec3 f = glm::normalize(camera.forward);
  const glm::vec3 s = glm::normalize(glm::cross(f, camera.up));
  const glm::vec3 u = glm::cross(s, f);
  glm::mat4 view(1.0f);
  view[0][0] = s.x, view[1][0] = s.y, view[2][0] = s.z;
  view[0][1] = u.x, view[1][1] = u.y, view[2][1] = u.z;
  view[0][2] = -f.x, view[1][2] = -f.y, view[2][2] = -f.z;
  view[3][0] = -glm::dot(s, camera.position);
  view[3][1] = -glm::dot(u, camera.position);
  view[3][2] = glm::dot(f, camera.position);
  const float scale_y = static_cast<float>(1.0 / std::tan(0.5 * static_cast<double>(camera.yfov_rad)));
  glm::mat4 clip(0.0f);
  clip[0][0] = scale_y / aspect;
  clip[1][1] = scale_y;
  clip[2][3] = -1.0f;
  clip[2][2] = -1.0f;
  clip[3][2] = -camera.znear_m;
  return clip * view;
}

// The ray through window point (x_px, y_px) from the camera's basis: NDC (2x/W - 1, 1 - 2y/H) scaled by the
// half extents of the image plane at distance 1 along forward.
glm::dvec3 ExpectedRay(const Camera& camera, uint32_t width, uint32_t height, double x_px, double y_px) {
  const glm::dvec3 f = glm::normalize(glm::dvec3(camera.forward));
  const glm::dvec3 s = glm::normalize(glm::cross(f, glm::dvec3(camera.up)));
  const glm::dvec3 u = glm::cross(s, f);
  const double aspect = static_cast<double>(width) / height;
  const double tan_half = std::tan(0.5 * static_cast<double>(camera.yfov_rad));
  const double nx = 2.0 * x_px / width - 1.0, ny = 1.0 - 2.0 * y_px / height;
  return glm::normalize(f + s * (nx * tan_half * aspect) + u * (ny * tan_half));
}

SkyBackgroundShader MakeShader(const SkyMapParams& sky, const Camera& camera, uint32_t width,
                               uint32_t height) {
  const glm::mat4 clip = ClipFromWorld(camera, static_cast<float>(width) / static_cast<float>(height));
  return SkyBackgroundShader(sky, glm::inverse(glm::dmat4(clip)), width, height);
}

void ExpectClose(const glm::vec3& got, const glm::dvec3& expected, double relative, const std::string& what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(got[c], expected[c], relative * std::fabs(expected[c]) + 1e-30) << what << " channel " << c;
}

constexpr uint32_t kW = 33, kH = 21;  // odd: a pixel centre at the image centre

Camera TiltedCamera() {
  Camera camera;
  camera.position = {10.0f, 5.0f, -3.0f};
  camera.forward = glm::normalize(glm::vec3(0.3f, 0.35f, 1.0f));
  return camera;
}

void ExpectSkyAlongCameraRays(const Camera& camera);

Camera FarCamera() {  // 2.6 km from the origin: the binary32 matrix's translation rounds by ~1e-4 m
  Camera camera = TiltedCamera();
  camera.position = {1500.0f, 40.0f, -2200.0f};
  camera.forward = glm::normalize(glm::vec3(-0.6f, 0.2f, 0.5f));
  return camera;
}

TEST(SkyBackground, EveryPixelSeesTheSkyAlongItsCameraRay) {
  for (const Camera& camera : {TiltedCamera(), FarCamera()}) {
    ExpectSkyAlongCameraRays(camera);
  }
}

void ExpectSkyAlongCameraRays(const Camera& camera) {
  const SkyMapParams sky;  // Preetham, sun at 45 degrees towards +Z
  const SkyEvaluator evaluator(sky);
  SkyBackgroundShader shader = MakeShader(sky, camera, kW, kH);
  shader.radiance_scale = 0.25;
  const std::string where =
      "eye " + std::to_string(camera.position.x) + "," + std::to_string(camera.position.z);
  // The centre pixel looks along forward.
  const glm::dvec3 centre = ExpectedRay(camera, kW, kH, kW / 2.0, kH / 2.0);
  EXPECT_NEAR(glm::length(centre - glm::dvec3(camera.forward)), 0.0, 1e-7);
  ExpectClose(shader.PixelRadiance(kW / 2.0f, kH / 2.0f),
              evaluator.RadianceRgb(glm::dvec3(camera.forward)) * 0.25, 1e-6, where + " centre");
  // Every pixel: the radiance along the independently computed ray (the sky's gradient turns a ray error of
  // 1e-6 rad into about that relative error, a twentieth of a pixel's angle into about 1e-3).
  double spread = 0.0, worst = 0.0;
  const glm::vec3 corner = shader.PixelRadiance(0.5f, 0.5f);
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const glm::dvec3 expected = evaluator.RadianceRgb(ExpectedRay(camera, kW, kH, px, py)) * 0.25;
      const glm::vec3 got = shader.PixelRadiance(static_cast<float>(px), static_cast<float>(py));
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(got[c] - expected[c]) / expected[c]);
      spread = std::max(spread, static_cast<double>(std::fabs(got.g - corner.g) / corner.g));
    }
  EXPECT_LE(worst, 1e-6) << where;
  // Not vacuous: the sky varies by much more than the tolerance across the image.
  EXPECT_GT(spread, 0.05) << where;
}

TEST(SkyBackground, MirroredPixelsSeeAMirrorSymmetricSky) {
  // Camera looking along +Z at the horizon, with the sun in the y-z plane: the sky is symmetric in x -> -x.
  SkyMapParams sky;
  sky.ground_rgb_kcd_m2 = {0.5, 0.25, 0.125};
  Camera camera;
  camera.forward = {0.0f, 0.0f, 1.0f};
  for (uint32_t width : {32u, 33u}) {
    const SkyBackgroundShader shader = MakeShader(sky, camera, width, kH);
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < width / 2; ++x) {
        const glm::vec3 left =
            shader.PixelRadiance(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        const glm::vec3 right =
            shader.PixelRadiance(static_cast<float>(width - 1 - x) + 0.5f, static_cast<float>(y) + 0.5f);
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(left[c], right[c], 1e-6f * left[c]) << width << " pixel " << x << "," << y;
      }
    // Rows below the centre look at the ground, rows above at the sky.
    EXPECT_EQ(shader.PixelRadiance(0.5f, static_cast<float>(kH) - 0.5f),
              glm::vec3(glm::dvec3(0.5, 0.25, 0.125) * sky.scene_radiance_per_kcd_m2));
    EXPECT_NE(shader.PixelRadiance(0.5f, 0.5f), shader.PixelRadiance(0.5f, static_cast<float>(kH) - 0.5f));
  }
}

TEST(SkyBackground, SunDiskOnExactlyThePixelsWithinItsRadiusAndAboveTheHorizon) {
  const SkyMapParams sky;
  Camera camera = TiltedCamera();
  constexpr uint32_t kSize = 41;
  SunDisk disk;
  disk.angular_radius_rad = 0.06;  // a few pixels across at this field of view
  disk.luminance_kcd_m2 = 1e4;
  disk.rgb_tint = {1.2, 0.95, 0.8};
  // Cases: the sun near the middle of the image; the sun straddling the horizon (camera looking at it).
  struct Case {
    const char* name;
    glm::vec3 forward;
    glm::dvec3 sun;
  };
  const Case cases[] = {
      {"sun in view", camera.forward, ExpectedRay(camera, kSize, kSize, 17.3, 23.8)},
      {"sun on the horizon", glm::vec3(0.0f, 0.0f, 1.0f), glm::normalize(glm::dvec3(0.1, 0.01, 1.0))},
  };
  for (const Case& c : cases) {
    camera.forward = c.forward;
    SkyBackgroundShader plain = MakeShader(sky, camera, kSize, kSize);
    plain.radiance_scale = 0.5;
    SkyBackgroundShader with_sun = plain;
    with_sun.sun_disk = disk;
    with_sun.sun_direction = c.sun;
    uint32_t inside = 0, below = 0;
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const glm::dvec3 ray = ExpectedRay(camera, kSize, kSize, px, py);
        const double angle = AngleBetweenRad(ray, c.sun);
        if (std::fabs(angle - disk.angular_radius_rad) < 1e-6) continue;  // on the edge: either is right
        const bool expect_sun = angle < disk.angular_radius_rad && ray.y >= 0.0;
        inside += expect_sun;
        below += angle < disk.angular_radius_rad && ray.y < 0.0;
        const glm::vec3 a = with_sun.PixelRadiance(static_cast<float>(px), static_cast<float>(py));
        const glm::vec3 b = plain.PixelRadiance(static_cast<float>(px), static_cast<float>(py));
        const glm::dvec3 sun =
            expect_sun ? disk.luminance_kcd_m2 * disk.rgb_tint * sky.scene_radiance_per_kcd_m2 * 0.5
                       : glm::dvec3(0.0);
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(static_cast<double>(a[k]) - b[k], sun[k], 1e-6 * (a[k] + sun[k]))
              << c.name << " pixel " << x << "," << y << " angle " << angle;
      }
    EXPECT_GT(inside, 10u) << c.name;
    if (c.sun.y < disk.angular_radius_rad) {
      EXPECT_GT(below, 3u) << c.name << ": the disk's lower part is hidden";
    }
  }
}

TEST(SkyBackground, ShadeMultipliesByExposureInBinary32AndWritesAlphaOne) {
  const SkyMapParams sky;
  SkyBackgroundShader shader = MakeShader(sky, TiltedCamera(), kW, kH);
  raster::PixelInputs in{};
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    in.x_px[lane] = 3.5f + static_cast<float>(raster::LaneX(lane)) * 7.0f;
    in.y_px[lane] = 1.5f + static_cast<float>(raster::LaneY(lane)) * 5.0f;
  }
  in.live_mask = 0xFFFFu & ~0x0100u;  // lane 8 is a helper
  for (float exposure : {1.0f, 2.0f, 0.37f, 1e-3f}) {
    shader.exposure = exposure;
    raster::PixelOutputs out{};
    for (int c = 0; c < 4; ++c)
      for (int lane = 0; lane < raster::kBlockLanes; ++lane) out.color[0][c][lane] = -1.0f;
    shader.Shade(in, out);
    for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
      if (lane == 8) {
        for (int c = 0; c < 4; ++c) EXPECT_EQ(out.color[0][c][lane], 0.0f);
        continue;
      }
      const glm::vec3 expected = shader.PixelRadiance(in.x_px[lane], in.y_px[lane]) * exposure;
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(out.color[0][c][lane], expected[c]) << exposure << " lane " << lane;
      EXPECT_EQ(out.color[0][3][lane], 1.0f);
      if (exposure == 2.0f) {
        const glm::vec3 unexposed = shader.PixelRadiance(in.x_px[lane], in.y_px[lane]);
        EXPECT_EQ(out.color[0][0][lane], 2.0f * unexposed.r);
      }
    }
  }
  // The radiance itself is double rounded once: radiance_scale is applied before the rounding.
  shader.radiance_scale = 3.0;
  const SkyEvaluator evaluator(sky);
  const glm::dvec3 ray = ExpectedRay(TiltedCamera(), kW, kH, kW / 2.0, kH / 2.0);
  ExpectClose(shader.PixelRadiance(kW / 2.0f, kH / 2.0f), evaluator.RadianceRgb(ray) * 3.0, 1e-6, "scale 3");
}

TEST(SkyBackground, OrthographicUsesTheForwardRayEverywhere) {
  const SkyMapParams sky;
  SkyBackgroundShader shader = MakeShader(sky, TiltedCamera(), kW, kH);
  shader.orthographic = true;
  shader.forward = glm::dvec3(0.2, 0.5, -0.4);  // need not be unit
  shader.radiance_scale = 3.0;
  // The same ray for every pixel; the double radiance times radiance_scale, rounded to binary32 once.
  const glm::dvec3 ray = shader.forward / glm::length(shader.forward);
  const glm::vec3 expected(SkyEvaluator(sky).RadianceRgb(ray) * 3.0);
  for (float x : {0.5f, 16.5f, 32.5f})
    for (float y : {0.5f, 20.5f}) EXPECT_EQ(shader.PixelRadiance(x, y), expected);
}

// Through the Renderer: a full-screen draw into k_32_32_FLOAT (r and g stored exactly) holds, at pixel (i,
// j), the shader's value for the pixel centre (i + 1/2, j + 1/2).
TEST(SkyBackground, ThroughTheRendererEachPixelHoldsItsCentreRay) {
  const SkyMapParams sky;
  SkyBackgroundShader shader = MakeShader(sky, TiltedCamera(), kW, kH);
  shader.exposure = 1e-3f;
  raster::Renderer renderer;
  raster::TargetSetup setup;
  setup.width_px = kW;
  setup.height_px = kH;
  setup.colors.push_back({formats::ColorFormat::k_32_32_FLOAT, 0});
  ASSERT_TRUE(renderer.BeginPass(setup).has_value());
  const std::vector<raster::Vec4> clip = {
      {-1.0f, 1.0f, 0.5f, 1.0f}, {3.0f, 1.0f, 0.5f, 1.0f}, {-1.0f, -3.0f, 0.5f, 1.0f}};
  raster::DrawCall draw;
  draw.vertex_count = 3;
  draw.vertex_stage = [&clip](uint32_t i, raster::VertexOutput& out) { out.position = clip[i]; };
  draw.pixel_shader = &shader;
  ASSERT_TRUE(renderer.Draw(draw).has_value());
  const raster::PassOutput frame = renderer.EndPass();
  const raster::SurfaceImage& image = frame.colors[0];
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const glm::vec3 expected =
          shader.PixelRadiance(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f) * shader.exposure;
      const uint32_t w = image.WordIndex(x, y, 0);
      ASSERT_EQ(image.words[w], std::bit_cast<uint32_t>(expected.r)) << x << "," << y;
      ASSERT_EQ(image.words[w + 1], std::bit_cast<uint32_t>(expected.g)) << x << "," << y;
    }
}

}  // namespace
}  // namespace xs::shaders
