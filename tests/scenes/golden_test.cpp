// Golden images of the unlit path (scenes/unlit_draw.h through raster/): small scenes built in
// golden_cases_test_util.h, rendered, and compared on the raw packed render-target bytes against
// tests/golden/manifest.json (FNV-1a-64 of the bytes). Every scene also has independent checks that do not
// trust the goldens (golden_properties_test.cpp): an analytic oracle and byte-identity of the threaded and
// reference paths.
// Updating the goldens: see tests/golden/README.md (XS_UPDATE_GOLDENS=1, never automatic).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "core/image_io.h"
#include "raster/renderer.h"
#include "raster/surface_readout.h"
#include "tests/golden/golden_util.h"
#include "tests/scenes/golden_cases_test_util.h"

namespace xs::scenes {
namespace {

namespace fs = std::filesystem;

using golden_test::AllCases;
using golden_test::GoldenCase;
using golden_test::GoldenScene;
using golden_test::kSizePx;
using golden_test::Render;

// ---------------------------------------------------------------------------------------------------------
// Helpers: hash, raw bytes, display image.

// SurfaceImage::words as little-endian bytes: the layout of `xenoscope render --raw`.
using golden::Fnv1a64;
using golden::GoldenUpdateMode;
using golden::Hex64;
using golden::kGoldenUpdateCommand;
using golden::ReadText;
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
