// The golden tests' scene and analytic oracle (golden_test.cpp, golden_properties_test.cpp, through
// golden_cases_test_util.h): the orthographic 64 x 64 golden camera, shapes placed in window pixels, and an
// oracle that knows which samples each shape covers (exact integer edge tests on the 1/16 px grid, samples on
// an edge skipped) and what colour they must hold (EncodePixel / DecodePixel of xenos_formats, the blend
// written out here). Test-only.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "raster/renderer.h"
#include "raster/surface_readout.h"
#include "scenes/scene.h"
#include "scenes/unlit_draw.h"
#include "tests/golden/golden_util.h"
#include "xenos_formats/pwl_gamma.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::scenes::golden_test {

using golden::Hex64;
using raster::SampleBits;

// ---------------------------------------------------------------------------------------------------------
// The golden camera: orthographic, 64 x 64 px, world x, y in [-1, 1] map to clip x, y exactly. With the D3D9
// pixel centre (window = (ndc * 0.5 + 0.5) * 64 + 0.5, setup.cpp) a window coordinate w on the 1/16 px grid
// is the world coordinate (w - 32.5) / 32, exact in binary32, so shapes are placed in window pixels.

inline constexpr uint32_t kSizePx = 64;

inline float WorldX(double window_x) { return static_cast<float>((window_x - 32.5) / 32.0); }
inline float WorldY(double window_y) { return static_cast<float>((32.5 - window_y) / 32.0); }

inline SceneCamera GoldenCamera() {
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
inline Side Classify(const std::vector<WindowPoint>& outline, int64_t sx, int64_t sy) {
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
inline std::vector<raster::SampleOffset> CheckedSampleOffsets(formats::MsaaSamples msaa) {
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
inline formats::Float4 AlphaBlendOver(const formats::Float4& src, const formats::Float4& dst) {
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
inline std::vector<OracleSample> OracleFrame(const std::vector<OracleShape>& shapes,
                                             formats::ColorFormat format, formats::MsaaSamples msaa,
                                             const formats::Float4& clear) {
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
inline uint64_t ExpectMatchesOracle(const raster::SurfaceImage& image,
                                    const std::vector<OracleSample>& oracle,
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

}  // namespace xs::scenes::golden_test
