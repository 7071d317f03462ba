// `xenoscope sh`: SH projection of environment maps written by the test as float EXRs. The maps' texel
// directions are transcribed here from sh_projection.h's comments (not taken from the library), so the test
// also checks that the command reads each layout the way the README documents it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "tests/cli/run_cli.h"

namespace xs::cli {
namespace {

using Rgb = std::array<double, 3>;
using Radiance = std::function<Rgb(double x, double y, double z)>;

constexpr double kPi = std::numbers::pi;

class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/xs_sh_cli_XXXXXX";
    path_ = mkdtemp(name);
  }
  ~TempDir() {
    for (const std::string& file : files_) std::remove(file.c_str());
    rmdir(path_.c_str());
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string File(const std::string& name) {
    files_.push_back(path_ + "/" + name);
    return files_.back();
  }

 private:
  std::string path_;
  std::vector<std::string> files_;
};

core::ImageRgba32f BlankImage(int width, int height, float value = 0.0f) {
  core::ImageRgba32f image;
  image.width = width;
  image.height = height;
  image.pixels.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, value);
  for (size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 1.0f;
  return image;
}

void SetPixel(core::ImageRgba32f& image, int x, int y, const Rgb& rgb) {
  const size_t base =
      (static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 4;
  for (size_t c = 0; c < 3; ++c) image.pixels[base + c] = static_cast<float>(rgb[c]);
}

// Equirect cell centres: longitude π at the left edge to −π at the right, latitude π/2 at the top.
core::ImageRgba32f EquirectOf(int height, const Radiance& f) {
  const int width = 2 * height;
  core::ImageRgba32f image = BlankImage(width, height);
  for (int row = 0; row < height; ++row) {
    const double lat = kPi / 2 - kPi * (row + 0.5) / height;
    for (int col = 0; col < width; ++col) {
      const double lon = kPi - 2 * kPi * (col + 0.5) / width;
      SetPixel(image, col, row,
               f(std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat)));
    }
  }
  return image;
}

// Direction of face texel (s, t) in [−1, 1]², D3D face order (sh_projection.h's table).
std::array<double, 3> CubeDirection(int face, double s, double t) {
  std::array<double, 3> d{};
  switch (face) {
    case 0:
      d = {1, -t, -s};
      break;
    case 1:
      d = {-1, -t, s};
      break;
    case 2:
      d = {s, 1, t};
      break;
    case 3:
      d = {s, -1, -t};
      break;
    case 4:
      d = {s, -t, 1};
      break;
    default:
      d = {-s, -t, -1};
      break;
  }
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return {d[0] / n, d[1] / n, d[2] / n};
}

// Face cell (column, row) in units of N: the strip puts face k at (k, 0); the cross is documented in the
// README as  . +Y . . / −X +Z +X −Z / . −Y . .
core::ImageRgba32f CubeOf(int face_size, bool cross, const Radiance& f, float unused_value = 0.0f) {
  const std::array<std::array<int, 2>, 6> cross_cell = {{{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}}};
  core::ImageRgba32f image =
      cross ? BlankImage(4 * face_size, 3 * face_size, unused_value) : BlankImage(6 * face_size, face_size);
  for (int face = 0; face < 6; ++face) {
    const int x0 = (cross ? cross_cell[face][0] : face) * face_size;
    const int y0 = (cross ? cross_cell[face][1] : 0) * face_size;
    for (int row = 0; row < face_size; ++row) {
      for (int col = 0; col < face_size; ++col) {
        const auto d = CubeDirection(face, 2 * (col + 0.5) / face_size - 1, 2 * (row + 0.5) / face_size - 1);
        SetPixel(image, x0 + col, y0 + row, f(d[0], d[1], d[2]));
      }
    }
  }
  return image;
}

// CS-phase basis, transcribed from sh_basis.h's table with K rebuilt from its formula.
std::array<double, 9> Basis(double x, double y, double z) {
  const double k0 = 0.5 / std::sqrt(kPi), k1 = std::sqrt(3.0) * k0, k2 = std::sqrt(15.0) * k0;
  const double k20 = std::sqrt(5.0) / (4 * std::sqrt(kPi)), k22 = k2 / 2;
  return {k0,
          -k1 * y,
          k1 * z,
          -k1 * x,
          k2 * x * y,
          -k2 * y * z,
          k20 * (3 * z * z - 1),
          -k2 * x * z,
          k22 * (x * x - y * y)};
}

// A band-limited RGB radiance with every coefficient non-zero, positive everywhere: its exact projection is
// kAnalytic itself.
constexpr std::array<Rgb, 9> kAnalytic = {{{3.0, 2.5, 2.0},
                                           {0.4, -0.3, 0.2},
                                           {-0.5, 0.6, 0.1},
                                           {0.3, 0.2, -0.4},
                                           {0.2, -0.1, 0.15},
                                           {-0.15, 0.25, 0.1},
                                           {0.3, 0.1, -0.2},
                                           {0.1, -0.2, 0.25},
                                           {-0.25, 0.15, 0.05}}};
Rgb Analytic(double x, double y, double z) {
  const std::array<double, 9> b = Basis(x, y, z);
  Rgb out{};
  for (size_t i = 0; i < 9; ++i) {
    for (size_t c = 0; c < 3; ++c) out[c] += kAnalytic[i][c] * b[i];
  }
  return out;
}

nlohmann::json RunJson(const std::string& args) {
  const test::CliResult result = test::RunCli(args);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  return nlohmann::json::parse(result.out);
}

double Coefficient(const nlohmann::json& j, int i, int c) {
  return j["coefficients"][static_cast<size_t>(i)]["rgb"][static_cast<size_t>(c)].get<double>();
}

const std::array<const char*, 6> kAxes = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

void ExpectOneErrorLine(const test::CliResult& result, const std::string& must_contain) {
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.out, "");
  EXPECT_EQ(result.err.rfind("xenoscope sh: ", 0), 0u) << result.err;
  ASSERT_FALSE(result.err.empty());
  EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << result.err;
  EXPECT_NE(result.err.find(must_contain), std::string::npos) << result.err;
}

// Tolerances: L00 is exact up to summation rounding (the texel solid angles are exact and sum to 4π) and the
// odd coefficients (bands 1 and 2, m != 0 ... every i but 0, 6, 8) cancel by the maps' symmetry. L6 and L8
// are the cell-centre rule's O(texel²) error: with texels of angular size h the band-2 integrand's variation
// over a texel gives |L6|, |L8| ≲ c·h²; measured 2.8e-3·c at h = π/32 (equirect 64x32). E/π inherits it
// through Â2 = π/4 (below 2.5e-4·c here); the stated bound is 1e-3·c.
TEST(ShCli, ConstantMapGivesOnlyL00AndExitRadianceC) {
  TempDir dir;
  const double c = 0.75;
  for (const char* layout : {"equirect", "cube-strip", "cube-cross"}) {
    const std::string path = dir.File(std::string(layout) + ".exr");
    const Radiance constant = [c](double, double, double) { return Rgb{c, c, c}; };
    const core::ImageRgba32f image = std::string(layout) == "equirect"
                                         ? EquirectOf(32, constant)
                                         : CubeOf(16, std::string(layout) == "cube-cross", constant);
    ASSERT_TRUE(core::WriteImageExr(path, image, core::ExrPixelType::kFloat).has_value());
    const nlohmann::json j = RunJson("sh --json " + path);  // auto layout
    EXPECT_EQ(j["layout"], layout);
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(Coefficient(j, 0, ch), 2 * std::sqrt(kPi) * c, 1e-12) << layout;
      for (int i = 1; i < 9; ++i) {
        const double tolerance = (i == 6 || i == 8) ? 5e-3 * c : 1e-12;
        EXPECT_NEAR(Coefficient(j, i, ch), 0.0, tolerance) << layout << " i=" << i;
      }
    }
    for (const char* axis : kAxes) {
      for (int ch = 0; ch < 3; ++ch) {
        EXPECT_NEAR(j["exit_radiance_over_pi"][axis][static_cast<size_t>(ch)].get<double>(), c, 1e-3 * c)
            << layout << " " << axis;
      }
    }
  }
}

TEST(ShCli, TextOutputListsCoefficientsAndAxes) {
  TempDir dir;
  const std::string path = dir.File("one.exr");
  ASSERT_TRUE(core::WriteImageExr(path, BlankImage(16, 8, 1.0f), core::ExrPixelType::kFloat).has_value());
  const test::CliResult result = test::RunCli("sh " + path);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  // L00 = 2√π = 3.5449077018110318, printed %.9g.
  EXPECT_NE(result.out.find("    0  0   0        3.5449077        3.5449077        3.5449077\n"),
            std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("    8  2   2 "), std::string::npos) << result.out;
  for (const char* axis : kAxes) {
    EXPECT_NE(result.out.find(std::string("   ") + axis + " "), std::string::npos) << axis << "\n"
                                                                                   << result.out;
  }
}

TEST(ShCli, BrightNearPlusYLightsUpwardFacingSurfaces) {
  TempDir dir;
  const std::string path = dir.File("zenith.exr");
  const Radiance zenith = [](double, double y, double) {
    return y > 0.9 ? Rgb{10, 10, 10} : Rgb{0.1, 0.1, 0.1};
  };
  ASSERT_TRUE(core::WriteImageExr(path, EquirectOf(64, zenith), core::ExrPixelType::kFloat).has_value());
  const nlohmann::json j = RunJson("sh --json " + path);
  for (size_t ch = 0; ch < 3; ++ch) {
    const double up = j["exit_radiance_over_pi"]["+Y"][ch].get<double>();
    const double down = j["exit_radiance_over_pi"]["-Y"][ch].get<double>();
    EXPECT_GT(up, down);
    EXPECT_GT(up, 1.0);  // the cap (Ω ≈ 0.2π) at 10 seen near normal incidence
    EXPECT_LT(Coefficient(j, 1, static_cast<int>(ch)), 0.0);  // y_1 = −K1·y: light from +Y makes L1 negative
    EXPECT_NEAR(j["exit_radiance_over_pi"]["+X"][ch].get<double>(),
                j["exit_radiance_over_pi"]["-X"][ch].get<double>(), 1e-9);
  }
}

// The same band-limited function as an equirect (128x64), a strip and a cross (faces 32x32): each projection
// recovers kAnalytic within the cell-centre rule's O(texel²) error, measured at most 7e-4 for these sizes
// (coefficients and E/π); the stated tolerance is 2e-3 absolute against coefficients of order 0.1..3, for
// each layout against kAnalytic and for the layouts against each other.
TEST(ShCli, StripAndCrossAgreeWithEquirect) {
  TempDir dir;
  const std::string equirect = dir.File("f_equirect.exr"), strip = dir.File("f_strip.exr"),
                    cross = dir.File("f_cross.exr");
  ASSERT_TRUE(
      core::WriteImageExr(equirect, EquirectOf(64, Analytic), core::ExrPixelType::kFloat).has_value());
  ASSERT_TRUE(
      core::WriteImageExr(strip, CubeOf(32, false, Analytic), core::ExrPixelType::kFloat).has_value());
  // Unused cross cells hold NaN: they must not be read.
  ASSERT_TRUE(core::WriteImageExr(cross, CubeOf(32, true, Analytic, std::numeric_limits<float>::quiet_NaN()),
                                  core::ExrPixelType::kFloat)
                  .has_value());
  const nlohmann::json je = RunJson("sh --json --layout equirect " + equirect);
  const nlohmann::json js = RunJson("sh --json --layout cube-strip " + strip);
  const nlohmann::json jc = RunJson("sh --json --layout cube-cross " + cross);
  EXPECT_EQ(js["face_size_px"], 32);
  EXPECT_EQ(jc["face_size_px"], 32);
  constexpr double kTolerance = 2e-3;
  for (int i = 0; i < 9; ++i) {
    for (int ch = 0; ch < 3; ++ch) {
      const double expected = kAnalytic[static_cast<size_t>(i)][static_cast<size_t>(ch)];
      EXPECT_NEAR(Coefficient(je, i, ch), expected, kTolerance) << "equirect i=" << i;
      EXPECT_NEAR(Coefficient(js, i, ch), expected, kTolerance) << "strip i=" << i;
      EXPECT_NEAR(Coefficient(jc, i, ch), expected, kTolerance) << "cross i=" << i;
      EXPECT_NEAR(Coefficient(js, i, ch), Coefficient(je, i, ch), kTolerance) << "strip vs equirect i=" << i;
      EXPECT_NEAR(Coefficient(jc, i, ch), Coefficient(je, i, ch), kTolerance) << "cross vs equirect i=" << i;
    }
  }
  for (const char* axis : kAxes) {
    for (size_t ch = 0; ch < 3; ++ch) {
      const double e = je["exit_radiance_over_pi"][axis][ch].get<double>();
      EXPECT_NEAR(js["exit_radiance_over_pi"][axis][ch].get<double>(), e, kTolerance) << axis;
      EXPECT_NEAR(jc["exit_radiance_over_pi"][axis][ch].get<double>(), e, kTolerance) << axis;
    }
  }
}

TEST(ShCli, MissingFileIsOneLine) {
  ExpectOneErrorLine(test::RunCli("sh /nonexistent/xs_no_such_map.exr"), "/nonexistent/xs_no_such_map.exr");
}

TEST(ShCli, UnreadableFileIsOneLine) {
  TempDir dir;
  const std::string path = dir.File("garbage.exr");
  std::ofstream(path, std::ios::binary) << "this is not an image\n";
  ExpectOneErrorLine(test::RunCli("sh " + path), path);
}

TEST(ShCli, WrongAspectIsOneLine) {
  TempDir dir;
  const std::string path = dir.File("square.exr");
  ASSERT_TRUE(core::WriteImageExr(path, BlankImage(12, 10, 1.0f), core::ExrPixelType::kFloat).has_value());
  ExpectOneErrorLine(test::RunCli("sh " + path), path);
  const std::string equirect = dir.File("two_to_one.exr");
  ASSERT_TRUE(core::WriteImageExr(equirect, BlankImage(16, 8, 1.0f), core::ExrPixelType::kFloat).has_value());
  const test::CliResult strip = test::RunCli("sh --layout cube-strip " + equirect);
  ExpectOneErrorLine(strip, "16x8 px is not 6:1");
  ExpectOneErrorLine(test::RunCli("sh --layout cube-cross " + equirect), equirect);
}

TEST(ShCli, NonFinitePixelsAreCountedAndLocated) {
  TempDir dir;
  const std::string path = dir.File("nan.exr");
  core::ImageRgba32f image = BlankImage(16, 8, 1.0f);
  SetPixel(image, 5, 2, {1, std::numeric_limits<double>::quiet_NaN(), 1});
  SetPixel(image, 9, 6, {std::numeric_limits<double>::infinity(), 1, 1});
  SetPixel(image, 3, 7, {1, 1, -std::numeric_limits<double>::infinity()});
  ASSERT_TRUE(core::WriteImageExr(path, image, core::ExrPixelType::kFloat).has_value());
  const test::CliResult result = test::RunCli("sh " + path);
  ExpectOneErrorLine(result, path);
  EXPECT_NE(result.err.find("3 pixels have NaN or Inf"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("(x, y) = (5, 2)"), std::string::npos) << result.err;
}

TEST(ShCli, BadLayoutNameIsRejected) {
  const test::CliResult result = test::RunCli("sh --layout sphere map.exr");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.out, "");
}

}  // namespace
}  // namespace xs::cli
