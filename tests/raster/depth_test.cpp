// Depth and stencil through the Renderer for D24S8 and D24FS8 (docs/evidence/xenos.md §3): compare functions
// and writes on the packed (depth24 << 8) | stencil words, interpolated z checked against EncodeDepth24 of
// the exact plane, shader-written depth saturated before conversion, every stencil op with read/write masks
// and two-sided (front/back) state against a reference written here, and the depth precision of the two
// formats near 1 and near 0 measured by rendering and compared with the steps of the codecs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"
#include "xenos_formats/depth_stencil.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {
namespace {

using test::MakeDraw;
using test::ScreenVertex;
using test::TriangleSoup;

constexpr formats::DepthFormat kDepthFormats[] = {formats::DepthFormat::kD24S8,
                                                  formats::DepthFormat::kD24FS8};
constexpr Vec4 kRed = {1.0f, 0.0f, 0.0f, 1.0f}, kGreen = {0.0f, 1.0f, 0.0f, 1.0f};
constexpr uint32_t kRedBits = 0xFF0000FFu, kGreenBits = 0xFF00FF00u, kBackground = 0x11223344u;

uint32_t Code(formats::DepthFormat format, float z) {
  return formats::EncodeDepth24(format, z, formats::Depth20e4Rounding::kNearestEven);
}

std::string Name(formats::DepthFormat format) { return std::string(formats::DepthFormatName(format)); }

TargetSetup ColorAndDepth(uint32_t width, uint32_t height, formats::DepthFormat depth,
                          formats::MsaaSamples msaa = formats::MsaaSamples::k1x) {
  TargetSetup setup;
  setup.width_px = width;
  setup.height_px = height;
  setup.msaa = msaa;
  setup.colors.push_back({formats::ColorFormat::k_8_8_8_8, 0});
  setup.depth = depth;
  return setup;
}

// An axis-aligned quad [x0, x1) x [y0, y1) at depth z (two triangles), clockwise on screen unless `ccw`.
void AddQuad(TriangleSoup& soup, float x0, float y0, float x1, float y1, float z, bool ccw = false) {
  const ScreenVertex a{x0, y0, z, {}}, b{x1, y0, z, {}}, c{x0, y1, z, {}}, d{x1, y1, z, {}};
  if (!ccw) {
    soup.vertices.insert(soup.vertices.end(), {a, b, c, b, d, c});
  } else {
    soup.vertices.insert(soup.vertices.end(), {a, c, b, b, c, d});
  }
}

// D3D compare of the incoming value against the stored one.
bool ReferenceCompare(CompareFunc func, uint32_t incoming, uint32_t stored) {
  switch (func) {
    case CompareFunc::kNever:
      return false;
    case CompareFunc::kLess:
      return incoming < stored;
    case CompareFunc::kEqual:
      return incoming == stored;
    case CompareFunc::kLessEqual:
      return incoming <= stored;
    case CompareFunc::kGreater:
      return incoming > stored;
    case CompareFunc::kNotEqual:
      return incoming != stored;
    case CompareFunc::kGreaterEqual:
      return incoming >= stored;
    case CompareFunc::kAlways:
      return true;
  }
  return false;
}

constexpr CompareFunc kAllFuncs[] = {
    CompareFunc::kNever,   CompareFunc::kLess,     CompareFunc::kEqual,        CompareFunc::kLessEqual,
    CompareFunc::kGreater, CompareFunc::kNotEqual, CompareFunc::kGreaterEqual, CompareFunc::kAlways};

TEST(Depth, CompareFunctionsAndWritesOnPackedWords) {
  constexpr uint32_t kW = 16, kH = 8;
  const ConstantColorShader shader(kRed);
  for (bool reference : {false, true}) {
    RendererOptions options;
    options.reference = reference;
    Renderer renderer(options);
    for (formats::DepthFormat format : kDepthFormats) {
      const float stored_z = 0.4375f;
      const uint32_t clear = formats::PackDepthStencil(Code(format, stored_z), 0xA5u);
      for (float z : {0.25f, stored_z, 0.75f, 0.4375001f}) {
        for (CompareFunc func : kAllFuncs) {
          for (int mode = 0; mode < 3; ++mode) {  // test+write, test only, write without test
            PipelineState state;
            state.depth_stencil.depth_test = mode != 2;
            state.depth_stencil.depth_write = mode != 1;
            state.depth_stencil.depth_func = func;
            TriangleSoup soup;
            AddQuad(soup, -1.0f, -1.0f, kW + 1.0f, kH + 1.0f, z);
            ASSERT_TRUE(renderer.BeginPass(ColorAndDepth(kW, kH, format)).has_value());
            EXPECT_TRUE(renderer.ClearColor(0, {kBackground, 0u}).has_value());
            EXPECT_TRUE(renderer.ClearDepthStencil(clear).has_value());
            ASSERT_TRUE(renderer.Draw(MakeDraw(soup, kW, kH, &shader, state)).has_value());
            const PassOutput frame = renderer.EndPass();
            // Depth disabled: every pixel passes and nothing is written (D3D ZENABLE = FALSE).
            const bool pass = !state.depth_stencil.depth_test ||
                              ReferenceCompare(func, Code(format, z), Code(format, stored_z));
            const bool write = pass && state.depth_stencil.depth_test && state.depth_stencil.depth_write;
            const uint32_t expected_depth = write ? formats::PackDepthStencil(Code(format, z), 0xA5u) : clear;
            const std::string what = Name(format) + (reference ? " reference" : " fast") + " z " +
                                     std::to_string(z) + " func " + std::to_string(static_cast<int>(func)) +
                                     " mode " + std::to_string(mode);
            uint32_t wrong = 0;
            for (uint32_t i = 0; i < kW * kH; ++i) {
              wrong += frame.depth->words[i] != expected_depth;
              wrong += frame.colors[0].words[i] != (pass ? kRedBits : kBackground);
            }
            EXPECT_EQ(wrong, 0u) << what << ": depth 0x" << std::hex << frame.depth->words[0]
                                 << " expected 0x" << expected_depth << ", colour 0x"
                                 << frame.colors[0].words[0];
          }
        }
      }
    }
  }
}

// A plane whose interpolation is exact in binary32: a 16x16 px square (twice the area of each half = 2^16 in
// (1/16 px)^2, so 1/area is exact) with dyadic z; the expected depth of every sample is the plane evaluated
// exactly at the sample position, encoded with EncodeDepth24.
TEST(Depth, InterpolatedDepthOfEverySampleIsTheEncodedPlane) {
  constexpr uint32_t kSize = 16;
  const auto plane = [](double x_px, double y_px) { return 0.25 + x_px / 64.0 + y_px / 128.0; };
  const ConstantColorShader shader(kRed);
  for (bool reference : {false, true}) {
    RendererOptions options;
    options.reference = reference;
    Renderer renderer(options);
    for (formats::DepthFormat format : kDepthFormats) {
      for (formats::MsaaSamples msaa :
           {formats::MsaaSamples::k1x, formats::MsaaSamples::k2x, formats::MsaaSamples::k4x}) {
        for (bool ccw : {false, true}) {
          TriangleSoup soup;
          const auto v = [&](float x, float y) {
            return ScreenVertex{x, y, static_cast<float>(plane(x, y)), {}};
          };
          // Vertices in window px (ClipFromWindow inverts the renderer's viewport transform exactly here).
          const ScreenVertex a = v(0, 0), b = v(16, 0), c = v(0, 16), d = v(16, 16);
          if (!ccw) {
            soup.vertices = {a, b, c, b, d, c};
          } else {
            soup.vertices = {c, b, a, c, d, b};
          }
          PipelineState state;
          state.depth_stencil.depth_test = true;
          state.depth_stencil.depth_write = true;
          state.depth_stencil.depth_func = CompareFunc::kAlways;
          ASSERT_TRUE(renderer.BeginPass(ColorAndDepth(kSize, kSize, format, msaa)).has_value());
          EXPECT_TRUE(renderer.ClearDepthStencil(formats::PackDepthStencil(0u, 0x3Cu)).has_value());
          ASSERT_TRUE(renderer.Draw(MakeDraw(soup, kSize, kSize, &shader, state)).has_value());
          const PassOutput frame = renderer.EndPass();
          const SurfaceImage& depth = *frame.depth;
          const std::vector<SampleOffset> offsets = SampleOffsets(msaa, SamplePattern::kD3D10Standard);
          uint32_t wrong = 0;
          for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x)
              for (uint32_t s = 0; s < depth.samples; ++s) {
                const double sx = x + 0.5 + offsets[s].x / 16.0, sy = y + 0.5 + offsets[s].y / 16.0;
                const auto z = static_cast<float>(plane(sx, sy));
                const uint32_t expected = formats::PackDepthStencil(Code(format, z), 0x3Cu);
                const uint32_t got = depth.words[depth.WordIndex(x, y, s)];
                if (got != expected && wrong++ < 3) {
                  ADD_FAILURE() << Name(format) << " " << formats::MsaaName(msaa)
                                << (reference ? " reference" : " fast") << " pixel (" << x << "," << y
                                << ") sample " << s << ": z " << z << " expected 0x" << std::hex << expected
                                << " got 0x" << got << std::dec;
                }
              }
          EXPECT_EQ(wrong, 0u);
        }
      }
    }
  }
}

// General triangles: binary32 interpolation may be off by a rounding or two; the stored code stays within 2
// codes of the exactly interpolated (double) plane's code.
TEST(Depth, InterpolatedDepthOfRandomTrianglesIsWithinTwoCodes) {
  constexpr uint32_t kSize = 32;
  std::mt19937 rng(31);
  std::uniform_real_distribution<float> uniform_pos(-4.0f, 36.0f), depth(0.0f, 1.0f);
  // Dyadic positions (multiples of 1/256 px) survive the window -> clip -> window round trip exactly.
  const auto pos = [&](std::mt19937& r) { return std::round(uniform_pos(r) * 256.0f) / 256.0f; };
  const ConstantColorShader shader(kRed);
  Renderer renderer;
  for (formats::DepthFormat format : kDepthFormats) {
    uint32_t checked = 0;
    for (int t = 0; t < 60; ++t) {
      TriangleSoup soup;
      for (int k = 0; k < 3; ++k) soup.vertices.push_back({pos(rng), pos(rng), depth(rng), {}});
      PipelineState state;
      state.depth_stencil.depth_test = true;
      state.depth_stencil.depth_write = true;
      state.depth_stencil.depth_func = CompareFunc::kAlways;
      ASSERT_TRUE(renderer.BeginPass(ColorAndDepth(kSize, kSize, format)).has_value());
      EXPECT_TRUE(renderer.ClearColor(0, {kBackground, 0u}).has_value());
      EXPECT_TRUE(renderer.ClearDepthStencil(0u).has_value());
      ASSERT_TRUE(renderer.Draw(MakeDraw(soup, kSize, kSize, &shader, state)).has_value());
      const PassOutput frame = renderer.EndPass();
      // The plane through the snapped vertices (1/16 px, ties to even) carrying the vertices' z, in double;
      // slivers, where the float barycentrics are least accurate, are skipped.
      const auto& p = soup.vertices;
      const double x0 = p[0].x_px, y0 = p[0].y_px, x1 = p[1].x_px, y1 = p[1].y_px, x2 = p[2].x_px,
                   y2 = p[2].y_px;
      const double snapped[6] = {std::nearbyint(x0 * 16) / 16, std::nearbyint(y0 * 16) / 16,
                                 std::nearbyint(x1 * 16) / 16, std::nearbyint(y1 * 16) / 16,
                                 std::nearbyint(x2 * 16) / 16, std::nearbyint(y2 * 16) / 16};
      const double area = (snapped[2] - snapped[0]) * (snapped[5] - snapped[1]) -
                          (snapped[3] - snapped[1]) * (snapped[4] - snapped[0]);
      if (std::fabs(area) < 50) continue;
      for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
          if (frame.colors[0].words[y * kSize + x] != kRedBits) continue;
          const double px = x + 0.5, py = y + 0.5;
          const double b1 = ((px - snapped[0]) * (snapped[5] - snapped[1]) -
                             (py - snapped[1]) * (snapped[4] - snapped[0])) /
                            area;
          const double b2 = ((snapped[2] - snapped[0]) * (py - snapped[1]) -
                             (snapped[3] - snapped[1]) * (px - snapped[0])) /
                            area;
          const double z = p[0].z + b1 * (p[1].z - p[0].z) + b2 * (p[2].z - p[0].z);
          const auto expected = static_cast<int64_t>(Code(format, static_cast<float>(z)));
          const auto got = static_cast<int64_t>(formats::DepthBitsOf(frame.depth->words[y * kSize + x]));
          EXPECT_LE(std::llabs(got - expected), 2)
              << Name(format) << " triangle " << t << " pixel " << x << "," << y << " z " << z;
          ++checked;
        }
    }
    EXPECT_GT(checked, 3000u);
  }
}

// A shader that writes depth from a per-pixel table.
class DepthWritingShader final : public PixelShader {
 public:
  DepthWritingShader(uint32_t width, std::vector<float> depths) : width_(width), depths_(std::move(depths)) {}
  void Shade(const PixelInputs& in, PixelOutputs& out) const override {
    for (int lane = 0; lane < kBlockLanes; ++lane) {
      const auto x = static_cast<uint32_t>(in.x_px[lane]), y = static_cast<uint32_t>(in.y_px[lane]);
      const std::size_t i = std::min<std::size_t>(y * width_ + x, depths_.size() - 1);
      out.depth[lane] = depths_[i];
      for (int c = 0; c < 4; ++c) out.color[0][c][lane] = kRed[c];
    }
  }
  bool WritesDepth() const override { return true; }

 private:
  uint32_t width_;
  std::vector<float> depths_;
};

// Shader depth is saturated to [0, 1] (NaN -> 0) before conversion (docs/evidence/xenos.md §3.2), so D24FS8's
// [1, 2) half is unreachable: 1.5 stores 1.0 = 0xF00000, not 1.5 = 0xF80000.
TEST(Depth, ShaderWrittenDepthIsSaturatedBeforeConversion) {
  constexpr uint32_t kW = 8, kH = 4;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::vector<float> values = {-0.5f, 1.5f,    nan,  0.3f,   1.0f, 0.0f,  -0.0f,     inf,
                                     -inf,  1.9999f, 0.5f, 1e-30f, 2.0f, 0.75f, 0.999999f, 1e-6f};
  std::vector<float> table(kW * kH);
  for (std::size_t i = 0; i < table.size(); ++i) table[i] = values[i % values.size()];
  const DepthWritingShader shader(kW, table);
  for (bool reference : {false, true}) {
    RendererOptions options;
    options.reference = reference;
    Renderer renderer(options);
    for (formats::DepthFormat format : kDepthFormats) {
      PipelineState state;
      state.depth_stencil.depth_test = true;
      state.depth_stencil.depth_write = true;
      state.depth_stencil.depth_func = CompareFunc::kAlways;
      TriangleSoup soup;
      AddQuad(soup, -1.0f, -1.0f, kW + 1.0f, kH + 1.0f, 0.5f);
      ASSERT_TRUE(renderer.BeginPass(ColorAndDepth(kW, kH, format)).has_value());
      EXPECT_TRUE(renderer.ClearDepthStencil(0x000000FFu).has_value());
      ASSERT_TRUE(renderer.Draw(MakeDraw(soup, kW, kH, &shader, state)).has_value());
      const PassOutput frame = renderer.EndPass();
      for (uint32_t i = 0; i < kW * kH; ++i) {
        const float v = table[i];
        const float saturated = std::isnan(v) || v <= 0.0f ? 0.0f : (v >= 1.0f ? 1.0f : v);
        const uint32_t expected = formats::PackDepthStencil(Code(format, saturated), 0xFFu);
        EXPECT_EQ(frame.depth->words[i], expected) << Name(format) << " shader depth " << v;
      }
      // Pixel 1 wrote 1.5: 1.0 in both formats.
      EXPECT_EQ(formats::DepthBitsOf(frame.depth->words[1]),
                format == formats::DepthFormat::kD24FS8 ? 0xF00000u : 0xFFFFFFu);
    }
  }
}

// --- Stencil ---------------------------------------------------------------------------------------------

uint32_t ReferenceStencilOp(StencilOp op, uint32_t stored, uint32_t ref) {
  switch (op) {
    case StencilOp::kKeep:
      return stored;
    case StencilOp::kZero:
      return 0;
    case StencilOp::kReplace:
      return ref;
    case StencilOp::kIncrSat:
      return std::min(stored + 1, 255u);
    case StencilOp::kDecrSat:
      return stored == 0 ? 0 : stored - 1;
    case StencilOp::kInvert:
      return 255u - stored;
    case StencilOp::kIncr:
      return stored == 255 ? 0 : stored + 1;
    case StencilOp::kDecr:
      return stored == 0 ? 255 : stored - 1;
  }
  return stored;
}

struct StencilCase {
  DepthStencilState ds;
  uint32_t clear_stencil;
  float stored_z, z;
};

// Front faces (clockwise, the D3D9 default) on the left half, back faces on the right half.
TEST(Stencil, EveryOpWithMasksAndTwoSidedStateMatchesTheReference) {
  constexpr uint32_t kW = 16, kH = 8;
  std::mt19937 rng(2024);
  const auto pick_op = [&] { return static_cast<StencilOp>(rng() % 8); };
  const auto pick_func = [&] { return kAllFuncs[rng() % 8]; };
  const uint8_t interesting[] = {0x00, 0x01, 0x7F, 0x80, 0x81, 0xFE, 0xFF, 0x5A, 0x0F, 0xF0};
  const auto pick_byte = [&] {
    return rng() % 3 == 0 ? static_cast<uint8_t>(rng()) : interesting[rng() % 10];
  };
  const ConstantColorShader shader(kGreen);
  uint32_t ops_seen[8] = {};
  for (bool reference : {false, true}) {
    RendererOptions options;
    options.reference = reference;
    Renderer renderer(options);
    rng.seed(99);  // the same cases in both modes
    for (int iteration = 0; iteration < 400; ++iteration) {
      const formats::DepthFormat format = kDepthFormats[iteration % 2];
      StencilCase c;
      c.ds.stencil_test = true;
      c.ds.depth_test = rng() % 4 != 0;
      c.ds.depth_write = rng() % 2 == 0;
      c.ds.depth_func = CompareFunc::kLess;
      c.ds.front = {pick_func(), pick_op(), pick_op(), pick_op()};
      c.ds.back = {pick_func(), pick_op(), pick_op(), pick_op()};
      c.ds.stencil_ref = pick_byte();
      c.ds.stencil_read_mask = rng() % 2 ? 0xFF : pick_byte();
      c.ds.stencil_write_mask = rng() % 2 ? 0xFF : pick_byte();
      c.clear_stencil = pick_byte();
      c.stored_z = 0.5f;
      c.z = rng() % 2 ? 0.25f : 0.75f;  // passes or fails the depth test (Less)
      for (const StencilFace& f : {c.ds.front, c.ds.back}) {
        ++ops_seen[static_cast<int>(f.fail)], ++ops_seen[static_cast<int>(f.depth_fail)];
        ++ops_seen[static_cast<int>(f.pass)];
      }
      PipelineState state;
      state.depth_stencil = c.ds;
      TriangleSoup soup;
      AddQuad(soup, -1.0f, -1.0f, kW / 2.0f, kH + 1.0f, c.z, false);     // front (clockwise)
      AddQuad(soup, kW / 2.0f, -1.0f, kW + 1.0f, kH + 1.0f, c.z, true);  // back
      const uint32_t clear = formats::PackDepthStencil(Code(format, c.stored_z), c.clear_stencil);
      ASSERT_TRUE(renderer.BeginPass(ColorAndDepth(kW, kH, format)).has_value());
      EXPECT_TRUE(renderer.ClearColor(0, {kBackground, 0u}).has_value());
      EXPECT_TRUE(renderer.ClearDepthStencil(clear).has_value());
      ASSERT_TRUE(renderer.Draw(MakeDraw(soup, kW, kH, &shader, state)).has_value());
      const PassOutput frame = renderer.EndPass();
      for (int side = 0; side < 2; ++side) {
        const StencilFace& face = side == 0 ? c.ds.front : c.ds.back;
        const uint32_t stored = c.clear_stencil;
        const bool stencil_pass = ReferenceCompare(face.func, c.ds.stencil_ref & c.ds.stencil_read_mask,
                                                   stored & c.ds.stencil_read_mask);
        const uint32_t incoming = Code(format, c.z), stored_depth = Code(format, c.stored_z);
        const bool depth_pass = !c.ds.depth_test || ReferenceCompare(c.ds.depth_func, incoming, stored_depth);
        const StencilOp op = !stencil_pass ? face.fail : !depth_pass ? face.depth_fail : face.pass;
        const uint32_t updated = ReferenceStencilOp(op, stored, c.ds.stencil_ref);
        const uint32_t stencil =
            (stored & ~uint32_t{c.ds.stencil_write_mask}) | (updated & c.ds.stencil_write_mask);
        const bool pass = stencil_pass && depth_pass;
        const uint32_t depth = pass && c.ds.depth_test && c.ds.depth_write ? incoming : stored_depth;
        const uint32_t expected = formats::PackDepthStencil(depth, stencil);
        bool reported = false;  // one report per side
        for (uint32_t y = 0; y < kH; ++y)
          for (uint32_t x = side * kW / 2; x < (side + 1) * kW / 2; ++x) {
            const uint32_t got = frame.depth->words[y * kW + x];
            const uint32_t color = frame.colors[0].words[y * kW + x];
            if (reported || (got == expected && color == (pass ? kGreenBits : kBackground))) continue;
            reported = true;
            EXPECT_EQ(got, expected) << (reference ? "reference" : "fast") << " case " << iteration
                                     << " side " << side << " func " << static_cast<int>(face.func) << " op "
                                     << static_cast<int>(op) << " ref " << int{c.ds.stencil_ref} << " rmask "
                                     << int{c.ds.stencil_read_mask} << " wmask "
                                     << int{c.ds.stencil_write_mask} << " stored " << stored << std::hex
                                     << ": got 0x" << got << " expected 0x" << expected;
            EXPECT_EQ(color, pass ? kGreenBits : kBackground) << "case " << iteration << " side " << side;
          }
      }
    }
  }
  for (int op = 0; op < 8; ++op) EXPECT_GT(ops_seen[op], 50u) << "op " << op;
}

// --- Precision near 1 and near 0 -------------------------------------------------------------------------

struct Sweep {
  float z_far;
  float unit;                   // delta_j = (j + 1) * unit; every z_far - delta_j is exact in binary32
  std::vector<bool> resolved;   // measured: the nearer quad (drawn second, depth Less) won
  std::vector<bool> predicted;  // from the codec: Encode(z_far - delta) < Encode(z_far)
  float step;                   // the code spacing just below z_far, from the codec
};

// For each delta, a 4x4 px cell: a red quad at z_far, then a green quad at z_far - delta.
Sweep MeasureResolution(formats::DepthFormat format, float z_far, int count) {
  Sweep sweep;
  sweep.z_far = z_far;
  const uint32_t code = Code(format, z_far);
  sweep.step = formats::DecodeDepth24(format, code) - formats::DecodeDepth24(format, code - 1);
  // The unit: a power of two, about step / 8, but no finer than z_far's binary32 ulp below z_far.
  const float ulp = z_far - std::nextafter(z_far, 0.0f);
  sweep.unit = std::max(std::exp2(std::floor(std::log2(sweep.step / 8.0f))), ulp);
  const auto width = static_cast<uint32_t>(4 * count);
  TriangleSoup far_quads, near_quads;
  for (int j = 0; j < count; ++j) {
    const float z_near = z_far - static_cast<float>(j + 1) * sweep.unit;
    EXPECT_EQ(static_cast<double>(z_near),
              static_cast<double>(z_far) - (j + 1) * static_cast<double>(sweep.unit));
    const auto x = static_cast<float>(4 * j);
    AddQuad(far_quads, x, 0.0f, x + 4.0f, 4.0f, z_far);
    AddQuad(near_quads, x, 0.0f, x + 4.0f, 4.0f, z_near);
    sweep.predicted.push_back(Code(format, z_near) < code);
  }
  PipelineState state;
  state.depth_stencil.depth_test = true;
  state.depth_stencil.depth_write = true;
  state.depth_stencil.depth_func = CompareFunc::kLess;
  Renderer renderer;
  const ConstantColorShader red(kRed), green(kGreen);
  EXPECT_TRUE(renderer.BeginPass(ColorAndDepth(width, 4, format)).has_value());
  EXPECT_TRUE(renderer.ClearColor(0, {0u, 0u}).has_value());
  EXPECT_TRUE(renderer.ClearDepthStencil(formats::PackDepthStencil(0xFFFFFFu, 0u)).has_value());
  EXPECT_TRUE(renderer.Draw(MakeDraw(far_quads, width, 4, &red, state)).has_value());
  EXPECT_TRUE(renderer.Draw(MakeDraw(near_quads, width, 4, &green, state)).has_value());
  const PassOutput frame = renderer.EndPass();
  for (int j = 0; j < count; ++j) {
    const uint32_t word =
        frame.colors[0].words[static_cast<std::size_t>(width) + 4 * j + 1];  // pixel (4j+1, 1)
    EXPECT_TRUE(word == kRedBits || word == kGreenBits) << std::hex << word;
    sweep.resolved.push_back(word == kGreenBits);
  }
  return sweep;
}

// The smallest resolved delta; checks measured == predicted and monotonicity.
float SmallestResolvedDelta(formats::DepthFormat format, const Sweep& sweep) {
  int first = -1;
  for (std::size_t j = 0; j < sweep.resolved.size(); ++j) {
    EXPECT_EQ(sweep.resolved[j], sweep.predicted[j])
        << Name(format) << " z " << sweep.z_far << " delta " << static_cast<double>(j + 1) * sweep.unit;
    if (sweep.resolved[j] && first < 0) first = static_cast<int>(j);
    if (first >= 0) {
      EXPECT_TRUE(sweep.resolved[j]) << "not monotonic at delta " << static_cast<double>(j + 1) * sweep.unit;
    }
  }
  EXPECT_GE(first, 0) << Name(format) << " z " << sweep.z_far << ": no delta resolved";
  return static_cast<float>(first + 1) * sweep.unit;
}

// D24S8 steps by 1/16777215 everywhere; 20e4 steps by 2^(E-15-20), i.e. 2^-21 in [0.5, 1): near 1 D24S8
// resolves ~8x smaller differences. Near 0 20e4's step shrinks with the exponent (2^-33 just below 2^-12)
// while D24S8's stays 2^-24, so 20e4 resolves ~2^9 x smaller differences there.
TEST(DepthPrecision, D24S8ResolvesSmallerDifferencesNearOneAndD24FS8NearZero) {
  constexpr int kCount = 24;
  for (int k : {4, 10, 16}) {  // z_far = 1 - 2^-k
    const float z_far = 1.0f - std::exp2(static_cast<float>(-k));
    const Sweep unorm = MeasureResolution(formats::DepthFormat::kD24S8, z_far, kCount);
    const Sweep fp = MeasureResolution(formats::DepthFormat::kD24FS8, z_far, kCount);
    const float unorm_delta = SmallestResolvedDelta(formats::DepthFormat::kD24S8, unorm);
    const float fp_delta = SmallestResolvedDelta(formats::DepthFormat::kD24FS8, fp);
    // The codec steps: 1/16777215 (decoded with Xenia's (n + n>>23) / 2^24: within 2^-47 of it) and 2^-21.
    EXPECT_NEAR(unorm.step, 1.0 / 16777215.0, 1e-13) << k;
    EXPECT_EQ(fp.step, std::exp2(-21.0f)) << k;
    // Measured thresholds from the codec steps: z_far is a 20e4 code, so RNE resolves from half a step on;
    // D24S8 within one step (z_far is generally not on a code).
    EXPECT_GE(fp_delta, fp.step / 2) << k;
    EXPECT_LE(fp_delta, fp.step / 2 + fp.unit) << k;
    EXPECT_GT(unorm_delta, 0.0f);
    EXPECT_LE(unorm_delta, unorm.step + unorm.unit) << k;
    EXPECT_GE(fp_delta, 4 * unorm_delta) << "near 1, k = " << k;
  }
  for (int k : {12, 16, 20}) {  // z_far = 2^-k
    const float z_far = std::exp2(static_cast<float>(-k));
    const Sweep unorm = MeasureResolution(formats::DepthFormat::kD24S8, z_far, kCount);
    const Sweep fp = MeasureResolution(formats::DepthFormat::kD24FS8, z_far, kCount);
    const float unorm_delta = SmallestResolvedDelta(formats::DepthFormat::kD24S8, unorm);
    const float fp_delta = SmallestResolvedDelta(formats::DepthFormat::kD24FS8, fp);
    // Just below 2^-k lies the binade [2^(-k-1), 2^-k), step 2^(-k-1-20), while it is normal (k <= 13);
    // below 2^-14 20e4 is denormal with the fixed step 2^-34.
    EXPECT_EQ(fp.step, std::exp2(static_cast<float>(-std::min(k, 13) - 21))) << k;
    EXPECT_GE(fp_delta, fp.step / 2) << k;
    EXPECT_LE(fp_delta, fp.step / 2 + fp.unit) << k;
    EXPECT_LE(unorm_delta, unorm.step + unorm.unit) << k;
    EXPECT_GE(unorm_delta, unorm.step / 4) << k;
    EXPECT_LE(fp_delta * 256.0f, unorm_delta) << "near 0, k = " << k;
  }
}

}  // namespace
}  // namespace xs::raster
