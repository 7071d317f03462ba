// compare/compare_run.h on the built-in hangar at 128x72 (64x36 for the folder rules), prepared once: every
// file of every scheme is written, the summary's numbers are the metrics recomputed here from the written
// EXRs, the heat maps are ErrorHeatMap of them; and the output-folder rules: our folder is replaced whole, a
// foreign one is refused (replaced with force), an error leaves neither a folder nor a temporary behind.
#include "compare/compare_run.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "compare/compare_output.h"
#include "compare/metrics.h"
#include "core/image_io.h"
#include "scenes/builtin_scenes.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::compare {
namespace {

namespace fs = std::filesystem;

std::string ReadWhole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Names(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

const scenes::Scene& Hangar() {
  static const scenes::Scene scene = [] {
    std::optional<scenes::Scene> made = scenes::MakeBuiltinScene("hangar");
    if (!made) {
      ADD_FAILURE() << "no built-in hangar";
      return scenes::Scene{};
    }
    return *made;
  }();
  return scene;
}

// Prepared once for every test (light settings: the metrics do not need a converged bake).
std::shared_ptr<const frame::PreparedScene> PreparedHangar() {
  static const std::shared_ptr<const frame::PreparedScene> prepared = [] {
    frame::PrepareOptions options;
    options.prt_strata = 2;
    options.sun_strata = 1;
    options.envmap_face_px = 16;
    options.sky_sh_face_px = 8;
    options.threads = 2;
    core::Expected<std::shared_ptr<const frame::PreparedScene>> made = frame::PrepareScene(Hangar(), options);
    if (!made) {
      ADD_FAILURE() << made.error().message;
      return std::shared_ptr<const frame::PreparedScene>{};
    }
    return *made;
  }();
  return prepared;
}

class CompareRun : public testing::Test {
 protected:
  void SetUp() override {
    char dir_template[] = "/tmp/xs_compare_run_XXXXXX";
    dir_ = mkdtemp(dir_template);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Small and cheap: 64x36 (the summary test uses 128x72), the scene prepared once, two threads.
  CompareOptions Options(const std::string& folder, std::vector<std::string> schemes = {}) const {
    CompareOptions options;
    for (const std::string& name : schemes) options.schemes.push_back(*formats::ParseHdrScheme(name));
    options.width_px = 64;
    options.height_px = 36;
    options.threads = 2;
    options.output_folder = (dir_ / folder).string();
    options.progress = false;
    options.prepared = PreparedHangar();
    return options;
  }

  fs::path dir_;
};

std::vector<std::string> ExpectedFiles(const std::vector<std::string>& schemes) {
  std::vector<std::string> names = {kMarkerFileName, "raw", "summary.csv",
                                    "summary.json"};  // raw: raw_dump.h
  for (const std::string& s : schemes) {
    names.push_back(s + ".exr");
    names.push_back(s + ".png");
    names.push_back(s + "_error.png");
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST_F(CompareRun, EveryFileIsWrittenAndTheSummaryMatchesTheExrs) {
  CompareOptions options = Options("out");
  options.width_px = 128;
  options.height_px = 72;
  const core::Expected<CompareReport> report = RunCompare(Hangar(), options);
  ASSERT_TRUE(report) << report.error().message;
  std::vector<std::string> all;
  for (const formats::HdrScheme& s : formats::AllHdrSchemes()) all.push_back(s.Name());
  const fs::path out = dir_ / "out";
  EXPECT_EQ(Names(out), ExpectedFiles(all));
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"out"});  // no temporaries beside it
  EXPECT_FALSE(report->replaced_previous);

  const nlohmann::json summary = nlohmann::json::parse(ReadWhole(out / "summary.json"));
  EXPECT_EQ(summary["scene"], "hangar");
  EXPECT_EQ(summary["width"], 128);
  EXPECT_EQ(summary["exposure"], "auto");
  const float exposure = summary["exposure_stops"].get<float>();
  EXPECT_EQ(exposure, report->exposure_stops);
  ASSERT_EQ(summary["schemes"].size(), all.size());

  const core::Expected<core::ImageRgba32f> reference = core::ReadImage((out / "fp32.exr").string());
  ASSERT_TRUE(reference) << reference.error().message;
  ASSERT_EQ(reference->width, 128);
  ASSERT_EQ(reference->height, 72);
  std::vector<double> mean_errors;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const nlohmann::json& row = summary["schemes"][i];
    const std::string name = all[i];
    SCOPED_TRACE(name);
    ASSERT_EQ(row["name"], name);
    const core::Expected<core::ImageRgba32f> radiance = core::ReadImage((out / (name + ".exr")).string());
    ASSERT_TRUE(radiance) << radiance.error().message;
    MetricParams params;
    params.exposure_stops = exposure;
    const formats::Float3 max =
        formats::RoundTripRadiance(*formats::ParseHdrScheme(name), {1.0e30f, 1.0e30f, 1.0e30f});
    params.scheme_max_exposed = {max[0], max[1], max[2]};
    const SchemeMetrics m = ComputeMetrics(*reference, *radiance, params);
    EXPECT_EQ(row["pixels"].get<uint64_t>(), 128u * 72u);
    EXPECT_EQ(row["mean_relative_error"].get<double>(), m.mean_relative_error);
    EXPECT_EQ(row["max_relative_error"].get<double>(), m.max_relative_error);
    EXPECT_EQ(row["mean_relative_error_unclipped"].get<double>(), m.mean_relative_error_unclipped);
    EXPECT_EQ(row["clipped_px"].get<uint64_t>(), m.clipped_px);
    EXPECT_EQ(row["clipped_fraction"].get<double>(), m.clipped_fraction);
    EXPECT_EQ(row["nonfinite_px"].get<uint64_t>(), m.nonfinite_px);
    EXPECT_EQ(row["lit_px"].get<uint64_t>(), m.lit_px);
    EXPECT_EQ(row["distinct_rgb_dark"]["levels"].get<uint64_t>(), m.dark.levels);
    EXPECT_EQ(row["distinct_rgb_dark"]["reference_levels"].get<uint64_t>(), m.dark.reference_levels);
    EXPECT_EQ(row["distinct_rgb_dark"]["pixels"].get<uint64_t>(), m.dark.pixels);
    EXPECT_EQ(row["distinct_rgb_bright"]["levels"].get<uint64_t>(), m.bright.levels);
    EXPECT_EQ(row["distinct_rgb_bright"]["reference_levels"].get<uint64_t>(), m.bright.reference_levels);
    ASSERT_EQ(row["stops"].size(), m.stops.size());
    for (std::size_t b = 0; b < m.stops.size(); ++b) {
      EXPECT_EQ(row["stops"][b]["stop"].get<int>(), m.stops[b].stop);
      EXPECT_EQ(row["stops"][b]["pixels"].get<uint64_t>(), m.stops[b].pixels);
      EXPECT_EQ(row["stops"][b]["mean_relative_error"].get<double>(), m.stops[b].mean_relative_error);
    }
    // The mean relative error once more, written out here from the definition in compare/metrics.h
    // (e = max_c |t - r| / max(max_c r, 2^-12 / E), every pixel finite here), in double in pixel order, so
    // that the summary is checked against arithmetic that does not come from the code under test.
    {
      const double e_scale = std::exp2(static_cast<double>(exposure));
      double sum = 0.0;
      const std::size_t n = static_cast<std::size_t>(reference->width) * reference->height;
      for (std::size_t p = 0; p < n; ++p) {
        double diff = 0.0, brightest = 0.0;
        for (std::size_t c = 0; c < 3; ++c) {
          const double r = reference->pixels[p * 4 + c], t = radiance->pixels[p * 4 + c];
          diff = std::max(diff, std::abs(t - r));
          brightest = std::max(brightest, r);
        }
        sum += diff / std::max(brightest, std::exp2(-12.0) / e_scale);
      }
      EXPECT_NEAR(row["mean_relative_error"].get<double>(), sum / static_cast<double>(n),
                  1e-9 * (1.0 + sum / static_cast<double>(n)));
    }
    // Bytes and EDRAM tiles of the scheme's colour targets + D24S8 at 128x72 (xenos.md §4.1: 80x16-pixel
    // tiles, 64 bpp taking two): ceil(128/80) * ceil(72/16) = 10 tiles per 32-bpp surface.
    const uint32_t bytes = name == "fp32"                                         ? 16u
                           : (name == "7e3" || name == "10bit" || name == "8bit") ? 4u
                                                                                  : 8u;
    EXPECT_EQ(row["bytes_per_pixel"].get<uint32_t>(), bytes);
    EXPECT_EQ(row["edram_tiles"].get<uint32_t>(), 10u * (bytes / 4u) + 10u);
    EXPECT_EQ(row["predicated_passes"].get<uint32_t>(), 1u);
    // The heat map is ErrorHeatMap of the written EXRs, the display image is the frame's size.
    const core::Expected<core::ImageRgba8> heat =
        core::ReadImageRgba8((out / (name + "_error.png")).string());
    ASSERT_TRUE(heat) << heat.error().message;
    EXPECT_EQ(heat->pixels, ErrorHeatMap(*reference, *radiance, params).pixels);
    const core::Expected<core::ImageRgba8> display = core::ReadImageRgba8((out / (name + ".png")).string());
    ASSERT_TRUE(display) << display.error().message;
    EXPECT_EQ(display->width, 128);
    EXPECT_EQ(display->height, 72);
    mean_errors.push_back(m.mean_relative_error);
  }
  // fp32 against itself; fp16 is finer than 7e3 and 8-bit everywhere.
  EXPECT_EQ(mean_errors[0], 0.0);
  EXPECT_EQ(summary["schemes"][0]["clipped_px"].get<uint64_t>(), 0u);
  EXPECT_LT(mean_errors[1], mean_errors[2]);
  EXPECT_LT(mean_errors[1], mean_errors[4]);
  // summary.csv: a header and one row per scheme, in the same order.
  std::istringstream csv(ReadWhole(out / "summary.csv"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), all.size() + 1);
  for (std::size_t i = 0; i < all.size(); ++i)
    EXPECT_EQ(lines[i + 1].rfind(all[i] + ",", 0), 0u) << lines[i + 1];
  // The table has the heading and a row per scheme.
  const std::string table = ReportTable(*report);
  EXPECT_NE(table.find("mean rel err"), std::string::npos) << table;
  EXPECT_NE(table.find("dual8+10"), std::string::npos) << table;
}

TEST_F(CompareRun, AFixedExposureIsUsedForEveryScheme) {
  CompareOptions options = Options("fixed", {"7e3"});
  options.exposure_stops = -3.5f;
  const core::Expected<CompareReport> report = RunCompare(Hangar(), options);
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_FALSE(report->exposure_automatic);
  ASSERT_EQ(report->schemes.size(), 2u);  // fp32 is added first
  EXPECT_EQ(report->schemes[0].name, "fp32");
  for (const SchemeReport& s : report->schemes) EXPECT_EQ(s.stats.exposure_stops, -3.5f) << s.name;
  EXPECT_EQ(Names(dir_ / "fixed"), ExpectedFiles({"fp32", "7e3"}));
}

TEST_F(CompareRun, OurFolderIsReplacedWhole) {
  ASSERT_TRUE(RunCompare(Hangar(), Options("out", {"8bit"})));
  std::ofstream(dir_ / "out" / "stale.txt") << "old";
  const core::Expected<CompareReport> again = RunCompare(Hangar(), Options("out", {"7e3"}));
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_TRUE(again->replaced_previous);
  EXPECT_FALSE(again->replaced_foreign);
  EXPECT_EQ(Names(dir_ / "out"), ExpectedFiles({"fp32", "7e3"}));  // no 8bit files, no stale.txt
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"out"});
}

TEST_F(CompareRun, ATrailingSlashNamesTheSameFolder) {
  CompareOptions options = Options("out", {"8bit"});
  options.output_folder += "/";
  ASSERT_TRUE(RunCompare(Hangar(), options));
  EXPECT_EQ(Names(dir_ / "out"), ExpectedFiles({"fp32", "8bit"}));
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"out"});
  options.output_folder = (dir_ / ".").string();
  EXPECT_FALSE(RunCompare(Hangar(), options));
}

TEST_F(CompareRun, AForeignFolderIsRefusedUnlessForced) {
  fs::create_directory(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "notes.txt") << "keep";
  CompareFailure failure = CompareFailure::kOutput;
  const core::Expected<CompareReport> refused = RunCompare(Hangar(), Options("mine", {"8bit"}), &failure);
  ASSERT_FALSE(refused);
  EXPECT_EQ(failure, CompareFailure::kInput);
  EXPECT_NE(refused.error().message.find("not made by xenoscope compare"), std::string::npos)
      << refused.error().message;
  EXPECT_EQ(refused.error().message.find('\n'), std::string::npos);
  EXPECT_EQ(Names(dir_ / "mine"), std::vector<std::string>{"notes.txt"});
  // A plain file in the way is refused the same way.
  std::ofstream(dir_ / "file") << "x";
  EXPECT_FALSE(RunCompare(Hangar(), Options("file", {"8bit"})));
  EXPECT_EQ(ReadWhole(dir_ / "file"), "x");
  EXPECT_EQ(Names(dir_), (std::vector<std::string>{"file", "mine"}));

  CompareOptions forced = Options("mine", {"8bit"});
  forced.force = true;
  const core::Expected<CompareReport> replaced = RunCompare(Hangar(), forced);
  ASSERT_TRUE(replaced) << replaced.error().message;
  EXPECT_TRUE(replaced->replaced_foreign);
  EXPECT_EQ(Names(dir_ / "mine"), ExpectedFiles({"fp32", "8bit"}));
  EXPECT_EQ(Names(dir_), (std::vector<std::string>{"file", "mine"}));
}

TEST_F(CompareRun, AnErrorLeavesNoFolderAndNoTemporary) {
  // A frame the renderer refuses (wider than EDRAM's largest surface) fails after the temporary folder
  // exists.
  CompareOptions too_wide = Options("out", {"8bit"});
  too_wide.width_px = 100000;
  CompareFailure failure = CompareFailure::kOutput;
  const core::Expected<CompareReport> failed = RunCompare(Hangar(), too_wide, &failure);
  ASSERT_FALSE(failed);
  EXPECT_EQ(failure, CompareFailure::kInput);
  EXPECT_TRUE(Names(dir_).empty());
  // ... and an earlier result survives it untouched.
  ASSERT_TRUE(RunCompare(Hangar(), Options("out", {"8bit"})));
  const std::string before = ReadWhole(dir_ / "out" / "summary.json");
  EXPECT_FALSE(RunCompare(Hangar(), too_wide));
  EXPECT_EQ(ReadWhole(dir_ / "out" / "summary.json"), before);
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"out"});
  // A missing parent folder and a duplicate scheme are input errors before anything is written.
  EXPECT_FALSE(RunCompare(Hangar(), Options("no/such/out", {"8bit"})));
  CompareOptions twice = Options("twice", {"8bit", "8bit"});
  const core::Expected<CompareReport> duplicate = RunCompare(Hangar(), twice);
  ASSERT_FALSE(duplicate);
  EXPECT_NE(duplicate.error().message.find("twice"), std::string::npos);
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"out"});
}

}  // namespace
}  // namespace xs::compare
