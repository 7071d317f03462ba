// The stops wedge (scenes/stops_wedge.h) and the range measured from it (compare/stops_wedge_measure.h): the
// fp32 frame holds exactly each column's emission (so shading does not interfere and the column lookup is
// right); for every scheme the range measured from rendered pixels agrees within 1/2 stop with the model
// (xenos_formats/exposure_range.h) on the wedge's columns, and with the model's full figure wherever the
// model's range fits the wedge — except the shipped dual max() reconstruction, whose measured range is
// documented to fall short (RT1's rounding wins below white); its -ldr variant agrees. `compare stops`
// carries both figures in summary.json.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "compare/compare_output.h"
#include "compare/compare_run.h"
#include "compare/stops_wedge_measure.h"
#include "frame/frame.h"
#include "scenes/builtin_scenes.h"
#include "scenes/stops_wedge.h"

namespace xs::compare {
namespace {

constexpr uint32_t kWidth = 256, kHeight = 144;

std::shared_ptr<const frame::PreparedScene> PreparedWedge() {
  static const std::shared_ptr<const frame::PreparedScene> prepared = [] {
    const std::optional<scenes::Scene> scene = scenes::MakeBuiltinScene("stops");
    EXPECT_TRUE(scene);
    frame::PrepareOptions options;
    options.prt_strata = 0;
    auto made = frame::PrepareScene(*scene, options);
    EXPECT_TRUE(made);
    return *made;
  }();
  return prepared;
}

frame::FrameResult Render(const formats::HdrScheme& scheme) {
  frame::FrameOptions options;
  options.scheme = scheme;
  options.width_px = kWidth;
  options.height_px = kHeight;
  options.exposure_stops = 0.0f;
  options.threads = 0;
  core::Expected<frame::FrameResult> result = frame::RenderFrame(*PreparedWedge(), options);
  EXPECT_TRUE(result) << (result ? "" : result.error().message);
  return std::move(*result);
}

TEST(StopsWedge, Fp32HoldsEachColumnsEmissionExactly) {
  const frame::FrameResult fp32 = Render(formats::HdrScheme{formats::HdrSchemeKind::kFp32, {}});
  for (int band = 0; band < scenes::StopsWedge::kBands; ++band) {
    for (int c = 0; c < scenes::StopsWedge::kColumnsPerStop; ++c) {
      const auto p =
          scenes::StopsWedge::CellPixel(band, c, scenes::StopsWedge::kColumnsPerStop, kWidth, kHeight);
      ASSERT_TRUE(p);
      const std::size_t at = (static_cast<std::size_t>(p->y) * kWidth + p->x) * 4;
      const float want = scenes::StopsWedge::BandRadiance(band, c);
      ASSERT_EQ(want, static_cast<float>(std::exp2(scenes::StopsWedge::BandStop(band) + (c + 0.5) / 64.0)));
      for (int ch = 0; ch < 3; ++ch) ASSERT_EQ(fp32.radiance.pixels[at + ch], want) << band << " " << c;
    }
  }
  // Too narrow a frame is refused, not misread.
  core::ImageRgba32f narrow;
  narrow.width = 100;
  narrow.height = 100;
  narrow.pixels.assign(100 * 100 * 4, 0.0f);
  EXPECT_FALSE(compare::MeasureStopsWedge(narrow, 0.0f, formats::HdrScheme{}));
}

TEST(StopsWedge, MeasuredRangeAgreesWithTheModelForEveryScheme) {
  const auto all = formats::AllHdrSchemes();
  std::vector<formats::HdrScheme> schemes(all.begin(), all.end());
  schemes.push_back(*formats::ParseHdrScheme("dual8+8-ldr"));
  schemes.push_back(*formats::ParseHdrScheme("dual8+10-ldr"));
  for (const formats::HdrScheme& scheme : schemes) {
    SCOPED_TRACE(scheme.Name());
    const frame::FrameResult frame = Render(scheme);
    const core::Expected<compare::WedgeRange> w = compare::MeasureStopsWedge(frame.radiance, 0.0f, scheme);
    ASSERT_TRUE(w) << w.error().message;
    const formats::ExposureRange model =
        formats::ComputeExposureRange(formats::ValueLadder::ForScheme(scheme));
    EXPECT_EQ(w->usable_stops_model, model.usable_stops);
    std::printf("%-12s measured %6.2f  model on the wedge %6.2f  model %6.2f\n", scheme.Name().c_str(),
                w->usable_stops_measured, w->usable_stops_model_in_wedge, w->usable_stops_model);
    const bool shipped_dual_max = scheme.kind == formats::HdrSchemeKind::kDual &&
                                  scheme.dual.reconstruction == formats::DualReconstruction::kMax;
    if (shipped_dual_max) {
      // RT1 * M rounds to M/255 (or M/1023) steps and max() takes it where it rounds up: below white the
      // reconstruction is as coarse as RT1, so no stop is usable although the model's ladder (RT0) has ~1.4.
      EXPECT_LT(w->usable_stops_measured, w->usable_stops_model - 0.5);
      EXPECT_NE(w->note.find("max(RT0, RT1*M)"), std::string::npos) << w->note;
      continue;
    }
    EXPECT_NEAR(w->usable_stops_measured, w->usable_stops_model_in_wedge, 0.5);
    if (scheme.kind == formats::HdrSchemeKind::kFp32 || scheme.kind == formats::HdrSchemeKind::k16f) {
      EXPECT_TRUE(w->wedge_limited);  // white at 2^11 (16f) or 2^123 (fp32), beyond the wedge's top
      EXPECT_NE(w->note.find("above the wedge's top"), std::string::npos) << w->note;
      // What the wedge can show: fp32 every column (33 stops); 16f from its first usable denormal binade
      // (step 2^-24: 1.5 % at 2^-18) up to the wedge's top at 2^9, ~27 stops.
      if (scheme.kind == formats::HdrSchemeKind::kFp32) {
        EXPECT_NEAR(w->usable_stops_measured, 33.0, 1e-9);
      } else {
        EXPECT_NEAR(w->usable_stops_measured, 9.0 + 18.0, 0.5);
      }
    } else {
      EXPECT_FALSE(w->wedge_limited);
      EXPECT_NEAR(w->usable_stops_measured, w->usable_stops_model, 0.5);
    }
  }
}

TEST(StopsWedge, CompareCarriesMeasuredAndModelInTheSummary) {
  char name[] = "/tmp/xs_stops_XXXXXX";
  const std::filesystem::path dir = mkdtemp(name);
  compare::CompareOptions options;
  options.schemes = {*formats::ParseHdrScheme("7e3")};
  options.width_px = kWidth;
  options.height_px = kHeight;
  options.exposure_stops = 0.0f;
  options.output_folder = (dir / "out").string();
  options.progress = false;
  options.prepared = PreparedWedge();
  const std::optional<scenes::Scene> scene = scenes::MakeBuiltinScene("stops");
  const core::Expected<compare::CompareReport> report = compare::RunCompare(*scene, options);
  ASSERT_TRUE(report) << report.error().message;
  const nlohmann::json j = nlohmann::json::parse(compare::ReportJson(*report));
  ASSERT_EQ(j["schemes"].size(), 2u);
  for (const auto& s : j["schemes"]) {
    ASSERT_TRUE(s.contains("usable_stops_measured")) << s["name"];
    ASSERT_TRUE(s.contains("usable_stops_model"));
  }
  EXPECT_NEAR(j["schemes"][1]["usable_stops_measured"].get<double>(), 2.91, 0.5);
  EXPECT_EQ(j["schemes"][1]["usable_stops_talk"], 3.0);
  EXPECT_NE(compare::ReportTable(*report).find("usable exposure range"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace xs::compare
