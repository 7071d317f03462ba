// `xenoscope bake tables` and `xenoscope bake sky`: the files they write, read back with core/image_io.h, and
// their one-line errors. The sky's expected values come from shaders_cpp/math/sky_preetham.h; its pixel
// directions are transcribed here from sky_map.h's comments (OpenEXR lat-long, cell centres), not taken from
// the library.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "shaders_cpp/math/sky_preetham.h"
#include "tests/cli/run_cli.h"

namespace xs::cli {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/xs_bake_cli_XXXXXX";
    path_ = mkdtemp(name);
  }
  ~TempDir() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& Path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }
  std::vector<std::string> Entries() const {
    std::vector<std::string> names;
    for (const fs::directory_entry& entry : fs::directory_iterator(path_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::string path_;
};

bool AllFinite(const core::ImageRgba32f& image) {
  return std::all_of(image.pixels.begin(), image.pixels.end(), [](float v) { return std::isfinite(v); });
}

int CountLines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(BakeTablesCli, WritesThreeFloatExrsOfTheRequestedSize) {
  TempDir dir;
  const test::CliResult result =
      test::RunCli("bake tables --resolution 8x8 --quadrature 32 --out " + dir.Path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  const std::vector<std::string> expected = {"area_specular_c78d78.exr", "area_specular_cc0236.exr",
                                             "area_specular_dd0236.exr"};
  EXPECT_EQ(dir.Entries(), expected);  // no partial files left beside them
  for (const std::string& name : expected) {
    EXPECT_NE(result.out.find(dir.File(name)), std::string::npos) << result.out;
    core::Expected<core::ImageRgba32f> image = core::ReadImage(dir.File(name));
    ASSERT_TRUE(image) << image.error().message;
    EXPECT_EQ(image->width, 8);
    EXPECT_EQ(image->height, 8);
    EXPECT_TRUE(AllFinite(*image)) << name;
  }
  EXPECT_NE(result.out.find("8x8 px"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find(" s\n"), std::string::npos) << result.out;
  // C0 (the cosine-weighted lobe's DC term) is positive everywhere.
  core::Expected<core::ImageRgba32f> cc = core::ReadImage(dir.File("area_specular_cc0236.exr"));
  ASSERT_TRUE(cc);
  for (size_t i = 0; i < cc->pixels.size(); i += 4) EXPECT_GT(cc->pixels[i], 0.0f);
}

TEST(BakeTablesCli, ResolutionIsRoughnessByView) {
  TempDir dir;
  const test::CliResult result =
      test::RunCli("bake tables --resolution 4x8 --quadrature 16 --out " + dir.Path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  core::Expected<core::ImageRgba32f> image = core::ReadImage(dir.File("area_specular_dd0236.exr"));
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_EQ(image->width, 8);   // view samples
  EXPECT_EQ(image->height, 4);  // roughness samples
}

TEST(BakeTablesCli, ErrorsAreOneLineExitTwoAndWriteNothing) {
  TempDir dir;
  const std::vector<std::string> cases = {
      "--resolution 8", "--resolution 0x8", "--resolution 8x2000", "--resolution huge",
      "--quadrature 0", "--quadrature abc", "--quadrature 100000",
  };
  for (const std::string& args : cases) {
    const test::CliResult result = test::RunCli("bake tables " + args + " --out " + dir.Path());
    EXPECT_EQ(result.exit_code, 2) << args;
    EXPECT_EQ(result.err.rfind("xenoscope bake tables: ", 0), 0u) << args << ": " << result.err;
    EXPECT_EQ(CountLines(result.err), 1) << args << ": " << result.err;
    EXPECT_EQ(result.out, "") << args;
    EXPECT_TRUE(dir.Entries().empty()) << args;
  }
  const test::CliResult missing = test::RunCli("bake tables --out " + dir.File("missing"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err.rfind("xenoscope bake tables: ", 0), 0u) << missing.err;
  EXPECT_EQ(CountLines(missing.err), 1) << missing.err;
  EXPECT_TRUE(dir.Entries().empty());
}

// Pixel-centre direction of an equirect cell (sky_map.h: λ = π(1 − 2u), φ = π(½ − v)).
glm::dvec3 CellDirection(int x, int y, int width, int height) {
  const double lon = kPi * (1.0 - 2.0 * (x + 0.5) / width);
  const double lat = kPi * (0.5 - (y + 0.5) / height);
  return {std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat)};
}

glm::dvec3 PixelRgb(const core::ImageRgba32f& image, int x, int y) {
  const size_t base =
      (static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 4;
  return {image.pixels[base], image.pixels[base + 1], image.pixels[base + 2]};
}

void ExpectPixelMatchesPreetham(const core::ImageRgba32f& image, const shaders::PreethamSky& sky, int x,
                                int y) {
  const glm::dvec3 expected =
      shaders::PreethamSkyRgbKcdM2(sky, CellDirection(x, y, image.width, image.height)) *
      shaders::kSceneRadiancePerKcdM2;
  const glm::dvec3 actual = PixelRgb(image, x, y);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(actual[c], expected[c], 1e-6 * std::abs(expected[c]) + 1e-9)
        << "pixel (" << x << ", " << y << ") channel " << c;
  }
}

TEST(BakeSkyCli, PreethamEquirectMatchesTheModel) {
  TempDir dir;
  const std::string out = dir.File("sky.exr");
  const double turbidity = 3.0, elevation_deg = 30.0;
  const test::CliResult result =
      test::RunCli("bake sky --turbidity 3 --sun-elevation 30 --width 64 --out " + out);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find(out), std::string::npos) << result.out;
  core::Expected<core::ImageRgba32f> image = core::ReadImage(out);
  ASSERT_TRUE(image) << image.error().message;
  ASSERT_EQ(image->width, 64);
  ASSERT_EQ(image->height, 32);
  EXPECT_TRUE(AllFinite(*image));

  // Azimuth 0: the sun lies towards +Z, the centre of the image.
  const double e = elevation_deg * kPi / 180.0;
  const shaders::PreethamSky sky = shaders::MakePreethamSky(turbidity, {0.0, std::sin(e), std::cos(e)});
  const int horizon_row = image->height / 2 - 1;  // the last row above the horizon
  for (int x : {0, 7, 16, 31, 32, 48, 63}) {
    ExpectPixelMatchesPreetham(*image, sky, x, 0);
    ExpectPixelMatchesPreetham(*image, sky, x, horizon_row);
    ExpectPixelMatchesPreetham(*image, sky, x, 8);
  }
  // Brighter toward the sun: at the horizon, the +Z column beats the −Z column (the left edge).
  const glm::dvec3 toward = PixelRgb(*image, 31, horizon_row), away = PixelRgb(*image, 0, horizon_row);
  EXPECT_GT(shaders::Rec709Luminance(toward), 1.5 * shaders::Rec709Luminance(away));
  // Below the horizon: black ground.
  EXPECT_EQ(PixelRgb(*image, 31, image->height - 1), glm::dvec3(0.0));
}

TEST(BakeSkyCli, AzimuthTurnsTheSunTowardsX) {
  TempDir dir;
  const std::string out = dir.File("sky_x.exr");
  const test::CliResult result =
      test::RunCli("bake sky --turbidity 2.5 --sun-elevation 10 --sun-azimuth 90 --width 32 --out " + out);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  core::Expected<core::ImageRgba32f> image = core::ReadImage(out);
  ASSERT_TRUE(image) << image.error().message;
  ASSERT_EQ(image->width, 32);
  ASSERT_EQ(image->height, 16);
  const double e = 10.0 * kPi / 180.0;
  const shaders::PreethamSky sky = shaders::MakePreethamSky(2.5, {std::cos(e), std::sin(e), 0.0});
  ExpectPixelMatchesPreetham(*image, sky, 7, 7);
  ExpectPixelMatchesPreetham(*image, sky, 23, 7);
  // +X is a quarter of the way across (column 7/8), −X three quarters (23/24).
  EXPECT_GT(shaders::Rec709Luminance(PixelRgb(*image, 7, 7)),
            shaders::Rec709Luminance(PixelRgb(*image, 23, 7)));
}

TEST(BakeSkyCli, SunDiskCieAndShOptions) {
  TempDir dir;
  const std::string plain = dir.File("plain.exr"), disk = dir.File("disk.exr");
  ASSERT_EQ(test::RunCli("bake sky --turbidity 3 --sun-elevation 45 --model cie --width 64 --out " + plain)
                .exit_code,
            0);
  const test::CliResult with_disk = test::RunCli(
      "bake sky --turbidity 3 --sun-elevation 45 --model cie --width 64 --sun-disk --sh --out " + disk);
  ASSERT_EQ(with_disk.exit_code, 0) << with_disk.err;
  EXPECT_NE(with_disk.out.find("SH coefficients"), std::string::npos) << with_disk.out;
  core::Expected<core::ImageRgba32f> a = core::ReadImage(plain), b = core::ReadImage(disk);
  ASSERT_TRUE(a && b);
  double sum_a = 0, sum_b = 0;
  for (size_t i = 0; i < a->pixels.size(); i += 4) sum_a += a->pixels[i + 1];
  for (size_t i = 0; i < b->pixels.size(); i += 4) sum_b += b->pixels[i + 1];
  EXPECT_GT(sum_b, sum_a);  // the disk adds light
  // CIE is grey: R = G = B.
  const glm::dvec3 zenith = PixelRgb(*a, 10, 0);
  EXPECT_EQ(zenith.r, zenith.g);
  EXPECT_EQ(zenith.g, zenith.b);
}

TEST(BakeSkyCli, DefaultFileName) {
  const std::string name = "sky_T2.5_e12.exr";  // written in the test's working folder
  std::error_code error;
  fs::remove(name, error);
  const test::CliResult result = test::RunCli("bake sky --turbidity 2.5 --sun-elevation 12 --width 16");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  core::Expected<core::ImageRgba32f> image = core::ReadImage(name);
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_EQ(image->width, 16);
  EXPECT_EQ(image->height, 8);
  fs::remove(name, error);
}

TEST(BakeSkyCli, ErrorsAreOneLineExitTwoAndWriteNothing) {
  TempDir dir;
  const std::string out = " --out " + dir.File("sky.exr");
  const std::vector<std::string> cases = {
      "--turbidity 0.5 --sun-elevation 30" + out,
      "--turbidity 31 --sun-elevation 30" + out,
      "--turbidity abc --sun-elevation 30" + out,
      "--turbidity nan --sun-elevation 30" + out,
      "--sun-elevation 30" + out,
      "--turbidity 3" + out,
      "--turbidity 3 --sun-elevation 91" + out,
      "--turbidity 3 --sun-elevation -90.5" + out,
      "--turbidity 3 --sun-elevation 30 --sun-azimuth x" + out,
      "--turbidity 3 --sun-elevation 30 --width 14" + out,
      "--turbidity 3 --sun-elevation 30 --width 33" + out,
      "--turbidity 3 --sun-elevation 30 --width 8194" + out,
      "--turbidity 3 --sun-elevation 30 --width 64px" + out,
      "--turbidity 3 --sun-elevation 30 --model hosek" + out,
      "--turbidity 3 --sun-elevation 30 --out " + dir.File("sky.png"),
      "--turbidity 3 --sun-elevation 30 --out " + dir.File("missing/sky.exr"),
  };
  for (const std::string& args : cases) {
    const test::CliResult result = test::RunCli("bake sky " + args);
    EXPECT_EQ(result.exit_code, 2) << args;
    EXPECT_EQ(result.err.rfind("xenoscope bake sky: ", 0), 0u) << args << ": " << result.err;
    EXPECT_EQ(CountLines(result.err), 1) << args << ": " << result.err;
    EXPECT_EQ(result.out, "") << args;
    EXPECT_TRUE(dir.Entries().empty()) << args;
  }
}

}  // namespace
}  // namespace xs::cli
