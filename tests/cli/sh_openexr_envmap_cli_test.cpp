// `xenoscope sh` on environment maps in OpenEXR's own conventions (ImfEnvmap.h), written here through the
// OpenEXR library with the `envmap` attribute: the pixel -> direction rule of every texel comes from
// Imf::CubeMap / Imf::LatLongMap, not from xenoscope. The same analytic radiance written as an OpenEXR
// cube, as an OpenEXR lat-long and as a cell-centred equirect (no attribute) must project to the same SH.
#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfEnvmap.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>

#include <array>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "tests/cli/cli_fixtures.h"
#include "tests/cli/run_cli.h"

namespace xs::cli {
namespace {

using Rgb = std::array<float, 3>;

// Smooth, positive, with no symmetry that would hide a mirrored or swapped face.
Rgb Radiance(double x, double y, double z) {
  const double r = std::sqrt(x * x + y * y + z * z);
  x /= r, y /= r, z /= r;
  const double lobe = std::exp(4.0 * (0.48 * x + 0.6 * y - 0.64 * z - 1.0));
  return {static_cast<float>(1.0 + 0.6 * x + 0.3 * y - 0.45 * z + 0.5 * x * y + 2.0 * lobe),
          static_cast<float>(0.8 - 0.4 * y * z + 0.35 * x * z + 0.25 * (x * x - y * y)),
          static_cast<float>(0.5 + 0.3 * z + 0.2 * x * x)};
}

// Writes a float RGB EXR; `envmap` adds the attribute.
void WriteExr(const std::string& path, int width, int height, const std::vector<Rgb>& pixels,
              std::optional<Imf::Envmap> envmap) {
  Imf::Header header(width, height);
  for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
  if (envmap) Imf::addEnvmap(header, *envmap);
  Imf::OutputFile file(path.c_str(), header);
  Imf::FrameBuffer frame;
  const size_t stride = sizeof(Rgb);
  auto* base = reinterpret_cast<char*>(const_cast<Rgb*>(pixels.data()));
  frame.insert("R", Imf::Slice(Imf::FLOAT, base, stride, stride * static_cast<size_t>(width)));
  frame.insert("G", Imf::Slice(Imf::FLOAT, base + 4, stride, stride * static_cast<size_t>(width)));
  frame.insert("B", Imf::Slice(Imf::FLOAT, base + 8, stride, stride * static_cast<size_t>(width)));
  file.setFrameBuffer(frame);
  file.writePixels(height);
}

// The cube in OpenEXR's layout, every texel placed and aimed by the library. `mirror` flips every face
// left-right (a wrong orientation the test must be able to see).
std::vector<Rgb> ExrCube(int n, bool mirror = false) {
  const Imath::Box2i dw(Imath::V2i(0, 0), Imath::V2i(n - 1, 6 * n - 1));
  std::vector<Rgb> pixels(static_cast<size_t>(6 * n * n));
  for (int face = 0; face < 6; ++face) {
    const auto f = static_cast<Imf::CubeMapFace>(face);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const Imath::V2f in_face(static_cast<float>(i), static_cast<float>(j));
        const Imath::V2f p = Imf::CubeMap::pixelPosition(f, dw, in_face);
        const Imath::V3f d = Imf::CubeMap::direction(f, dw, in_face);
        int x = static_cast<int>(p.x);
        if (mirror) x = n - 1 - x;
        pixels[static_cast<size_t>(p.y) * static_cast<size_t>(n) + static_cast<size_t>(x)] =
            Radiance(d.x, d.y, d.z);
      }
    }
  }
  return pixels;
}

std::vector<Rgb> ExrLatLong(int w, int h) {
  const Imath::Box2i dw(Imath::V2i(0, 0), Imath::V2i(w - 1, h - 1));
  std::vector<Rgb> pixels(static_cast<size_t>(w * h));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Imath::V3f d =
          Imf::LatLongMap::direction(dw, Imath::V2f(static_cast<float>(x), static_cast<float>(y)));
      pixels[static_cast<size_t>(y * w + x)] = Radiance(d.x, d.y, d.z);
    }
  }
  return pixels;
}

// Cell-centred equirect, transcribed from the README: longitude π − 2π(x + ½)/W, latitude π/2 − π(y + ½)/H.
std::vector<Rgb> CellEquirect(int w, int h) {
  constexpr double kPi = std::numbers::pi;
  std::vector<Rgb> pixels(static_cast<size_t>(w * h));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double lon = kPi - 2.0 * kPi * (x + 0.5) / w, lat = kPi / 2.0 - kPi * (y + 0.5) / h;
      pixels[static_cast<size_t>(y * w + x)] =
          Radiance(std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat));
    }
  }
  return pixels;
}

struct ShResult {
  std::string layout;
  std::vector<double> values;  // 9 x RGB
};

ShResult Sh(const std::string& path, const std::string& extra = "") {
  const test::CliResult r = test::RunCli("sh --json " + extra + " '" + path + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ShResult out;
  if (r.exit_code != 0) return out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  out.layout = j["layout"];
  for (const auto& c : j["coefficients"]) {
    for (int k = 0; k < 3; ++k) out.values.push_back(c["rgb"][k]);
  }
  return out;
}

double MaxDifference(const ShResult& a, const ShResult& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.values.size() && i < b.values.size(); ++i) {
    worst = std::max(worst, std::abs(a.values[i] - b.values[i]));
  }
  return a.values.size() == 27 && b.values.size() == 27 ? worst : 1e9;
}

class ShOpenExrEnvmap : public test::TempFolderTest {};

TEST_F(ShOpenExrEnvmap, CubeAndLatLongInOpenExrsLayoutsMatchTheEquirect) {
  const std::string cube = Path("cube.exr"), latlong = Path("latlong.exr"), equirect = Path("equirect.exr");
  WriteExr(cube, 48, 6 * 48, ExrCube(48), Imf::ENVMAP_CUBE);
  WriteExr(latlong, 192, 96, ExrLatLong(192, 96), Imf::ENVMAP_LATLONG);
  WriteExr(equirect, 512, 256, CellEquirect(512, 256), std::nullopt);
  const ShResult c = Sh(cube), l = Sh(latlong), e = Sh(equirect);
  EXPECT_EQ(c.layout, "exr-cube");
  EXPECT_EQ(l.layout, "exr-latlong");
  EXPECT_EQ(e.layout, "equirect");
  // L_0 of the map is about 4; measured differences 0.9e-4 .. 3.8e-4 (quadrature error), a mirrored face
  // 0.05+.
  EXPECT_LT(MaxDifference(c, e), 1e-3);
  EXPECT_LT(MaxDifference(l, e), 1e-3);
  EXPECT_LT(MaxDifference(c, l), 1e-3);
}

TEST_F(ShOpenExrEnvmap, MirroredFacesAreSeen) {
  const std::string good = Path("good.exr"), mirrored = Path("mirrored.exr");
  WriteExr(good, 32, 6 * 32, ExrCube(32), Imf::ENVMAP_CUBE);
  WriteExr(mirrored, 32, 6 * 32, ExrCube(32, /*mirror=*/true), Imf::ENVMAP_CUBE);
  EXPECT_GT(MaxDifference(Sh(good), Sh(mirrored)), 0.05);
}

TEST_F(ShOpenExrEnvmap, UntaggedOneBySixIsOpenExrsCube) {
  const std::string tagged = Path("tagged.exr"), untagged = Path("untagged.exr");
  WriteExr(tagged, 8, 48, ExrCube(8), Imf::ENVMAP_CUBE);
  WriteExr(untagged, 8, 48, ExrCube(8), std::nullopt);
  const ShResult a = Sh(tagged), b = Sh(untagged);
  EXPECT_EQ(b.layout, "exr-cube");
  EXPECT_EQ(MaxDifference(a, b), 0.0);
}

TEST_F(ShOpenExrEnvmap, TheAttributeBeatsTheAspectAndLayoutBeatsTheAttribute) {
  // A 2:1 file tagged latlong is read with OpenEXR's point texels, not as a cell-centred equirect.
  const std::string path = Path("latlong.exr");
  WriteExr(path, 16, 8, ExrLatLong(16, 8), Imf::ENVMAP_LATLONG);
  EXPECT_EQ(Sh(path).layout, "exr-latlong");
  EXPECT_EQ(Sh(path, "--layout equirect").layout, "equirect");
  EXPECT_GT(MaxDifference(Sh(path), Sh(path, "--layout equirect")), 1e-4);
}

TEST_F(ShOpenExrEnvmap, ACubeAttributeOnTheWrongShapeIsOneLine) {
  const std::string path = Path("bad.exr");
  WriteExr(path, 16, 8, ExrLatLong(16, 8), Imf::ENVMAP_CUBE);
  const test::CliResult r = test::RunCli("sh '" + path + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.exr"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("envmap attribute says cube"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

}  // namespace
}  // namespace xs::cli
