// Coverage of triangles that need clipping, compared with analytic coverage computed in double: triangles
// far past the guard band, triangles crossing the near plane (no covered sample with interpolated depth
// below 0) and triangles wholly outside near/far that draw nothing. Samples within 1 px of an edge are not
// compared (the clipped vertices are computed in float by the renderer). The exact per-sample reference for
// unclipped triangles is in coverage_reference_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {
namespace {

using test::MakeClipDraw;
using test::SingleTarget;

constexpr uint32_t kSize = 64;  // target width = height

// --- Clipping: analytic references in double --------------------------------------------------------------

struct Point2 {
  double x, y;
};

// The projected visible polygon (convex, any winding) of a triangle clipped in homogeneous space to z >= 0
// and z <= w (D3D clip space), projected with the full-target viewport and D3D9 pixel centres, in double.
std::vector<Point2> AnalyticVisiblePolygon(const std::array<Vec4, 3>& triangle, uint32_t width,
                                           uint32_t height) {
  using V = std::array<double, 4>;
  std::vector<V> polygon;
  for (const Vec4& p : triangle) polygon.push_back({p[0], p[1], p[2], p[3]});
  const auto clip = [&](const auto& distance) {
    std::vector<V> out;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const V& a = polygon[i];
      const V& b = polygon[(i + 1) % polygon.size()];
      const double da = distance(a), db = distance(b);
      if (da >= 0) out.push_back(a);
      if ((da >= 0) != (db >= 0)) {
        const double t = da / (da - db);
        out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]),
                       a[3] + t * (b[3] - a[3])});
      }
    }
    polygon = out;
  };
  clip([](const V& p) { return p[2]; });          // near: z >= 0
  clip([](const V& p) { return p[3] - p[2]; });   // far: z <= w
  clip([](const V& p) { return p[3] - 1e-12; });  // w > 0 (implied by the two above unless degenerate)
  std::vector<Point2> projected;
  for (const V& p : polygon) {
    projected.push_back({(p[0] / p[3] * 0.5 + 0.5) * width + 0.5, (0.5 - p[1] / p[3] * 0.5) * height + 0.5});
  }
  return projected;
}

// Classifies a sample against a convex polygon: +1 inside, -1 outside, 0 within `margin_px` of an edge line.
int ClassifyAgainstPolygon(const std::vector<Point2>& polygon, Point2 p, double margin_px) {
  if (polygon.size() < 3) return -1;
  double area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    area += a.x * b.y - a.y * b.x;
  }
  if (area == 0) return -1;
  const double sign = area > 0 ? 1.0 : -1.0;
  bool near_edge = false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (length == 0) continue;
    const double d = sign * ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / length;
    if (d < -margin_px) return -1;
    if (d < margin_px) near_edge = true;
  }
  return near_edge ? 0 : 1;
}

// Union of the analytic polygons of several triangles: +1 inside one away from every edge, -1 outside every
// one away from their edges, 0 otherwise.
int ClassifyAgainstUnion(const std::vector<std::vector<Point2>>& polygons, Point2 p, double margin_px) {
  bool any_near = false;
  for (const auto& polygon : polygons) {
    const int c = ClassifyAgainstPolygon(polygon, p, margin_px);
    if (c > 0) return 1;
    if (c == 0) any_near = true;
  }
  return any_near ? 0 : -1;
}

struct ClipCheck {
  uint32_t checked = 0, skipped = 0, inside = 0, wrong = 0;
};

// Renders the triangles (one draw) additively (1/255 per covering triangle) and compares each sample far
// from an edge with the analytic union: inside -> exactly one triangle covered it, outside -> none.
ClipCheck CheckClippedCoverage(const std::vector<std::array<Vec4, 3>>& triangles, formats::MsaaSamples msaa,
                               bool reference, const char* what) {
  std::vector<Vec4> positions;
  std::vector<std::vector<Point2>> polygons;
  for (const auto& t : triangles) {
    positions.insert(positions.end(), t.begin(), t.end());
    polygons.push_back(AnalyticVisiblePolygon(t, kSize, kSize));
  }
  RendererOptions options;
  options.reference = reference;
  Renderer renderer(options);
  EXPECT_TRUE(
      renderer.BeginPass(SingleTarget(kSize, kSize, formats::ColorFormat::k_8_8_8_8, msaa)).has_value());
  EXPECT_TRUE(renderer.ClearColor(0, {0u, 0u}).has_value());
  const ConstantColorShader shader({1.0f / 255.0f, 0.0f, 0.0f, 1.0f});
  PipelineState state;
  state.blend[0] = AdditiveBlend();
  EXPECT_TRUE(renderer.Draw(MakeClipDraw(positions, &shader, state)).has_value());
  const PassOutput frame = renderer.EndPass();
  const SurfaceImage& image = frame.colors[0];
  const std::vector<SampleOffset> offsets = SampleOffsets(msaa, SamplePattern::kD3D10Standard);
  ClipCheck check;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x)
      for (uint32_t s = 0; s < image.samples; ++s) {
        const Point2 p{x + 0.5 + offsets[s].x / 16.0, y + 0.5 + offsets[s].y / 16.0};
        const int c = ClassifyAgainstUnion(polygons, p, 1.0);
        if (c == 0) {
          ++check.skipped;
          continue;
        }
        ++check.checked;
        const uint32_t count = image.words[image.WordIndex(x, y, s)] & 0xFFu;
        const uint32_t expected = c > 0 ? 1u : 0u;
        check.inside += expected;
        if (count != expected && check.wrong++ < 5) {
          ADD_FAILURE() << what << " " << formats::MsaaName(msaa) << (reference ? " reference" : " fast")
                        << ": pixel (" << x << "," << y << ") sample " << s << " covered " << count
                        << " times, expected " << expected;
        }
      }
  return check;
}

// (a) Triangles far past the guard band (±16000 px) whose visible part is a known half-plane, wedge or
// rectangle.
TEST(ClippedCoverage, HugeTrianglesPastTheGuardBandMatchTheAnalyticShape) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const auto window_to_clip = [](double x, double y, double w) {
    // Clip position whose projection is window (x, y): ndc = ((x - 0.5) / W - 0.5) * 2, times w.
    return Vec4{static_cast<float>(((x - 0.5) / kSize - 0.5) * 2.0 * w),
                static_cast<float>((0.5 - (y - 0.5) / kSize) * 2.0 * w), static_cast<float>(0.5 * w),
                static_cast<float>(w)};
  };
  for (formats::MsaaSamples msaa : {formats::MsaaSamples::k1x, formats::MsaaSamples::k4x}) {
    for (bool reference : {false, true}) {
      uint32_t inside = 0, checked = 0;
      // A rectangle from two triangles: x from -1e6 to 1e6 px, y in [y0, y1]; its diagonal crosses the
      // target.
      for (int r = 0; r < 6; ++r) {
        const double y0 = 5 + 20 * u01(rng), y1 = y0 + 5 + 30 * u01(rng), w = r % 2 ? 1.0 : 0.5 + u01(rng);
        const Vec4 a = window_to_clip(-1e6, y0, w), b = window_to_clip(1e6, y0, w),
                   c = window_to_clip(1e6, y1, w), d = window_to_clip(-1e6, y1, w);
        const ClipCheck check =
            CheckClippedCoverage({{{a, b, c}}, {{a, c, d}}}, msaa, reference, "rectangle");
        EXPECT_EQ(check.wrong, 0u);
        inside += check.inside, checked += check.checked;
      }
      // Half-planes: one edge through the target, the other two ~1e6 px away; random direction and winding.
      for (int r = 0; r < 12; ++r) {
        const double angle = 6.283185307179586 * u01(rng), px = 8 + 48 * u01(rng), py = 8 + 48 * u01(rng);
        const double dx = std::cos(angle), dy = std::sin(angle), far = 1e6 * (1 + u01(rng));
        const double w = r % 3 == 0 ? 1.0 : 0.25 + 2 * u01(rng);
        Vec4 p0 = window_to_clip(px - far * dx, py - far * dy, w),
             p1 = window_to_clip(px + far * dx, py + far * dy, w),
             p2 = window_to_clip(px - far * dy, py + far * dx, w);
        if (r % 2) std::swap(p1, p2);
        const ClipCheck check = CheckClippedCoverage({{{p0, p1, p2}}}, msaa, reference, "half-plane");
        EXPECT_EQ(check.wrong, 0u);
        inside += check.inside, checked += check.checked;
      }
      // Wedges: two edges through the target meeting at a vertex inside it, the third far away.
      for (int r = 0; r < 12; ++r) {
        const double vx = 10 + 44 * u01(rng), vy = 10 + 44 * u01(rng), a0 = 6.283185307179586 * u01(rng);
        const double a1 = a0 + 0.3 + 2.5 * u01(rng), far = 3e5 * (1 + u01(rng));
        const Vec4 p0 = window_to_clip(vx, vy, 1.0),
                   p1 = window_to_clip(vx + far * std::cos(a0), vy + far * std::sin(a0), 1.0),
                   p2 = window_to_clip(vx + far * std::cos(a1), vy + far * std::sin(a1), 1.0);
        const ClipCheck check = CheckClippedCoverage({{{p0, p1, p2}}}, msaa, reference, "wedge");
        EXPECT_EQ(check.wrong, 0u);
        inside += check.inside, checked += check.checked;
      }
      // The whole target (a rectangle) under one enormous triangle.
      const ClipCheck all = CheckClippedCoverage(
          {{{window_to_clip(-3e6, -3e6, 1.0), window_to_clip(3e6, -3e6, 1.0), window_to_clip(0, 3e6, 1.0)}}},
          msaa, reference, "full cover");
      EXPECT_EQ(all.wrong, 0u);
      EXPECT_EQ(all.inside, kSize * kSize * formats::SampleCount(msaa));
      // Not vacuous: most samples were classified, and both inside and outside occurred.
      EXPECT_GT(inside, checked / 5);
      EXPECT_LT(inside, checked);
    }
  }
}

// Interpolated depth as colour: writes PixelInputs::z to target 0 (a 32_FLOAT target keeps it raw).
class DepthAsColorShader final : public PixelShader {
 public:
  void Shade(const PixelInputs& in, PixelOutputs& out) const override {
    for (int lane = 0; lane < kBlockLanes; ++lane) {
      out.color[0][0][lane] = in.z[lane];
      for (int c = 1; c < 4; ++c) out.color[0][c][lane] = 1.0f;
    }
  }
  bool ReadsDepth() const override { return true; }
};

// Direct3D left-handed perspective (D3DXMatrixPerspectiveFovLH): z_clip = (z_eye - n) f / (f - n), w = z_eye.
Vec4 Project(double x_eye, double y_eye, double z_eye) {
  constexpr double kNear = 0.1, kFar = 1000.0, kCot = 1.7320508075688772;  // 60 degree field of view
  return {static_cast<float>(x_eye * kCot), static_cast<float>(y_eye * kCot),
          static_cast<float>((z_eye - kNear) * kFar / (kFar - kNear)), static_cast<float>(z_eye)};
}

std::vector<std::array<Vec4, 3>> NearPlaneCrossingTriangles(uint32_t seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<std::array<Vec4, 3>> triangles;
  while (static_cast<int>(triangles.size()) < count) {
    std::array<Vec4, 3> t{};
    bool crosses = false, visible = false;
    for (auto& p : t) {
      const double z = -3 + 8 * u01(rng);  // some behind the near plane (0.1), some behind the eye
      p = Project(-4 + 8 * u01(rng), -4 + 8 * u01(rng), z);
      crosses |= p[2] < 0;
      visible |= p[2] >= 0;
    }
    if (crosses && visible) triangles.push_back(t);
  }
  return triangles;
}

// (b) Triangles crossing the near plane: no covered pixel has an interpolated depth below 0, and coverage
// matches the analytically clipped triangle away from its edges.
TEST(ClippedCoverage, NearPlaneCrossingTrianglesClipToZNonNegative) {
  const auto triangles = NearPlaneCrossingTriangles(5150, 120);
  for (bool reference : {false, true}) {
    RendererOptions options;
    options.reference = reference;
    Renderer renderer(options);
    const DepthAsColorShader shader;
    uint32_t covered_total = 0, checked_total = 0, negative_total = 0;
    float min_z = 1.0f;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      const std::vector<Vec4> positions(triangles[i].begin(), triangles[i].end());
      EXPECT_TRUE(
          renderer.BeginPass(SingleTarget(kSize, kSize, formats::ColorFormat::k_32_FLOAT)).has_value());
      constexpr uint32_t kSentinel = 0x7FC0DEADu;  // a NaN no shader output here produces
      EXPECT_TRUE(renderer.ClearColor(0, {kSentinel, 0u}).has_value());
      EXPECT_TRUE(renderer.Draw(MakeClipDraw(positions, &shader)).has_value());
      const PassOutput frame = renderer.EndPass();
      const SurfaceImage& image = frame.colors[0];
      const std::vector<Point2> polygon = AnalyticVisiblePolygon(triangles[i], kSize, kSize);
      uint32_t wrong = 0;
      for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
          const uint32_t word = image.words[image.WordIndex(x, y, 0)];
          const bool covered = word != kSentinel;
          if (covered) {
            ++covered_total;
            const float z = std::bit_cast<float>(word);
            min_z = std::min(min_z, z);
            if (!(z >= 0.0f) && negative_total++ < 5) {
              ADD_FAILURE() << (reference ? "reference" : "fast") << " triangle " << i << " pixel (" << x
                            << "," << y << ") interpolated z " << z << " < 0";
            }
          }
          const int c = ClassifyAgainstPolygon(polygon, {x + 0.5, y + 0.5}, 1.0);
          if (c == 0) continue;
          ++checked_total;
          if ((c > 0) != covered && wrong++ < 3) {
            ADD_FAILURE() << (reference ? "reference" : "fast") << " triangle " << i << " pixel (" << x << ","
                          << y << "): analytic " << (c > 0 ? "inside" : "outside") << ", rendered "
                          << (covered ? "covered" : "not covered");
          }
        }
    }
    EXPECT_EQ(negative_total, 0u);
    EXPECT_GE(min_z, 0.0f);
    EXPECT_GT(covered_total, 20000u);  // not vacuous
    EXPECT_GT(checked_total, 100000u);
  }
  // 4x: per-sample coverage of the same triangles against the analytic polygons.
  for (bool reference : {false, true}) {
    for (std::size_t i = 0; i < triangles.size(); i += 4) {
      const ClipCheck check =
          CheckClippedCoverage({triangles[i]}, formats::MsaaSamples::k4x, reference, "near plane");
      EXPECT_EQ(check.wrong, 0u) << "triangle " << i;
    }
  }
}

// (c) Triangles entirely behind the eye, in front of the near plane or beyond the far plane draw nothing,
// including the negation of a visible triangle (the same NDC after the divide, but w < 0 and z < 0).
TEST(ClippedCoverage, TrianglesOutsideNearOrFarDrawNothing) {
  std::mt19937 rng(808);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), pos(0.05f, 0.95f), w_dist(0.5f, 3.0f);
  for (int kind = 0; kind < 4; ++kind) {
    for (bool reference : {false, true}) {
      RendererOptions options;
      options.reference = reference;
      Renderer renderer(options);
      std::vector<Vec4> positions;
      for (int i = 0; i < 200; ++i) {
        for (int k = 0; k < 3; ++k) {
          const float w = w_dist(rng), x = u(rng) * w, y = u(rng) * w;
          switch (kind) {
            case 0:  // all in front of the near plane: z < 0 < w
              positions.push_back({x, y, -pos(rng) * w, w});
              break;
            case 1:  // all beyond the far plane: z > w > 0
              positions.push_back({x, y, (1.0f + pos(rng)) * w, w});
              break;
            case 2:  // behind the eye: the negation of a visible vertex (x/w, y/w, z/w all in the frustum)
              positions.push_back({-x, -y, -pos(rng) * w, -w});
              break;
            default:  // behind the eye with w < 0 and z > 0
              positions.push_back({x, y, pos(rng), -w});
              break;
          }
        }
      }
      EXPECT_TRUE(
          renderer.BeginPass(SingleTarget(kSize, kSize, formats::ColorFormat::k_8_8_8_8)).has_value());
      EXPECT_TRUE(renderer.ClearColor(0, {0u, 0u}).has_value());
      const ConstantColorShader shader({1.0f, 1.0f, 1.0f, 1.0f});
      EXPECT_TRUE(renderer.Draw(MakeClipDraw(positions, &shader)).has_value());
      const PassOutput frame = renderer.EndPass();
      uint32_t written = 0;
      for (uint32_t word : frame.colors[0].words) written += word != 0u ? 1u : 0u;
      EXPECT_EQ(written, 0u) << "kind " << kind << (reference ? " reference" : " fast");
      EXPECT_EQ(frame.stats.triangles_setup, 0u) << "kind " << kind;
      EXPECT_EQ(frame.stats.triangles_in, 200u);
    }
  }
  // Control: the un-negated "behind the eye" triangles are visible.
  std::vector<Vec4> visible = {
      {-0.5f, -0.5f, 0.5f, 1.0f}, {0.5f, -0.5f, 0.5f, 1.0f}, {0.0f, 0.5f, 0.5f, 1.0f}};
  Renderer renderer;
  EXPECT_TRUE(renderer.BeginPass(SingleTarget(kSize, kSize, formats::ColorFormat::k_8_8_8_8)).has_value());
  EXPECT_TRUE(renderer.ClearColor(0, {0u, 0u}).has_value());
  const ConstantColorShader shader({1.0f, 1.0f, 1.0f, 1.0f});
  EXPECT_TRUE(renderer.Draw(MakeClipDraw(visible, &shader)).has_value());
  for (Vec4& p : visible)
    for (float& c : p) c = -c;
  EXPECT_TRUE(renderer.Draw(MakeClipDraw(visible, &shader)).has_value());
  const PassOutput frame = renderer.EndPass();
  uint32_t written = 0;
  for (uint32_t word : frame.colors[0].words) written += word != 0u ? 1u : 0u;
  EXPECT_GT(written, 400u);
  EXPECT_EQ(frame.stats.triangles_setup, 1u);
}

}  // namespace
}  // namespace xs::raster
