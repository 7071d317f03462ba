// `--envmap` maps in OpenEXR's own conventions (ImfEnvmap.h), read through the one reader `sh` also uses
// (scenes/environment_map_layout.h): cubes and lat-long maps written here through the OpenEXR library, every
// texel placed and aimed by Imf::CubeMap / Imf::LatLongMap from an analytic radiance, never by xenoscope.
// The frame's sampler must return the written texels at the library's texel directions and the analytic
// radiance between them, and agree with the same function written as a cell-centred equirect.
#include <gtest/gtest.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfEnvmap.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "frame/environment.h"
#include "scenes/environment_map.h"

namespace xs::frame {
namespace {

using Rgb = std::array<float, 3>;

// Smooth, positive, with no symmetry that would hide a mirrored, rotated or swapped face.
Rgb Radiance(double x, double y, double z) {
  const double r = std::sqrt(x * x + y * y + z * z);
  x /= r, y /= r, z /= r;
  return {static_cast<float>(1.0 + 0.6 * x + 0.3 * y - 0.45 * z + 0.5 * x * y),
          static_cast<float>(0.8 - 0.4 * y * z + 0.35 * x * z + 0.25 * (x * x - y * y)),
          static_cast<float>(0.5 + 0.3 * z + 0.2 * x * x)};
}

std::filesystem::path Folder() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("xs_openexr_envmap_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  return dir;
}

void WriteExr(const std::string& path, int width, int height, const std::vector<Rgb>& pixels,
              std::optional<Imf::Envmap> envmap) {
  Imf::Header header(width, height);
  for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
  if (envmap) Imf::addEnvmap(header, *envmap);
  Imf::OutputFile file(path.c_str(), header);
  Imf::FrameBuffer frame;
  const size_t stride = sizeof(Rgb), row = stride * static_cast<size_t>(width);
  auto* base = reinterpret_cast<char*>(const_cast<Rgb*>(pixels.data()));
  frame.insert("R", Imf::Slice(Imf::FLOAT, base, stride, row));
  frame.insert("G", Imf::Slice(Imf::FLOAT, base + 4, stride, row));
  frame.insert("B", Imf::Slice(Imf::FLOAT, base + 8, stride, row));
  file.setFrameBuffer(frame);
  file.writePixels(height);
}

struct Texel {
  int x, y;        // image pixel
  Imath::V3f dir;  // the library's direction of it
};

std::vector<Texel> CubeTexels(int n) {
  const Imath::Box2i dw(Imath::V2i(0, 0), Imath::V2i(n - 1, 6 * n - 1));
  std::vector<Texel> texels;
  for (int face = 0; face < 6; ++face) {
    const auto f = static_cast<Imf::CubeMapFace>(face);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Imath::V2f in_face(static_cast<float>(i), static_cast<float>(j));
        const Imath::V2f p = Imf::CubeMap::pixelPosition(f, dw, in_face);
        texels.push_back(
            {static_cast<int>(p.x), static_cast<int>(p.y), Imf::CubeMap::direction(f, dw, in_face)});
      }
  }
  return texels;
}

std::vector<Texel> LatLongTexels(int w, int h) {
  const Imath::Box2i dw(Imath::V2i(0, 0), Imath::V2i(w - 1, h - 1));
  std::vector<Texel> texels;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      texels.push_back(
          {x, y, Imf::LatLongMap::direction(dw, Imath::V2f(static_cast<float>(x), static_cast<float>(y)))});
  return texels;
}

std::vector<Rgb> Pixels(int w, int h, const std::vector<Texel>& texels) {
  std::vector<Rgb> pixels(static_cast<size_t>(w * h));
  for (const Texel& t : texels)
    pixels[static_cast<size_t>(t.y * w + t.x)] = Radiance(t.dir.x, t.dir.y, t.dir.z);
  return pixels;
}

// Cell-centred equirect (sky_map.h): longitude pi - 2pi(x + 1/2)/W, latitude pi/2 - pi(y + 1/2)/H.
std::vector<Rgb> CellEquirect(int w, int h) {
  constexpr double kPi = std::numbers::pi;
  std::vector<Rgb> pixels(static_cast<size_t>(w * h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double lon = kPi - 2.0 * kPi * (x + 0.5) / w, lat = kPi / 2.0 - kPi * (y + 0.5) / h;
      pixels[static_cast<size_t>(y * w + x)] =
          Radiance(std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat));
    }
  return pixels;
}

scenes::EnvironmentMapImage Read(const std::string& path) {
  core::Expected<scenes::EnvironmentMapImage> map = scenes::ReadEnvironmentMap(path);
  EXPECT_TRUE(map) << (map ? "" : map.error().message);
  return map ? *map : scenes::EnvironmentMapImage{};
}

// The largest |sample - analytic| over many random directions.
double WorstAnalyticError(const scenes::EnvironmentMapImage& map) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const glm::dvec3 d(g(rng), g(rng), g(rng));
    const glm::dvec3 v = scenes::SampleEnvironmentMap(map, d);
    const Rgb want = Radiance(d.x, d.y, d.z);
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(v[c] - want[static_cast<size_t>(c)]));
  }
  return worst;
}

TEST(OpenExrEnvironmentMap, TaggedCubeSamplesAreTheLibrarysTexels) {
  constexpr int kN = 16;
  const std::string path = (Folder() / "cube.exr").string();
  const std::vector<Texel> texels = CubeTexels(kN);
  const std::vector<Rgb> pixels = Pixels(kN, 6 * kN, texels);
  WriteExr(path, kN, 6 * kN, pixels, Imf::ENVMAP_CUBE);
  const scenes::EnvironmentMapImage map = Read(path);
  ASSERT_EQ(map.layout, scenes::EnvironmentMapLayout::kOpenExrCube);
  ASSERT_EQ(map.width_px, static_cast<uint32_t>(kN));
  for (const Texel& t : texels) {
    const glm::dvec3 v = scenes::SampleEnvironmentMap(map, glm::dvec3(t.dir.x, t.dir.y, t.dir.z));
    const Rgb& want = pixels[static_cast<size_t>(t.y * kN + t.x)];
    // The library's directions are binary32, so a sample lands within ~1e-6 texel of the point.
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(v[c], want[static_cast<size_t>(c)], 1e-5) << t.x << " " << t.y;
  }
  // Between the texels: bilinear interpolation error of a smooth function of values about 1, measured
  // 4.8e-3 at N = 16 (a mirrored or turned face: 0.3 and more).
  EXPECT_LT(WorstAnalyticError(map), 1e-2);
  std::filesystem::remove_all(Folder());
}

TEST(OpenExrEnvironmentMap, TaggedLatLongSamplesAreTheLibrarysTexels) {
  constexpr int kW = 48, kH = 24;
  const std::string path = (Folder() / "latlong.exr").string();
  const std::vector<Texel> texels = LatLongTexels(kW, kH);
  const std::vector<Rgb> pixels = Pixels(kW, kH, texels);
  WriteExr(path, kW, kH, pixels, Imf::ENVMAP_LATLONG);
  const scenes::EnvironmentMapImage map = Read(path);
  ASSERT_EQ(map.layout, scenes::EnvironmentMapLayout::kOpenExrLatLong);  // the attribute beats the 2:1 shape
  for (const Texel& t : texels) {
    if (t.y == 0 || t.y == kH - 1) continue;  // the pole rows: every column is the same direction
    const glm::dvec3 v = scenes::SampleEnvironmentMap(map, glm::dvec3(t.dir.x, t.dir.y, t.dir.z));
    const Rgb& want = pixels[static_cast<size_t>(t.y * kW + t.x)];
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(v[c], want[static_cast<size_t>(c)], 1e-5) << t.x << " " << t.y;
  }
  EXPECT_LT(WorstAnalyticError(map), 2e-2);
  std::filesystem::remove_all(Folder());
}

TEST(OpenExrEnvironmentMap, CubeLatLongAndEquirectOfOneFunctionAgree) {
  const std::string cube = (Folder() / "cube.exr").string(), untagged = (Folder() / "untagged.exr").string(),
                    latlong = (Folder() / "latlong.exr").string(),
                    equirect = (Folder() / "equirect.exr").string();
  WriteExr(cube, 32, 6 * 32, Pixels(32, 6 * 32, CubeTexels(32)), Imf::ENVMAP_CUBE);
  WriteExr(untagged, 32, 6 * 32, Pixels(32, 6 * 32, CubeTexels(32)), std::nullopt);
  WriteExr(latlong, 128, 64, Pixels(128, 64, LatLongTexels(128, 64)), Imf::ENVMAP_LATLONG);
  WriteExr(equirect, 128, 64, CellEquirect(128, 64), std::nullopt);
  const scenes::EnvironmentMapImage c = Read(cube), u = Read(untagged), l = Read(latlong), e = Read(equirect);
  EXPECT_EQ(u.layout, scenes::EnvironmentMapLayout::kOpenExrCube);  // H = 6W without the attribute
  EXPECT_EQ(e.layout, scenes::EnvironmentMapLayout::kEquirect);
  EXPECT_EQ(u.rgb, c.rgb);
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const glm::dvec3 d(g(rng), g(rng), g(rng));
    const glm::dvec3 vc = scenes::SampleEnvironmentMap(c, d), vl = scenes::SampleEnvironmentMap(l, d),
                     ve = scenes::SampleEnvironmentMap(e, d);
    for (int k = 0; k < 3; ++k)
      worst = std::max({worst, std::abs(vc[k] - ve[k]), std::abs(vl[k] - ve[k]), std::abs(vc[k] - vl[k])});
  }
  // Values are about 1; interpolation error of these sizes is a few 1e-3; a mirrored face is 0.3+.
  EXPECT_LT(worst, 1e-2);
  std::filesystem::remove_all(Folder());
}

TEST(OpenExrEnvironmentMap, ACubeAttributeOnTheWrongShapeNamesTheFile) {
  const std::string path = (Folder() / "bad.exr").string();
  WriteExr(path, 16, 8, Pixels(16, 8, LatLongTexels(16, 8)), Imf::ENVMAP_CUBE);
  const core::Expected<scenes::EnvironmentMapImage> map = scenes::ReadEnvironmentMap(path);
  ASSERT_FALSE(map);
  EXPECT_NE(map.error().message.find("bad.exr"), std::string::npos) << map.error().message;
  EXPECT_NE(map.error().message.find("envmap attribute says cube"), std::string::npos) << map.error().message;
  std::filesystem::remove_all(Folder());
}

}  // namespace
}  // namespace xs::frame
