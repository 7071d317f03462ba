// Per-sample coverage of the Renderer against a slow reference rasteriser written here with exact integer
// arithmetic: its own snapping of the window coordinate (a binary32) to 1/16 px with round-half-to-even
// (from the float's exact significand and exponent, not SnapToGrid), its own int64 edge functions with the
// Direct3D top-left rule (docs/evidence/xenos.md §5; raster/setup.h), tested at the pixel centre + the sample
// offsets of SampleOffsets for 1x/2x/4x. Thousands of random triangles (tiny, slivers, large, odd sub-pixel
// positions, exact rounding ties, edges through sample points, both windings), fast and reference mode.
// Triangles that need clipping are compared with analytic coverage in clipped_coverage_test.cpp.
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

}  // namespace
}  // namespace xs::raster
