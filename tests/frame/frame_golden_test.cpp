// Frame-level golden images: both built-in scenes under every HDR scheme (frame/frame.h), compared on the
// raw packed render-target bytes of the scheme (FNV-1a-64 of every target, target 0 first, in the layout of
// `xenoscope render --raw`) against tests/golden/frames.json, with the display PNG beside each entry for
// humans. Shaded frames call libm (exp, pow, sin, cos), whose last bit may differ between machines, so when
// the checksum differs the display image is compared with the checked-in PNG under the documented
// tolerance (docs/architecture.md): at most 1 code per channel in at most 0.1 % of the pixels; anything
// beyond fails. Independent checks of the frame (the round trip per scheme, blending outcomes, exposure,
// culling) live in frame_test.cpp; these goldens guard against unintended change. Updating:
// tests/golden/README.md.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/image_io.h"
#include "frame/frame.h"
#include "raster/surface_image.h"
#include "scenes/builtin_scenes.h"
#include "tests/golden/golden_util.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs {
namespace {

namespace fs = std::filesystem;

const fs::path kGoldenDir = XS_GOLDEN_DIR;
const fs::path kFailureDir = XS_GOLDEN_FAILURE_DIR;

// The settings every golden frame shares (also written into the manifest, and checked on reading).
constexpr uint32_t kWidthPx = 192, kHeightPx = 108;
constexpr uint32_t kPrtStrata = 4;
const std::map<std::string, float> kExposureStops = {{"hangar", -10.0f}, {"outdoor", -13.0f}};

struct GoldenFrame {
  std::string name;  // frame_<scene>_<scheme>
  uint64_t hash = 0;
  size_t bytes = 0;
  ImageRgba8 display;
};

std::vector<GoldenFrame> RenderAll() {
  std::vector<GoldenFrame> frames;
  for (const auto& [scene_name, stops] : kExposureStops) {
    const std::optional<Scene> scene = MakeBuiltinScene(scene_name);
    EXPECT_TRUE(scene) << scene_name;
    if (!scene) continue;
    frame::PrepareOptions prepare;
    prepare.prt_strata = kPrtStrata;
    const Expected<std::shared_ptr<const frame::PreparedScene>> prepared =
        frame::PrepareScene(*scene, prepare);
    EXPECT_TRUE(prepared) << (prepared ? "" : prepared.error().message);
    if (!prepared) continue;
    for (const HdrScheme& scheme : AllHdrSchemes()) {
      frame::FrameOptions options;
      options.scheme = scheme;
      options.width_px = kWidthPx;
      options.height_px = kHeightPx;
      options.exposure_stops = stops;
      options.threads = 2;
      const Expected<frame::FrameResult> result = frame::RenderFrame(**prepared, options);
      EXPECT_TRUE(result) << (result ? "" : result.error().message);
      if (!result) continue;
      GoldenFrame g;
      g.name = "frame_" + scene_name + "_" + scheme.Name();
      uint64_t hash = 0xcbf29ce484222325ull;
      for (const raster::SurfaceImage& target : result->targets) {
        const std::vector<uint8_t> bytes = raster::SurfaceBytesLittleEndian(target);
        hash = Fnv1a64(bytes, hash);
        g.bytes += bytes.size();
      }
      g.hash = hash;
      g.display = result->display;
      frames.push_back(std::move(g));
    }
  }
  return frames;
}

// Pixels (any channel) that differ, and whether any channel differs by more than one code.
struct DisplayDiff {
  size_t pixels = 0;
  int max_code = 0;
};

DisplayDiff CompareDisplay(const ImageRgba8& a, const ImageRgba8& b) {
  DisplayDiff d;
  if (a.width != b.width || a.height != b.height) return {static_cast<size_t>(-1), 255};
  for (size_t i = 0; i < a.pixels.size(); i += 4) {
    bool differs = false;
    for (size_t c = 0; c < 4; ++c) {
      const int delta = std::abs(static_cast<int>(a.pixels[i + c]) - static_cast<int>(b.pixels[i + c]));
      d.max_code = std::max(d.max_code, delta);
      differs = differs || delta != 0;
    }
    d.pixels += differs;
  }
  return d;
}

TEST(Golden, FramesMatchTheManifest) {
  const std::vector<GoldenFrame> frames = RenderAll();
  ASSERT_EQ(frames.size(), kExposureStops.size() * AllHdrSchemes().size());
  const fs::path manifest_path = kGoldenDir / "frames.json";
  if (GoldenUpdateMode()) {
    nlohmann::ordered_json manifest;
    manifest["comment"] =
        "Frame goldens of tests/frame/frame_golden_test.cpp: raw packed targets (every target of the scheme, "
        "target 0 first, little-endian words) hashed with FNV-1a-64; PNGs are the display images. Update "
        "with: " +
        std::string(kGoldenUpdateCommand);
    manifest["hash"] = "fnv1a64";
    manifest["settings"] = {{"width", kWidthPx},
                            {"height", kHeightPx},
                            {"prt_strata", kPrtStrata},
                            {"exposure_stops", kExposureStops},
                            {"msaa", 1},
                            {"bloom", true},
                            {"display", "pwl"}};
    manifest["tolerance"] = "on a checksum mismatch: display within 1 code in at most 0.1 % of pixels";
    manifest["goldens"] = nlohmann::ordered_json::array();
    for (const GoldenFrame& g : frames) {
      const std::string png = g.name + ".png";
      ASSERT_TRUE(WriteImagePng8((kGoldenDir / png).string(), g.display));
      manifest["goldens"].push_back(
          {{"name", g.name}, {"bytes", g.bytes}, {"fnv1a64", Hex64(g.hash)}, {"png", png}});
    }
    const std::string text = manifest.dump(2) + "\n";
    ASSERT_TRUE(WriteFileAtomically(manifest_path.string(), std::vector<uint8_t>(text.begin(), text.end())));
    std::printf("updated %s (%zu frame goldens)\n", manifest_path.c_str(), frames.size());
    return;
  }
  ASSERT_TRUE(fs::exists(manifest_path))
      << manifest_path << " is missing; create it with: " << kGoldenUpdateCommand;
  const nlohmann::json manifest = nlohmann::json::parse(ReadText(manifest_path), nullptr, false);
  ASSERT_FALSE(manifest.is_discarded()) << manifest_path << " is not valid JSON";
  ASSERT_EQ(manifest.value("hash", ""), "fnv1a64");
  ASSERT_EQ(manifest["settings"].value("width", 0u), kWidthPx)
      << "settings changed: " << kGoldenUpdateCommand;
  ASSERT_EQ(manifest["settings"].value("height", 0u), kHeightPx);
  ASSERT_EQ(manifest["settings"].value("prt_strata", 0u), kPrtStrata);
  std::map<std::string, nlohmann::json> entries;
  for (const nlohmann::json& e : manifest["goldens"]) entries[e.value("name", "")] = e;
  EXPECT_EQ(entries.size(), frames.size()) << "the manifest lists other frames: " << kGoldenUpdateCommand;
  for (const GoldenFrame& g : frames) {
    SCOPED_TRACE(g.name);
    const auto it = entries.find(g.name);
    if (it == entries.end()) {
      ADD_FAILURE() << g.name << " is not in " << manifest_path << ": " << kGoldenUpdateCommand;
      continue;
    }
    EXPECT_EQ(it->second.value("bytes", size_t{0}), g.bytes);
    if (it->second.value("fnv1a64", "") == Hex64(g.hash)) continue;
    // Checksum differs: the libm fallback on the display image.
    const Expected<ImageRgba8> expected = ReadImageRgba8((kGoldenDir / (g.name + ".png")).string());
    ASSERT_TRUE(expected) << expected.error().message;
    const DisplayDiff d = CompareDisplay(g.display, *expected);
    const size_t pixels = static_cast<size_t>(kWidthPx) * kHeightPx;
    const bool within = d.max_code <= 1 && d.pixels * 1000 <= pixels;
    if (!within) {
      fs::create_directories(kFailureDir);
      (void)WriteImagePng8((kFailureDir / (g.name + "-actual.png")).string(), g.display);
      (void)WriteImagePng8((kFailureDir / (g.name + "-expected.png")).string(), *expected);
      if (expected->width == g.display.width && expected->height == g.display.height) {
        ImageRgba8 diff = g.display;  // |actual - expected| x 8 per channel, alpha opaque
        for (size_t i = 0; i < diff.pixels.size(); ++i)
          diff.pixels[i] =
              i % 4 == 3
                  ? uint8_t{255}
                  : static_cast<uint8_t>(std::min(255, 8 * std::abs(static_cast<int>(g.display.pixels[i]) -
                                                                    static_cast<int>(expected->pixels[i]))));
        (void)WriteImagePng8((kFailureDir / (g.name + "-diff.png")).string(), diff);
      }
      ADD_FAILURE() << g.name << ": raw checksum " << Hex64(g.hash) << " != manifest "
                    << it->second.value("fnv1a64", "") << ", and the display differs in " << d.pixels
                    << " pixels by up to " << d.max_code
                    << " codes (tolerance: 1 code in 0.1 %); actual, expected and diff images under "
                    << kFailureDir << "; if the change is intended: " << kGoldenUpdateCommand;
    }
  }
}

}  // namespace
}  // namespace xs
