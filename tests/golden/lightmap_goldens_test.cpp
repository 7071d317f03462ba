// The light-mapped frame goldens (tests/golden/lightmap_frames.json): the built-in scenes lit by their light
// maps (issue 10 item 8), baked on first use at draft quality into the build tree's light-map cache, sampled
// as floats and as Halo's DXT5 pages; verified exactly as `xenoscope golden verify` does. The light map's own
// correctness is tested without goldens (tests/bake/, tests/frame/lightmap_frame_test.cpp); these guard the
// whole light-mapped frame against unintended change. Updating: tests/golden/README.md.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

#include "frame/lightmap_cache.h"
#include "golden/golden_run.h"
#include "golden/manifest.h"
#include "tests/golden/verify_manifest.h"

namespace xs::golden {
namespace {

namespace fs = std::filesystem;

TEST(Golden, LightmappedFramesMatchTheManifest) {
  // One cache for every test of the build (the CLI tests use the same folder); the lock file serialises
  // bakes.
  ASSERT_EQ(setenv(frame::kLightmapCacheEnv, XS_LIGHTMAP_CACHE_DIR, 1), 0);
  const fs::path manifest = fs::path(XS_GOLDEN_DIR) / "lightmap_frames.json";
  const core::Expected<golden::Manifest> loaded = golden::LoadManifest(manifest);
  ASSERT_TRUE(loaded) << loaded.error().message;
  ASSERT_GE(loaded->cases.size(), 3u);
  bool dxt5 = false;
  for (const golden::CaseSpec& c : loaded->cases) {
    EXPECT_NE(c.lightmap, "none") << c.name << ": every case here is light-mapped";
    EXPECT_TRUE(c.scheme.has_value()) << c.name;
    EXPECT_TRUE(c.exposure_stops.has_value()) << c.name << ": a fixed exposure";
    EXPECT_FALSE(c.tolerance.has_value()) << c.name << ": exact checksums";
    dxt5 = dxt5 || c.lightmap_source == "dxt5";
  }
  EXPECT_TRUE(dxt5) << "one case samples the DXT5 pages";
  golden_test::ExpectManifestPasses(manifest);
}

}  // namespace
}  // namespace xs::golden
