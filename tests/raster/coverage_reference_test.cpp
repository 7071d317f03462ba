// Per-sample coverage of the Renderer against a slow reference rasteriser written here with exact integer
// arithmetic: its own snapping of the window coordinate (a binary32) to 1/16 px with round-half-to-even
// (from the float's exact significand and exponent, not SnapToGrid), its own int64 edge functions with the
// Direct3D top-left rule (docs/evidence/xenos.md §5; raster/setup.h), tested at the pixel centre + the sample
// offsets of SampleOffsets for 1x/2x/4x. Thousands of random triangles (tiny, slivers, large, odd sub-pixel
// positions, exact rounding ties, edges through sample points, both windings), fast and reference mode.
// Triangles that need clipping are compared with analytic coverage computed in double, except within 1 px
// of an edge (the clipped vertices are computed in float by the renderer).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {
namespace {

using test::ClipFromWindow;
using test::MakeClipDraw;
using test::SingleTarget;

constexpr uint32_t kSize = 64;  // target width = height

// --- The reference -----------------------------------------------------------------------------------

// round-half-to-even(v * 16) for a finite binary32 v, exactly: v = ±m * 2^e with m < 2^24 an integer, so
// v * 16 = ±m * 2^(e+4); for a negative exponent the quotient and remainder of m by 2^-(e+4) decide.
int64_t ReferenceSnap16(float v) {
  const uint32_t bits = std::bit_cast<uint32_t>(v);
  const bool negative = (bits >> 31) != 0;
  const int32_t biased_exponent = static_cast<int32_t>((bits >> 23) & 0xFFu);
  EXPECT_NE(biased_exponent, 255) << "non-finite coordinate";
  uint64_t m = bits & 0x7FFFFFu;
  int32_t e = -149;  // denormal
  if (biased_exponent != 0) {
    m |= 0x800000u;
    e = biased_exponent - 150;
  }
  const int32_t shift = e + 4;
  uint64_t q = 0;
  if (shift >= 0) {
    EXPECT_LT(shift, 36) << "coordinate too large for the reference";
    q = m << shift;
  } else if (-shift <= 40) {
    const int32_t r = -shift;
    const uint64_t floor_q = m >> r;
    const uint64_t remainder = m & ((uint64_t{1} << r) - 1u);
    const uint64_t half = uint64_t{1} << (r - 1);
    q = floor_q + ((remainder > half || (remainder == half && (floor_q & 1u) != 0)) ? 1u : 0u);
  }  // else |v * 16| < 2^-16: rounds to 0
  const auto signed_q = static_cast<int64_t>(q);
  return negative ? -signed_q : signed_q;
}

// Whether v * 16 lies exactly halfway between two integers (a rounding tie).
bool IsSnapTie(float v) {
  const double scaled = static_cast<double>(v) * 16.0;  // exact
  return scaled - std::floor(scaled) == 0.5;
}

// The window coordinate the renderer computes from a clip position with w = 1 and the full-target viewport,
// as documented (raster_test_util.h ClipFromWindow; setup.h: D3D9 pixel centres add 0.5): binary32 ops in
// this order. For the dyadic coordinates most tests use, every step is exact.
std::array<float, 2> WindowFromClip(const Vec4& p, uint32_t width, uint32_t height) {
  const float x = (p[0] * 0.5f + 0.5f) * static_cast<float>(width) + 0.5f;
  const float y = (0.5f - p[1] * 0.5f) * static_cast<float>(height) + 0.5f;
  return {x, y};
}

struct FixedPoint {
  int64_t x, y;
};

struct ReferenceStats {
  uint64_t covered = 0;          // samples covered
  uint64_t on_edge = 0;          // samples exactly on an edge line of a non-degenerate triangle
  uint64_t on_edge_covered = 0;  // ... of which the top-left rule included
  uint64_t ties = 0;             // coordinates that were exact rounding ties
  uint64_t degenerate = 0;       // zero-area triangles after snapping
};

// Twice the signed area of (a, b, p) in (1/16 px)^2; positive when p is to the right of a->b on a y-down
// screen, i.e. the triangle a, b, p is clockwise. |coordinates| < 2^24 keeps the products below 2^50.
int64_t Orient(const FixedPoint& a, const FixedPoint& b, const FixedPoint& p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// coverage[(y * W + x) * S + s] = 1 if the sample is covered.
void ReferenceCoverage(std::array<FixedPoint, 3> v, uint32_t width, uint32_t height,
                       const std::vector<SampleOffset>& offsets, std::vector<uint8_t>& coverage,
                       ReferenceStats& stats) {
  const uint32_t samples = static_cast<uint32_t>(offsets.size());
  coverage.assign(static_cast<std::size_t>(width) * height * samples, 0);
  for (const FixedPoint& p : v) {
    EXPECT_LT(std::llabs(p.x), int64_t{1} << 24);
    EXPECT_LT(std::llabs(p.y), int64_t{1} << 24);
  }
  int64_t area2 = Orient(v[0], v[1], v[2]);
  if (area2 == 0) {
    ++stats.degenerate;
    return;  // Direct3D draws nothing for zero-area triangles
  }
  if (area2 < 0) std::swap(v[1], v[2]);  // make it clockwise; coverage does not depend on the winding
  // Edge k goes from v[k] to v[k+1]. On a y-down screen, a clockwise triangle's interior is to the right of
  // every edge; a top edge is horizontal with the interior below (dx > 0), a left edge goes up (dy < 0).
  std::array<bool, 3> top_left{};
  for (int k = 0; k < 3; ++k) {
    const FixedPoint& a = v[k];
    const FixedPoint& b = v[(k + 1) % 3];
    const int64_t dx = b.x - a.x, dy = b.y - a.y;
    top_left[k] = dy < 0 || (dy == 0 && dx > 0);
  }
  int64_t min_x = v[0].x, max_x = v[0].x, min_y = v[0].y, max_y = v[0].y;
  for (const FixedPoint& p : v) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      for (uint32_t s = 0; s < samples; ++s) {
        const FixedPoint p{int64_t{x} * 16 + 8 + offsets[s].x, int64_t{y} * 16 + 8 + offsets[s].y};
        if (p.x < min_x || p.x > max_x || p.y < min_y || p.y > max_y) continue;
        bool inside = true, edge = false;
        for (int k = 0; k < 3 && inside; ++k) {
          const int64_t o = Orient(v[k], v[(k + 1) % 3], p);
          if (o < 0) inside = false;
          if (o == 0) {
            edge = true;
            if (!top_left[k]) inside = false;
          }
        }
        if (edge) {
          // Count only samples on an edge and inside the other two half-planes.
          bool others = true;
          for (int k = 0; k < 3; ++k) others &= Orient(v[k], v[(k + 1) % 3], p) >= 0;
          if (others) {
            ++stats.on_edge;
            if (inside) ++stats.on_edge_covered;
          }
        }
        if (inside) {
          coverage[(static_cast<std::size_t>(y) * width + x) * samples + s] = 1;
          ++stats.covered;
        }
      }
    }
  }
}

// --- Random triangles (window px, dyadic: multiples of 2^-8, so every float step is exact) ---------------

enum class Shape : uint8_t { kTiny, kSliver, kLarge, kMedium, kTies, kGridEdges, kAxisAligned, kCount };

float Dyadic(double v, double grid) { return static_cast<float>(std::round(v * grid) / grid); }

std::array<std::array<float, 2>, 3> RandomWindowTriangle(std::mt19937& rng, Shape shape) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const auto uni = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  std::array<std::array<float, 2>, 3> t{};
  switch (shape) {
    case Shape::kTiny: {  // sub-pixel: inside a 3x3 px box, often covering no sample at all
      const double cx = uni(-2, 66), cy = uni(-2, 66), r = uni(0.05, 1.5);
      for (auto& p : t) p = {Dyadic(cx + uni(-r, r), 256), Dyadic(cy + uni(-r, r), 256)};
      break;
    }
    case Shape::kSliver: {  // long and thin: C within 0.3 px of the segment AB (or exactly on it)
      const double ax = uni(-20, 84), ay = uni(-20, 84), bx = uni(-20, 84), by = uni(-20, 84);
      const double f = uni(0, 1), len = std::hypot(bx - ax, by - ay) + 1e-9;
      const double off = u01(rng) < 0.1 ? 0.0 : uni(-0.3, 0.3);
      const double cx = ax + f * (bx - ax) - off * (by - ay) / len,
                   cy = ay + f * (by - ay) + off * (bx - ax) / len;
      t = {{{Dyadic(ax, 256), Dyadic(ay, 256)},
            {Dyadic(bx, 256), Dyadic(by, 256)},
            {Dyadic(cx, 256), Dyadic(cy, 256)}}};
      break;
    }
    case Shape::kLarge:  // well past the target on every side, inside the guard band
      for (auto& p : t) p = {Dyadic(uni(-300, 364), 256), Dyadic(uni(-300, 364), 256)};
      break;
    case Shape::kMedium:
      for (auto& p : t) p = {Dyadic(uni(-10, 74), 256), Dyadic(uni(-10, 74), 256)};
      break;
    case Shape::kTies:  // odd multiples of 1/32 px: every coordinate is an exact rounding tie
      for (auto& p : t) {
        p = {static_cast<float>(2 * std::floor(uni(-160, 1184)) + 1) / 32.0f,
             static_cast<float>(2 * std::floor(uni(-160, 1184)) + 1) / 32.0f};
      }
      break;
    case Shape::kGridEdges:  // on the 1/16 grid near sample positions: many samples exactly on edges
      for (auto& p : t) {
        p = {static_cast<float>(std::floor(uni(-16, 16 * 20))) / 16.0f,
             static_cast<float>(std::floor(uni(-16, 16 * 20))) / 16.0f};
      }
      break;
    case Shape::kAxisAligned: {  // a right triangle with horizontal and vertical edges through sample rows
      const auto coord = [&] {
        return static_cast<float>(std::floor(uni(-2, 40)) +
                                  (u01(rng) < 0.5 ? 0.5 : 0.125 * std::floor(uni(0, 8))));
      };
      const float x0 = coord(), y0 = coord(), x1 = coord(), y1 = coord();
      t = {{{x0, y0}, {x1, y0}, {x0, y1}}};
      break;
    }
    case Shape::kCount:
      break;
  }
  if (u01(rng) < 0.5) std::swap(t[1], t[2]);  // both windings
  return t;
}

struct CoverageConfig {
  formats::MsaaSamples msaa;
  bool reference;
  int bin_tile_px;
  SamplePattern pattern = SamplePattern::kD3D10Standard;
};

std::string ConfigName(const CoverageConfig& c) {
  return std::string(formats::MsaaName(c.msaa)) + (c.reference ? " reference" : " fast") + " bin " +
         std::to_string(c.bin_tile_px) + (c.pattern == SamplePattern::kCentered ? " centered" : "");
}

// Colour of triangle i: never the background (0).
Vec4 TriangleColor(uint32_t i) {
  return {static_cast<float>(1 + i % 251) / 255.0f, static_cast<float>(1 + (i / 251) % 251) / 255.0f, 0.5f,
          1.0f};
}

// Renders each triangle in its own frame and compares every sample with the reference; returns the
// number of mismatching triangles.
uint32_t CompareTriangles(const CoverageConfig& config, const std::vector<std::array<Vec4, 3>>& triangles,
                          ReferenceStats& stats) {
  RendererOptions options;
  options.reference = config.reference;
  options.bin_tile_px = config.bin_tile_px;
  options.sample_pattern = config.pattern;
  Renderer renderer(options);
  const std::vector<SampleOffset> offsets = SampleOffsets(config.msaa, config.pattern);
  const TargetSetup setup = SingleTarget(kSize, kSize, formats::ColorFormat::k_8_8_8_8, config.msaa);
  std::vector<uint8_t> coverage;
  uint32_t bad_triangles = 0;
  for (uint32_t i = 0; i < triangles.size(); ++i) {
    const std::vector<Vec4> positions(triangles[i].begin(), triangles[i].end());
    std::array<FixedPoint, 3> fixed{};
    for (int k = 0; k < 3; ++k) {
      const std::array<float, 2> window = WindowFromClip(positions[k], kSize, kSize);
      fixed[k] = {ReferenceSnap16(window[0]), ReferenceSnap16(window[1])};
      stats.ties += (IsSnapTie(window[0]) ? 1u : 0u) + (IsSnapTie(window[1]) ? 1u : 0u);
    }
    ReferenceCoverage(fixed, kSize, kSize, offsets, coverage, stats);

    const ConstantColorShader shader(TriangleColor(i));
    const uint32_t color_bits = formats::EncodePixel(formats::ColorFormat::k_8_8_8_8, TriangleColor(i)).lo;
    EXPECT_TRUE(renderer.BeginPass(setup).has_value());
    EXPECT_TRUE(renderer.ClearColor(0, {0u, 0u}).has_value());
    const auto drawn = renderer.Draw(MakeClipDraw(positions, &shader));
    EXPECT_TRUE(drawn.has_value());
    const PassOutput frame = renderer.EndPass();
    const SurfaceImage& image = frame.colors[0];
    uint32_t wrong = 0;
    std::string first;
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x)
        for (uint32_t s = 0; s < image.samples; ++s) {
          const bool expected = coverage[(static_cast<std::size_t>(y) * kSize + x) * image.samples + s] != 0;
          const uint32_t word = image.words[image.WordIndex(x, y, s)];
          const bool ok = expected ? word == color_bits : word == 0u;
          if (!ok && wrong++ == 0) {
            char buffer[160];
            std::snprintf(buffer, sizeof buffer, "pixel (%u,%u) sample %u: expected %s, got 0x%08x", x, y, s,
                          expected ? "covered" : "not covered", word);
            first = buffer;
          }
        }
    if (wrong != 0 && bad_triangles++ < 5) {
      std::string vertices;
      for (int k = 0; k < 3; ++k) {
        const std::array<float, 2> w = WindowFromClip(positions[k], kSize, kSize);
        char buffer[160];
        std::snprintf(buffer, sizeof buffer, " (%.9g, %.9g)->(%lld, %lld)/16", static_cast<double>(w[0]),
                      static_cast<double>(w[1]), static_cast<long long>(fixed[k].x),
                      static_cast<long long>(fixed[k].y));
        vertices += buffer;
      }
      ADD_FAILURE() << ConfigName(config) << " triangle " << i << ":" << vertices << ": " << wrong
                    << " samples differ; first " << first;
    }
  }
  return bad_triangles;
}

std::vector<std::array<Vec4, 3>> DyadicTriangles(uint32_t seed, uint32_t count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> z(0.0f, 1.0f);
  std::vector<std::array<Vec4, 3>> triangles;
  for (uint32_t i = 0; i < count; ++i) {
    const auto shape = static_cast<Shape>(i % static_cast<uint32_t>(Shape::kCount));
    const auto window = RandomWindowTriangle(rng, shape);
    std::array<Vec4, 3> t{};
    for (int k = 0; k < 3; ++k) {
      t[k] = ClipFromWindow(window[k][0], window[k][1], z(rng), kSize, kSize);
      // The round trip window -> clip -> window is exact for these dyadic coordinates.
      const std::array<float, 2> back = WindowFromClip(t[k], kSize, kSize);
      EXPECT_EQ(back[0], window[k][0]);
      EXPECT_EQ(back[1], window[k][1]);
    }
    triangles.push_back(t);
  }
  return triangles;
}

const CoverageConfig kConfigs[] = {
    {formats::MsaaSamples::k1x, false, 16}, {formats::MsaaSamples::k1x, true, 64},
    {formats::MsaaSamples::k2x, false, 32}, {formats::MsaaSamples::k2x, true, 16},
    {formats::MsaaSamples::k4x, false, 64}, {formats::MsaaSamples::k4x, true, 32},
};

TEST(CoverageReference, RandomDyadicTrianglesMatchEverySample) {
  constexpr uint32_t kTriangles = 2000;
  for (const CoverageConfig& config : kConfigs) {
    const auto triangles = DyadicTriangles(1234u + static_cast<uint32_t>(config.msaa), kTriangles);
    ReferenceStats stats;
    EXPECT_EQ(CompareTriangles(config, triangles, stats), 0u) << ConfigName(config);
    // The sample set must exercise what it claims to: coverage, exact ties and the top-left rule both ways.
    EXPECT_GT(stats.covered, 100000u) << ConfigName(config);
    EXPECT_GT(stats.ties, 500u) << ConfigName(config);
    EXPECT_GT(stats.on_edge, 500u) << ConfigName(config);
    EXPECT_GT(stats.on_edge_covered, 100u) << ConfigName(config);
    EXPECT_LT(stats.on_edge_covered, stats.on_edge) << ConfigName(config);
    EXPECT_GT(stats.degenerate, 0u) << ConfigName(config);
  }
}

TEST(CoverageReference, CenteredSamplePatternMatches) {
  const auto triangles = DyadicTriangles(99u, 400);
  for (bool reference : {false, true}) {
    ReferenceStats stats;
    EXPECT_EQ(CompareTriangles({formats::MsaaSamples::k4x, reference, 32, SamplePattern::kCentered},
                               triangles, stats),
              0u);
  }
}

// Non-dyadic floats straight in clip space: the window coordinate is then rounded by the documented binary32
// viewport transform (WindowFromClip), and the reference snaps that float exactly.
TEST(CoverageReference, ArbitraryFloatClipCoordinatesMatch) {
  std::mt19937 rng(4321);
  std::uniform_real_distribution<float> ndc(-1.3f, 1.3f), z(0.0f, 1.0f), small(-0.04f, 0.04f);
  std::vector<std::array<Vec4, 3>> triangles;
  for (int i = 0; i < 600; ++i) {
    std::array<Vec4, 3> t{};
    const float cx = ndc(rng), cy = ndc(rng);
    for (auto& p : t) {
      p = i % 2 == 0 ? Vec4{ndc(rng), ndc(rng), z(rng), 1.0f}
                     : Vec4{cx + small(rng), cy + small(rng), z(rng), 1.0f};
    }
    triangles.push_back(t);
  }
  for (const CoverageConfig& config : kConfigs) {
    ReferenceStats stats;
    EXPECT_EQ(CompareTriangles(config, triangles, stats), 0u) << ConfigName(config);
  }
}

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
