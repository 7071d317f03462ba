// Golden images of the unlit path (scenes/unlit_draw.h through raster/): small scenes built here, rendered,
// and compared on the raw packed render-target bytes against tests/golden/manifest.json (FNV-1a-64 of the
// bytes). Every scene also has independent checks that do not trust the goldens: an analytic oracle that
// knows which samples each shape covers (exact integer edge tests on the 1/16 px grid, samples on an edge
// skipped) and what colour they must hold (EncodePixel / DecodePixel of xenos_formats, the blend written out
// here), plus byte-identity of the threaded and reference paths.
// Updating the goldens: see tests/golden/README.md (XS_UPDATE_GOLDENS=1, never automatic).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "core/image_io.h"
#include "raster/renderer.h"
#include "raster/surface_readout.h"
#include "scenes/scene.h"
#include "scenes/unlit_draw.h"
#include "tests/golden/golden_util.h"
#include "xenos_formats/pwl_gamma.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::scenes {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------------------
// Helpers: hash, raw bytes, display image.

// SurfaceImage::words as little-endian bytes: the layout of `xenoscope render --raw`.
using raster::SampleBits;

// `xenoscope render --out x.png`'s rule (raster/surface_readout.h): decoded, samples averaged, x255. Not
// tone-mapped.
core::ImageRgba8 DisplayImage(const raster::SurfaceImage& image) {
  return raster::ToUnorm8Display(raster::DecodeSamplesAveraged(image));
}

std::vector<uint8_t> RawBytes(const raster::SurfaceImage& image) {
  return raster::SurfaceBytesLittleEndian(image);
}

// ---------------------------------------------------------------------------------------------------------
// The golden camera: orthographic, 64 x 64 px, world x, y in [-1, 1] map to clip x, y exactly. With the D3D9
// pixel centre (window = (ndc * 0.5 + 0.5) * 64 + 0.5, setup.cpp) a window coordinate w on the 1/16 px grid
// is the world coordinate (w - 32.5) / 32, exact in binary32, so shapes are placed in window pixels.

constexpr uint32_t kSizePx = 64;

float WorldX(double window_x) { return static_cast<float>((window_x - 32.5) / 32.0); }
float WorldY(double window_y) { return static_cast<float>((32.5 - window_y) / 32.0); }

SceneCamera GoldenCamera() {
  SceneCamera camera;
  camera.name = "golden";
  camera.projection = CameraProjection::kOrthographic;
  camera.xmag = 1.0f;
  camera.ymag = 1.0f;
  camera.znear_m = 1.0f;
  camera.zfar_m = 17.0f;
  camera.position = {0.0f, 0.0f, 10.0f};
  camera.world_from_camera[3] = glm::vec4(camera.position, 1.0f);
  return camera;
}

struct WindowPoint {
  double x, y;  // window px, on the 1/16 grid
};

// What the oracle knows about one shape: its outline in window px, its world z (larger = nearer), its
// colour (constant) and how it is drawn.
enum class OracleMode { kOpaque, kBlend };
struct OracleShape {
  std::vector<WindowPoint> outline;  // convex
  float z = 0.0f;
  formats::Float4 color{};
  OracleMode mode = OracleMode::kOpaque;
};

// Builds the Scene and the oracle's list side by side.
class GoldenScene {
 public:
  GoldenScene() {
    scene_.source = "golden";
    scene_.camera = GoldenCamera();
  }
  int Material(glm::vec4 factor, AlphaMode mode = AlphaMode::kOpaque, bool double_sided = false) {
    SceneMaterial m;
    m.name = "material " + std::to_string(scene_.materials.size());
    m.base_color_factor = factor;
    m.alpha_mode = mode;
    m.double_sided = double_sided;
    scene_.materials.push_back(m);
    return static_cast<int>(scene_.materials.size()) - 1;
  }
  SceneMaterial& MaterialAt(int index) { return scene_.materials[static_cast<std::size_t>(index)]; }
  int Image(int width, int height, std::vector<uint8_t> rgba8) {
    SceneImage image;
    image.name = "image " + std::to_string(scene_.images.size());
    image.pixels.width = width;
    image.pixels.height = height;
    image.pixels.pixels = std::move(rgba8);
    scene_.images.push_back(std::move(image));
    return static_cast<int>(scene_.images.size()) - 1;
  }
  int Sampler(GltfFilter mag, GltfFilter min) {
    SceneSampler s;
    s.mag_filter = mag;
    s.min_filter = min;
    scene_.samplers.push_back(s);
    return static_cast<int>(scene_.samplers.size()) - 1;
  }
  // A polygon as a fan from its first vertex, in the order given (window px). Colours per vertex.
  MeshInstance& Polygon(const std::vector<WindowPoint>& points, float z, int material,
                        const std::vector<glm::vec4>& colors, const std::vector<glm::vec2>& uvs = {}) {
    MeshInstance mesh;
    mesh.name = "mesh " + std::to_string(scene_.meshes.size());
    for (const WindowPoint& p : points) mesh.positions.push_back({WorldX(p.x), WorldY(p.y), z});
    mesh.colors = colors;
    mesh.texcoords0 = uvs;
    for (uint32_t i = 1; i + 1 < points.size(); ++i) mesh.indices.insert(mesh.indices.end(), {0u, i, i + 1});
    mesh.normals.assign(points.size(), glm::vec3(0.0f, 0.0f, 1.0f));
    mesh.material = material;
    scene_.meshes.push_back(std::move(mesh));
    return scene_.meshes.back();
  }
  // An axis-aligned rectangle [x0, x1) x [y0, y1) in window px, counter-clockwise as seen (a glTF front
  // face), uv (0, 0) at the top-left corner; colours left and right.
  MeshInstance& Rect(double x0, double y0, double x1, double y1, float z, int material, glm::vec4 left,
                     glm::vec4 right) {
    // Seen on screen (y down) counter-clockwise: top-left, bottom-left, bottom-right, top-right.
    return Polygon({{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}}, z, material, {left, left, right, right},
                   {{0.0f, 0.0f}, {0.0f, 1.0f}, {1.0f, 1.0f}, {1.0f, 0.0f}});
  }
  MeshInstance& Rect(double x0, double y0, double x1, double y1, float z, int material) {
    return Rect(x0, y0, x1, y1, z, material, glm::vec4(1.0f), glm::vec4(1.0f));
  }
  // Appends a second rectangle to `mesh` (drawn after the first by the same draw call).
  void AppendRect(MeshInstance& mesh, double x0, double y0, double x1, double y1, float z) {
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (const WindowPoint& p : RectOutline(x0, y0, x1, y1)) {
      mesh.positions.push_back({WorldX(p.x), WorldY(p.y), z});
      mesh.colors.push_back(glm::vec4(1.0f));
      mesh.normals.push_back({0.0f, 0.0f, 1.0f});
    }
    mesh.texcoords0.insert(mesh.texcoords0.end(), {{0.0f, 0.0f}, {0.0f, 1.0f}, {1.0f, 1.0f}, {1.0f, 0.0f}});
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  void Expect(OracleShape shape) { oracle_.push_back(std::move(shape)); }
  static std::vector<WindowPoint> RectOutline(double x0, double y0, double x1, double y1) {
    return {{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};
  }

  Scene& scene() { return scene_; }
  const std::vector<OracleShape>& oracle() const { return oracle_; }

 private:
  Scene scene_;
  std::vector<OracleShape> oracle_;
};

// Where a sample point lies against a convex outline: exact in 1/16 px integers.
enum class Side { kInside, kOutside, kOnEdge };
Side Classify(const std::vector<WindowPoint>& outline, int64_t sx, int64_t sy) {
  bool positive = false, negative = false, zero = false;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const WindowPoint& a = outline[i];
    const WindowPoint& b = outline[(i + 1) % outline.size()];
    const auto ax = static_cast<int64_t>(a.x * 16.0), ay = static_cast<int64_t>(a.y * 16.0);
    const auto bx = static_cast<int64_t>(b.x * 16.0), by = static_cast<int64_t>(b.y * 16.0);
    const int64_t cross = (bx - ax) * (sy - ay) - (by - ay) * (sx - ax);
    positive |= cross > 0, negative |= cross < 0, zero |= cross == 0;
  }
  if (positive && negative) return Side::kOutside;
  return zero ? Side::kOnEdge : Side::kInside;
}

// The sample positions of the D3D10 standard pattern (1/16 px from the pixel centre), written out here from
// the D3D10.1 specification's table; the renderer's order is taken from SampleOffsets once the set matches.
std::vector<raster::SampleOffset> CheckedSampleOffsets(formats::MsaaSamples msaa) {
  const std::vector<raster::SampleOffset> offsets =
      raster::SampleOffsets(msaa, raster::SamplePattern::kD3D10Standard);
  std::set<std::pair<int, int>> expected;
  if (msaa == formats::MsaaSamples::k1x) expected = {{0, 0}};
  if (msaa == formats::MsaaSamples::k2x) expected = {{4, 4}, {-4, -4}};
  if (msaa == formats::MsaaSamples::k4x) expected = {{-2, -6}, {6, -2}, {-6, 2}, {2, 6}};
  std::set<std::pair<int, int>> got;
  for (const raster::SampleOffset& o : offsets) got.insert({o.x, o.y});
  EXPECT_EQ(got, expected);
  EXPECT_EQ(offsets.size(), formats::SampleCount(msaa));
  return offsets;
}

// The blend of AlphaBlend() on decoded values, as the output merger's read-modify-write: src * a +
// dst * (1 - a) per channel in binary32 (inputs stay inside every format's clamp range in these scenes).
formats::Float4 AlphaBlendOver(const formats::Float4& src, const formats::Float4& dst) {
  formats::Float4 out{};
  for (int c = 0; c < 4; ++c) out[c] = src[c] * src[3] + dst[c] * (1.0f - src[3]);
  return out;
}

struct OracleSample {
  bool ambiguous = false;
  formats::PackedPixel bits;
};

// Every sample of the frame per the oracle: clear, then the shapes in their list order (which must be the
// order the draws execute), with a depth test LESS on world z (written by opaque shapes only).
std::vector<OracleSample> OracleFrame(const std::vector<OracleShape>& shapes, formats::ColorFormat format,
                                      formats::MsaaSamples msaa, const formats::Float4& clear) {
  const std::vector<raster::SampleOffset> offsets = CheckedSampleOffsets(msaa);
  const uint32_t samples = formats::SampleCount(msaa);
  std::vector<OracleSample> frame(static_cast<std::size_t>(kSizePx) * kSizePx * samples);
  std::vector<float> depth(frame.size(), -1e30f);
  const formats::PackedPixel clear_bits = formats::EncodePixel(format, clear);
  for (OracleSample& s : frame) s.bits = clear_bits;
  for (const OracleShape& shape : shapes) {
    for (uint32_t y = 0; y < kSizePx; ++y) {
      for (uint32_t x = 0; x < kSizePx; ++x) {
        for (uint32_t s = 0; s < samples; ++s) {
          const std::size_t i = (static_cast<std::size_t>(y) * kSizePx + x) * samples + s;
          const int64_t sx = int64_t{x} * 16 + 8 + offsets[s].x, sy = int64_t{y} * 16 + 8 + offsets[s].y;
          const Side side = Classify(shape.outline, sx, sy);
          if (side == Side::kOnEdge) frame[i].ambiguous = true;
          if (side != Side::kInside || !(shape.z > depth[i])) continue;
          if (shape.mode == OracleMode::kOpaque) {
            frame[i].bits = formats::EncodePixel(format, shape.color);
            depth[i] = shape.z;
          } else {
            frame[i].bits = formats::EncodePixel(
                format, AlphaBlendOver(shape.color, formats::DecodePixel(format, frame[i].bits)));
          }
        }
      }
    }
  }
  return frame;
}

// Compares every unambiguous sample; `skip(x, y)` excludes pixels a scene checks on its own. Returns the
// number of samples compared.
uint64_t ExpectMatchesOracle(const raster::SurfaceImage& image, const std::vector<OracleSample>& oracle,
                             const std::function<bool(uint32_t, uint32_t)>& skip = {}) {
  uint64_t compared = 0, wrong = 0;
  for (uint32_t y = 0; y < image.height_px; ++y) {
    for (uint32_t x = 0; x < image.width_px; ++x) {
      if (skip && skip(x, y)) continue;
      for (uint32_t s = 0; s < image.samples; ++s) {
        const OracleSample& expected =
            oracle[(static_cast<std::size_t>(y) * image.width_px + x) * image.samples + s];
        if (expected.ambiguous) continue;
        ++compared;
        const formats::PackedPixel got = SampleBits(image, x, y, s);
        if (got != expected.bits && wrong++ < 8) {
          ADD_FAILURE() << "pixel " << x << "," << y << " sample " << s << ": got " << Hex64(got.lo)
                        << ", oracle " << Hex64(expected.bits.lo);
        }
      }
    }
  }
  EXPECT_EQ(wrong, 0u);
  return compared;
}

// ---------------------------------------------------------------------------------------------------------
// The scenes.

const formats::Float4 kClear = {0.0f, 0.0f, 0.0f, 1.0f};

struct GoldenCase {
  std::string name;
  std::string scene;  // which builder
  std::string description;
  formats::ColorFormat format = formats::ColorFormat::k_8_8_8_8;
  formats::MsaaSamples msaa = formats::MsaaSamples::k1x;
  std::function<void(GoldenScene&)> build;
  // Independent checks of the rendered frame (the oracle and anything scene-specific).
  std::function<void(const GoldenCase&, const GoldenScene&, const raster::SurfaceImage&)> check;
};

// A fan of 12 triangles around a centre vertex at a pixel centre; rim vertices on the 1/16 grid at odd
// positions; colours per vertex.
void BuildFan(GoldenScene& g) {
  const int material = g.Material(glm::vec4(1.0f));
  const std::vector<WindowPoint> rim = {{32.5, 4.0625},  {46.3125, 8.5},    {56.75, 18.1875},
                                        {60.4375, 32.5}, {55.9375, 47.25},  {45.5, 57.1875},
                                        {32.5, 60.875},  {18.0625, 56.625}, {8.125, 46.6875},
                                        {4.3125, 32.5},  {8.6875, 17.8125}, {18.5625, 7.9375}};
  const std::vector<glm::vec4> palette = {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f, 1.0f},
                                          {0.0f, 0.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 0.0f, 1.0f},
                                          {0.0f, 1.0f, 1.0f, 1.0f}, {1.0f, 0.0f, 1.0f, 1.0f}};
  // Counter-clockwise as seen: walk the rim backwards (the list above is clockwise on screen).
  std::vector<WindowPoint> points = {{32.5, 32.5}};
  std::vector<glm::vec4> colors = {glm::vec4(1.0f)};
  for (std::size_t k = 0; k <= rim.size(); ++k) {
    const std::size_t r = (rim.size() - k) % rim.size();
    points.push_back(rim[r]);
    colors.push_back(palette[r % palette.size()]);
  }
  g.Polygon(points, 0.0f, material, colors);
  // The oracle knows the outline only: colours are checked by range below.
  std::vector<WindowPoint> outline(rim.rbegin(), rim.rend());
  g.Expect({outline, 0.0f, {1.0f, 1.0f, 1.0f, 1.0f}, OracleMode::kOpaque});
}

void CheckFan(const GoldenCase& c, const GoldenScene& g, const raster::SurfaceImage& image) {
  const std::vector<OracleSample> oracle = OracleFrame(g.oracle(), c.format, c.msaa, kClear);
  const formats::PackedPixel clear_bits = formats::EncodePixel(c.format, kClear);
  uint64_t covered = 0, expected_covered = 0, compared = 0;
  for (uint32_t y = 0; y < kSizePx; ++y) {
    for (uint32_t x = 0; x < kSizePx; ++x) {
      const OracleSample& o = oracle[y * kSizePx + x];
      if (o.ambiguous) continue;
      ++compared;
      const bool inside = o.bits != clear_bits;
      const formats::PackedPixel got = SampleBits(image, x, y, 0);
      expected_covered += inside;
      covered += got != clear_bits;
      if (inside != (got != clear_bits)) ADD_FAILURE() << "coverage differs at " << x << "," << y;
      // A convex combination of the vertex colours (white and the palette, all in {0, 1}) with alpha 1.
      if (inside) {
        EXPECT_EQ(got.lo >> 24, 255u) << x << "," << y;
      }
    }
  }
  EXPECT_EQ(covered, expected_covered);
  EXPECT_GT(compared, 4000u);
  // The centre vertex sits on pixel (32, 32)'s centre: its barycentric weight is exactly 1.
  EXPECT_EQ(SampleBits(image, 32, 32, 0), formats::EncodePixel(c.format, {1.0f, 1.0f, 1.0f, 1.0f}));
  // Next to the centre the colour is still nearly white; near the rim it is nearly the rim vertex's.
  const formats::PackedPixel near_centre = SampleBits(image, 33, 32, 0);
  for (int ch = 0; ch < 3; ++ch) EXPECT_GE((near_centre.lo >> (8 * ch)) & 0xFFu, 240u);
  const formats::PackedPixel near_rim = SampleBits(image, 59, 32, 0);  // next to rim vertex 3 (yellow)
  EXPECT_GE(near_rim.lo & 0xFFu, 240u);
  EXPECT_GE((near_rim.lo >> 8) & 0xFFu, 240u);
  EXPECT_LE((near_rim.lo >> 16) & 0xFFu, 30u);
}

// An opaque grey panel, an opaque occluder in front, an opaque panel behind that the depth test must
// reject, and two overlapping BLEND quads listed nearest first (the draw order must sort them far to near).
void BuildBlendQuads(GoldenScene& g) {
  const glm::vec4 grey(0.25f, 0.5f, 0.75f, 1.0f), green(0.0f, 1.0f, 0.0f, 1.0f),
      hidden(1.0f, 0.0f, 1.0f, 1.0f);
  const glm::vec4 red(1.0f, 0.25f, 0.125f, 0.5f), blue(0.125f, 0.375f, 1.0f, 0.25f);
  g.Rect(8.25, 8.25, 56.25, 56.25, 0.0f, g.Material(grey));
  g.Rect(20.25, 4.25, 24.25, 60.25, 3.0f, g.Material(green));
  g.Rect(4.25, 44.25, 30.25, 50.25, -1.0f, g.Material(hidden));  // behind the grey panel where they overlap
  g.Rect(28.25, 28.25, 52.25, 52.25, 2.0f, g.Material(blue, AlphaMode::kBlend));
  g.Rect(16.25, 16.25, 40.25, 40.25, 1.0f, g.Material(red, AlphaMode::kBlend));
  // One BLEND mesh of two overlapping layers, the nearer one first: both blend where they overlap, because
  // BLEND draws do not write depth.
  const glm::vec4 layer(0.75f, 0.25f, 1.0f, 0.5f);
  MeshInstance& layers = g.Rect(44.25, 4.25, 54.25, 14.25, 2.5f, g.Material(layer, AlphaMode::kBlend));
  g.AppendRect(layers, 48.25, 8.25, 60.25, 18.25, 0.5f);
  const auto rgba = [](glm::vec4 v) { return formats::Float4{v.r, v.g, v.b, v.a}; };
  g.Expect({GoldenScene::RectOutline(8.25, 8.25, 56.25, 56.25), 0.0f, rgba(grey), OracleMode::kOpaque});
  g.Expect({GoldenScene::RectOutline(20.25, 4.25, 24.25, 60.25), 3.0f, rgba(green), OracleMode::kOpaque});
  g.Expect({GoldenScene::RectOutline(4.25, 44.25, 30.25, 50.25), -1.0f, rgba(hidden), OracleMode::kOpaque});
  g.Expect({GoldenScene::RectOutline(16.25, 16.25, 40.25, 40.25), 1.0f, rgba(red), OracleMode::kBlend});
  g.Expect({GoldenScene::RectOutline(44.25, 4.25, 54.25, 14.25), 2.5f, rgba(layer), OracleMode::kBlend});
  g.Expect({GoldenScene::RectOutline(48.25, 8.25, 60.25, 18.25), 0.5f, rgba(layer), OracleMode::kBlend});
  g.Expect({GoldenScene::RectOutline(28.25, 28.25, 52.25, 52.25), 2.0f, rgba(blue), OracleMode::kBlend});
}

void CheckWholeFrame(const GoldenCase& c, const GoldenScene& g, const raster::SurfaceImage& image) {
  const uint64_t compared = ExpectMatchesOracle(image, OracleFrame(g.oracle(), c.format, c.msaa, kClear));
  EXPECT_EQ(compared,
            uint64_t{kSizePx} * kSizePx * formats::SampleCount(c.msaa));  // edges are off the sample grid
}

// 4x MSAA: a white triangle with three slanted edges on the 1/16 grid, and a 50 % blended quad across one
// of them.
void BuildMsaaEdge(GoldenScene& g) {
  const std::vector<WindowPoint> triangle = {{20.8125, 3.4375}, {4.3125, 60.0625}, {60.5625, 50.1875}};
  g.Polygon(triangle, 0.0f, g.Material(glm::vec4(1.0f)), {glm::vec4(1.0f), glm::vec4(1.0f), glm::vec4(1.0f)});
  const glm::vec4 orange(1.0f, 0.5f, 0.0f, 0.5f);
  g.Rect(30.0625, 20.1875, 50.3125, 36.4375, 1.0f, g.Material(orange, AlphaMode::kBlend));
  g.Expect({triangle, 0.0f, {1.0f, 1.0f, 1.0f, 1.0f}, OracleMode::kOpaque});
  g.Expect({GoldenScene::RectOutline(30.0625, 20.1875, 50.3125, 36.4375),
            1.0f,
            {1.0f, 0.5f, 0.0f, 0.5f},
            OracleMode::kBlend});
}

void CheckMsaaEdge(const GoldenCase& c, const GoldenScene& g, const raster::SurfaceImage& image) {
  ASSERT_EQ(image.samples, 4u);
  const std::vector<OracleSample> oracle = OracleFrame(g.oracle(), c.format, c.msaa, kClear);
  const uint64_t compared = ExpectMatchesOracle(image, oracle);
  EXPECT_GT(compared, uint64_t{kSizePx} * kSizePx * 4 - 64);
  // Edge pixels exist with every partial coverage count (1, 2, 3 of 4 samples white).
  const formats::PackedPixel white = formats::EncodePixel(c.format, {1.0f, 1.0f, 1.0f, 1.0f});
  std::set<int> partial_counts;
  for (uint32_t y = 0; y < kSizePx; ++y) {
    for (uint32_t x = 0; x < kSizePx; ++x) {
      int count = 0;
      for (uint32_t s = 0; s < 4; ++s) count += SampleBits(image, x, y, s) == white;
      if (count > 0 && count < 4) partial_counts.insert(count);
    }
  }
  EXPECT_EQ(partial_counts, (std::set<int>{1, 2, 3}));
}

// Textures: an 8 x 8 image magnified to 4 x 4 px per texel with NEAREST filtering (each pixel shows one
// texel, PWL-gamma decoded, times the factor), and a 16 x 16 checkerboard minified to 4 x 4 px with
// trilinear filtering (LOD ~2: levels 1 and up of the box-filtered chain are uniform).
std::vector<uint8_t> GradientTexels() {
  std::vector<uint8_t> rgba;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      rgba.insert(rgba.end(), {static_cast<uint8_t>(32 * x + 7), static_cast<uint8_t>(32 * y + 3),
                               static_cast<uint8_t>(((x ^ y) & 7) * 36), 255});
  return rgba;
}
constexpr std::array<uint8_t, 4> kCheckerA = {200, 40, 10, 255}, kCheckerB = {20, 220, 130, 255};

void BuildTextured(GoldenScene& g) {
  const int nearest = g.Sampler(GltfFilter::kNearest, GltfFilter::kNearest);
  const int trilinear = g.Sampler(GltfFilter::kLinear, GltfFilter::kLinearMipmapLinear);
  const int gradient = g.Image(8, 8, GradientTexels());
  std::vector<uint8_t> checker;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const auto& t = ((x + y) & 1) != 0 ? kCheckerB : kCheckerA;
      checker.insert(checker.end(), t.begin(), t.end());
    }
  const int board = g.Image(16, 16, checker);
  const int magnified = g.Material(glm::vec4(1.0f, 1.0f, 0.5f, 1.0f));
  g.MaterialAt(magnified).base_color_texture.image = gradient;
  g.MaterialAt(magnified).base_color_texture.sampler = nearest;
  const int minified = g.Material(glm::vec4(1.0f));
  g.MaterialAt(minified).base_color_texture.image = board;
  g.MaterialAt(minified).base_color_texture.sampler = trilinear;
  g.Rect(16.0, 16.0, 48.0, 48.0, 0.0f, magnified);
  g.Rect(52.0, 8.0, 56.0, 12.0, 0.0f, minified);
}

void CheckTextured(const GoldenCase& c, const GoldenScene&, const raster::SurfaceImage& image) {
  const std::vector<uint8_t> texels = GradientTexels();
  const formats::PackedPixel clear_bits = formats::EncodePixel(c.format, kClear);
  formats::Float4 board{};
  for (int ch = 0; ch < 4; ++ch) {
    const int code = (2 * kCheckerA[ch] + 2 * kCheckerB[ch] + 2) >> 2;  // level 1 of the box-filtered chain
    board[ch] = ch < 3 ? formats::DecodePwlGammaToLinearF32(static_cast<uint32_t>(code))
                       : static_cast<float>(code) / 255.0f;
  }
  board[3] = 1.0f;  // OPAQUE
  uint64_t wrong = 0;
  for (uint32_t y = 0; y < kSizePx; ++y) {
    for (uint32_t x = 0; x < kSizePx; ++x) {
      formats::PackedPixel expected = clear_bits;
      if (x >= 16 && x < 48 && y >= 16 && y < 48) {
        const std::size_t t = ((y - 16) / 4 * 8 + (x - 16) / 4) * 4;
        expected =
            formats::EncodePixel(c.format, {formats::DecodePwlGammaToLinearF32(texels[t]),
                                            formats::DecodePwlGammaToLinearF32(texels[t + 1]),
                                            0.5f * formats::DecodePwlGammaToLinearF32(texels[t + 2]), 1.0f});
      } else if (x >= 52 && x < 56 && y >= 8 && y < 12) {
        expected = formats::EncodePixel(c.format, board);
      }
      const formats::PackedPixel got = SampleBits(image, x, y, 0);
      if (got != expected && wrong++ < 8)
        ADD_FAILURE() << "pixel " << x << "," << y << ": got " << Hex64(got.lo) << ", expected "
                      << Hex64(expected.lo);
    }
  }
  EXPECT_EQ(wrong, 0u);
}

// Culling and alpha test: a single-sided back face (culled), the same shape double-sided (drawn), a
// single-sided front face (drawn), and a MASK quad whose vertex alpha ramps 0 -> 1 left to right (cutoff
// 0.5: the right half passes).
void BuildCullMask(GoldenScene& g) {
  const glm::vec4 white(1.0f);
  // Clockwise as seen = a glTF back face.
  const std::vector<WindowPoint> back_left = {{4.0625, 4.1875}, {28.3125, 8.0625}, {10.5625, 36.4375}};
  const std::vector<WindowPoint> back_right = {{36.0625, 4.1875}, {60.3125, 8.0625}, {42.5625, 36.4375}};
  const std::vector<WindowPoint> front = {{22.0625, 10.3125}, {28.1875, 38.4375}, {40.4375, 20.0625}};
  g.Polygon(back_left, 0.0f, g.Material({0.0f, 1.0f, 0.0f, 1.0f}), {white, white, white});
  g.Polygon(back_right, 0.0f, g.Material({0.0f, 0.0f, 1.0f, 1.0f}, AlphaMode::kOpaque, true),
            {white, white, white});
  g.Polygon(front, 1.0f, g.Material({1.0f, 0.0f, 0.0f, 1.0f}), {white, white, white});
  const int mask = g.Material(glm::vec4(1.0f), AlphaMode::kMask);
  g.MaterialAt(mask).alpha_cutoff = 0.5f;
  g.Rect(8.0, 44.0, 56.0, 56.0, 0.0f, mask, {1.0f, 1.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 0.0f, 1.0f});
  // The oracle: the culled triangle draws nothing; the mask quad is checked on its own.
  g.Expect({back_right, 0.0f, {0.0f, 0.0f, 1.0f, 1.0f}, OracleMode::kOpaque});
  g.Expect({front, 1.0f, {1.0f, 0.0f, 0.0f, 1.0f}, OracleMode::kOpaque});
}

void CheckCullMask(const GoldenCase& c, const GoldenScene& g, const raster::SurfaceImage& image) {
  const auto in_mask = [](uint32_t x, uint32_t y) { return x >= 8 && x < 56 && y >= 44 && y < 56; };
  const uint64_t compared =
      ExpectMatchesOracle(image, OracleFrame(g.oracle(), c.format, c.msaa, kClear), in_mask);
  EXPECT_GT(compared, 3000u);
  const formats::PackedPixel clear_bits = formats::EncodePixel(c.format, kClear);
  for (uint32_t y = 44; y < 56; ++y) {
    for (uint32_t x = 8; x < 56; ++x) {
      const double alpha = (x + 0.5 - 8.0) / 48.0;  // linear in x across the quad
      const formats::PackedPixel got = SampleBits(image, x, y, 0);
      if (alpha < 0.49) {
        EXPECT_EQ(got, clear_bits) << x << "," << y;
      } else if (alpha > 0.51) {
        EXPECT_EQ(got.lo & 0xFFFFFFu, 0x00FFFFu) << x << "," << y;  // R = G = 255, B = 0
        const uint32_t a = got.lo >> 24;
        EXPECT_NEAR(static_cast<double>(a), alpha * 255.0, 1.0) << x << "," << y;
      }
    }
  }
}

std::vector<GoldenCase> AllCases() {
  std::vector<GoldenCase> cases;
  cases.push_back({"fan_vertex_colors", "fan", "12-triangle fan, vertex colours, 1x",
                   formats::ColorFormat::k_8_8_8_8, formats::MsaaSamples::k1x, BuildFan, CheckFan});
  for (const auto& [suffix, format] : {std::pair{"8888", formats::ColorFormat::k_8_8_8_8},
                                       std::pair{"7e3", formats::ColorFormat::k_2_10_10_10_FLOAT},
                                       std::pair{"gamma", formats::ColorFormat::k_8_8_8_8_GAMMA}}) {
    cases.push_back({std::string("blend_quads_") + suffix, "blend_quads",
                     "opaque panels with depth test, two overlapping BLEND quads sorted far to near", format,
                     formats::MsaaSamples::k1x, BuildBlendQuads, CheckWholeFrame});
  }
  cases.push_back({"msaa4_edge", "msaa_edge", "slanted triangle edges and a blended quad at 4x MSAA",
                   formats::ColorFormat::k_8_8_8_8, formats::MsaaSamples::k4x, BuildMsaaEdge, CheckMsaaEdge});
  cases.push_back({"textured_quads", "textured", "NEAREST-magnified and trilinear-minified textures",
                   formats::ColorFormat::k_8_8_8_8, formats::MsaaSamples::k1x, BuildTextured, CheckTextured});
  cases.push_back({"cull_and_mask", "cull_mask", "single/double-sided culling and a MASK alpha test",
                   formats::ColorFormat::k_8_8_8_8, formats::MsaaSamples::k1x, BuildCullMask, CheckCullMask});
  return cases;
}

raster::PassOutput Render(const GoldenCase& c, GoldenScene& g, raster::RendererOptions options = {}) {
  Scene& scene = g.scene();
  scene.bounds = ComputeBounds(scene.meshes);
  core::Expected<UnlitDraws> draws = BuildUnlitDraws(scene, scene.camera, 1.0f);
  EXPECT_TRUE(draws.has_value()) << (draws ? "" : draws.error().message);
  if (!draws) return {};
  raster::Renderer renderer(options);
  core::Expected<raster::PassOutput> frame =
      RenderUnlit(renderer, UnlitTargets(kSizePx, kSizePx, c.format, c.msaa), scene, *draws, kClear);
  EXPECT_TRUE(frame.has_value()) << (frame ? "" : frame.error().message);
  if (!frame) return {};
  return std::move(frame).value();
}

// ---------------------------------------------------------------------------------------------------------
// Independent checks, one test per case.

class GoldenProperties : public testing::TestWithParam<int> {};

TEST_P(GoldenProperties, Hold) {
  ASSERT_EQ(raster::RendererOptions{}.snap.pixel_center, raster::PixelCenter::kD3D9);  // WorldX's premise
  const GoldenCase c = AllCases()[static_cast<std::size_t>(GetParam())];
  GoldenScene g;
  c.build(g);
  const raster::PassOutput frame = Render(c, g);
  ASSERT_EQ(frame.colors.size(), 1u);
  c.check(c, g, frame.colors[0]);
  // The fast path's bytes do not depend on threads, and equal the reference path's.
  for (const auto& [threads, reference] : {std::pair{2, false}, std::pair{0, true}}) {
    raster::RendererOptions options;
    options.threads = threads;
    options.reference = reference;
    GoldenScene again;
    c.build(again);
    const raster::PassOutput other = Render(c, again, options);
    ASSERT_EQ(other.colors.size(), 1u);
    EXPECT_EQ(other.colors[0].words, frame.colors[0].words)
        << "threads " << threads << " reference " << reference;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenProperties, testing::Range(0, static_cast<int>(AllCases().size())),
                         [](const testing::TestParamInfo<int>& param_info) {
                           return AllCases()[static_cast<std::size_t>(param_info.param)].name;
                         });

// ---------------------------------------------------------------------------------------------------------
// The checksums.

const fs::path kGoldenDir = XS_GOLDEN_DIR;
const fs::path kFailureDir = XS_GOLDEN_FAILURE_DIR;

// Actual and expected display images and their difference (|a - e| x 8 per channel, alpha opaque), plus the
// actual raw bytes, under the build folder.
void WriteFailureImages(const GoldenCase& c, const raster::SurfaceImage& image,
                        const std::vector<uint8_t>& raw) {
  std::error_code ec;
  fs::create_directories(kFailureDir, ec);
  const core::ImageRgba8 actual = DisplayImage(image);
  const fs::path base = kFailureDir / c.name;
  (void)core::WriteImagePng8(base.string() + "-actual.png", actual);
  (void)core::WriteFileAtomically(base.string() + "-actual.raw", raw);
  core::Expected<core::ImageRgba8> expected = core::ReadImageRgba8((kGoldenDir / (c.name + ".png")).string());
  if (!expected || expected->width != actual.width || expected->height != actual.height) {
    std::fprintf(stderr, "golden %s: no expected PNG to compare with\n", c.name.c_str());
    return;
  }
  (void)core::WriteImagePng8(base.string() + "-expected.png", *expected);
  core::ImageRgba8 diff = actual;
  uint64_t differing = 0;
  for (std::size_t p = 0; p < diff.pixels.size(); p += 4) {
    bool any = false;
    for (std::size_t ch = 0; ch < 4; ++ch) {
      const int d =
          std::abs(static_cast<int>(actual.pixels[p + ch]) - static_cast<int>(expected->pixels[p + ch]));
      any |= d != 0;
      if (ch < 3) diff.pixels[p + ch] = static_cast<uint8_t>(std::min(255, d * 8));
    }
    diff.pixels[p + 3] = 255;
    differing += any;
  }
  (void)core::WriteImagePng8(base.string() + "-diff.png", diff);
  std::fprintf(stderr,
               "golden %s: %llu display pixels differ (raw bytes may differ where the display does not); "
               "images in %s\n",
               c.name.c_str(), static_cast<unsigned long long>(differing), kFailureDir.c_str());
}

TEST(Golden, RawBytesMatchTheManifest) {
  const std::vector<GoldenCase> cases = AllCases();
  const fs::path manifest_path = kGoldenDir / "manifest.json";
  if (GoldenUpdateMode()) {
    nlohmann::ordered_json manifest;
    manifest["comment"] =
        "Raw packed render-target bytes of the scenes in tests/scenes/golden_test.cpp (SurfaceImage::words, "
        "little-endian; the layout of `xenoscope render --raw`). Written by the update command in "
        "tests/golden/README.md only.";
    manifest["hash"] = "fnv1a64";
    manifest["goldens"] = nlohmann::ordered_json::array();
    std::vector<std::pair<std::string, core::ImageRgba8>> images;
    for (const GoldenCase& c : cases) {
      GoldenScene g;
      c.build(g);
      const raster::PassOutput frame = Render(c, g);
      ASSERT_EQ(frame.colors.size(), 1u);
      c.check(c, g, frame.colors[0]);  // never record a frame that fails its independent checks
      ASSERT_FALSE(HasFailure()) << "golden " << c.name << " fails its checks; nothing was updated";
      const std::vector<uint8_t> raw = RawBytes(frame.colors[0]);
      manifest["goldens"].push_back({{"name", c.name},
                                     {"scene", c.scene},
                                     {"description", c.description},
                                     {"format", std::string(formats::ColorFormatName(c.format))},
                                     {"msaa", formats::SampleCount(c.msaa)},
                                     {"width", kSizePx},
                                     {"height", kSizePx},
                                     {"raw_bytes", raw.size()},
                                     {"fnv1a64", Hex64(Fnv1a64(raw))}});
      images.emplace_back(c.name, DisplayImage(frame.colors[0]));
    }
    for (const auto& [name, image] : images) {
      const core::Status written = core::WriteImagePng8((kGoldenDir / (name + ".png")).string(), image);
      ASSERT_TRUE(written.has_value()) << written.error().message;
    }
    const std::string text = manifest.dump(2) + "\n";
    const core::Status written =
        core::WriteFileAtomically(manifest_path.string(), std::vector<uint8_t>(text.begin(), text.end()));
    ASSERT_TRUE(written.has_value()) << written.error().message;
    std::printf("updated %s (%zu goldens)\n", manifest_path.c_str(), cases.size());
    return;
  }

  ASSERT_TRUE(fs::exists(manifest_path))
      << manifest_path << " is missing; create it with: " << kGoldenUpdateCommand;
  const nlohmann::json manifest = nlohmann::json::parse(ReadText(manifest_path), nullptr, false);
  ASSERT_FALSE(manifest.is_discarded()) << manifest_path << " is not valid JSON";
  ASSERT_EQ(manifest.value("hash", ""), "fnv1a64");
  ASSERT_TRUE(manifest.contains("goldens") && manifest["goldens"].is_array());
  std::vector<std::string> listed;
  for (const nlohmann::json& entry : manifest["goldens"]) listed.push_back(entry.value("name", ""));
  std::vector<std::string> built;
  for (const GoldenCase& c : cases) built.push_back(c.name);
  EXPECT_EQ(listed, built) << "the manifest lists other scenes than the test builds; run "
                           << kGoldenUpdateCommand;

  for (const GoldenCase& c : cases) {
    const auto entry = std::find_if(manifest["goldens"].begin(), manifest["goldens"].end(),
                                    [&](const nlohmann::json& e) { return e.value("name", "") == c.name; });
    if (entry == manifest["goldens"].end()) continue;  // reported above
    EXPECT_EQ(entry->value("format", ""), formats::ColorFormatName(c.format)) << c.name;
    EXPECT_EQ(entry->value("msaa", 0u), formats::SampleCount(c.msaa)) << c.name;
    EXPECT_EQ(entry->value("width", 0u), kSizePx) << c.name;
    EXPECT_EQ(entry->value("height", 0u), kSizePx) << c.name;
    GoldenScene g;
    c.build(g);
    const raster::PassOutput frame = Render(c, g);
    ASSERT_EQ(frame.colors.size(), 1u);
    const std::vector<uint8_t> raw = RawBytes(frame.colors[0]);
    EXPECT_EQ(entry->value("raw_bytes", uint64_t{0}), raw.size()) << c.name;
    const std::string got = Hex64(Fnv1a64(raw));
    const std::string expected = entry->value("fnv1a64", "");
    if (got != expected) {
      WriteFailureImages(c, frame.colors[0], raw);
      ADD_FAILURE() << "golden " << c.name << ": raw bytes hash " << got << ", manifest " << expected
                    << "; images under " << kFailureDir
                    << "; if the change is intended: " << kGoldenUpdateCommand;
    }
  }
}

}  // namespace
}  // namespace xs::scenes
