// The project's frame goldens (tests/golden/frames.json): both built-in scenes under every HDR scheme through
// the whole frame, verified by the golden library exactly as `xenoscope golden verify
// tests/golden/frames.json` does: the raw packed targets' FNV-1a-64 must match exactly (no display
// tolerance: the shaders use the project's own transcendentals, not libm, so the bytes are the same on every
// machine and SIMD target). Failure images go to
// build/release/golden-failures/. The frame's behaviour is checked without goldens in
// tests/frame/frame_test.cpp; these guard against unintended change. Updating: tests/golden/README.md
// (`xenoscope golden update tests/golden/frames.json`).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "golden/golden_run.h"
#include "golden/manifest.h"
#include "tests/golden/verify_manifest.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::golden {
namespace {

namespace fs = std::filesystem;

TEST(Golden, FramesMatchTheManifest) {
  const fs::path manifest = fs::path(XS_GOLDEN_DIR) / "frames.json";
  // Every scheme of both built-in scenes is covered (the manifest is regenerable but must not shrink).
  const core::Expected<golden::Manifest> loaded = golden::LoadManifest(manifest);
  ASSERT_TRUE(loaded) << loaded.error().message;
  ASSERT_EQ(loaded->cases.size(), 2u * formats::AllHdrSchemes().size());
  for (const char* scene : {"hangar", "outdoor"}) {
    for (const formats::HdrScheme& scheme : formats::AllHdrSchemes()) {
      const std::string name = std::string("frame_") + scene + "_" + scheme.Name();
      bool found = false;
      for (const golden::CaseSpec& c : loaded->cases) {
        if (c.name != name) continue;
        found = true;
        EXPECT_EQ(c.scene, scene);
        ASSERT_TRUE(c.scheme);
        EXPECT_EQ(c.scheme->Name(), scheme.Name());
        EXPECT_TRUE(c.exposure_stops.has_value()) << name << ": a fixed exposure (no meter, no libm on it)";
        EXPECT_FALSE(c.expected_failure) << name;
        EXPECT_FALSE(c.tolerance.has_value()) << name << ": frame goldens are exact checksums";
      }
      EXPECT_TRUE(found) << name;
    }
  }
  golden_test::ExpectManifestPasses(manifest);
}

// The frames under --envmap (tests/golden/envmap_frames.json): both map layouts of the one reader
// (scenes/environment_map.h), each case at a fixed exposure.
TEST(Golden, EnvmapFramesMatchTheManifest) {
  const fs::path manifest = fs::path(XS_GOLDEN_DIR) / "envmap_frames.json";
  const core::Expected<golden::Manifest> loaded = golden::LoadManifest(manifest);
  ASSERT_TRUE(loaded) << loaded.error().message;
  ASSERT_EQ(loaded->cases.size(), 2u);
  for (const golden::CaseSpec& c : loaded->cases) {
    EXPECT_FALSE(c.envmap.empty()) << c.name;
    EXPECT_TRUE(c.exposure_stops.has_value()) << c.name << ": a fixed exposure (no meter, no libm on it)";
  }
  golden_test::ExpectManifestPasses(manifest);
}

}  // namespace
}  // namespace xs::golden
