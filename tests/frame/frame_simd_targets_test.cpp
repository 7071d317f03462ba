// Whole frames do not depend on the SIMD target the shaders' lanes are dispatched to (shaders_cpp/lanes/):
// the hangar rendered with every Highway target compiled into the binary, at 1 and 3 threads, gives the
// same bytes in every target of the scheme and the same display image.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <vector>

#include "frame/frame.h"
#include "hwy/targets.h"
#include "scenes/builtin_scenes.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::frame {
namespace {

TEST(FrameSimdTargets, BytesDoNotDependOnTheSimdTargetOrThreads) {
  const std::optional<scenes::Scene> scene = scenes::MakeBuiltinScene("hangar");
  ASSERT_TRUE(scene);
  PrepareOptions prepare;
  prepare.prt_strata = 2;
  prepare.envmap_face_px = 16;
  prepare.sky_sh_face_px = 8;
  core::Expected<std::shared_ptr<const PreparedScene>> prepared = PrepareScene(*scene, prepare);
  ASSERT_TRUE(prepared) << prepared.error().message;
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_GE(targets.size(), 2u);
  for (const char* name : {"7e3", "dual8+8", "fp32"}) {
    FrameOptions options;
    options.scheme = *formats::ParseHdrScheme(name);
    options.width_px = 64;
    options.height_px = 48;
    options.exposure_stops = -10.0f;
    std::optional<FrameResult> first;
    for (size_t i = 0; i < targets.size(); ++i) {
      hwy::SetSupportedTargetsForTest(targets[i]);
      options.threads = i % 2 == 0 ? 1 : 3;
      core::Expected<FrameResult> frame = RenderFrame(**prepared, options);
      ASSERT_TRUE(frame) << frame.error().message;
      if (!first) {
        first = std::move(*frame);
        continue;
      }
      ASSERT_EQ(frame->targets.size(), first->targets.size());
      for (size_t t = 0; t < frame->targets.size(); ++t) {
        EXPECT_EQ(frame->targets[t].words, first->targets[t].words)
            << name << " target " << t << " on " << hwy::TargetName(targets[i]) << " vs "
            << hwy::TargetName(targets[0]);
      }
      EXPECT_EQ(frame->display.pixels, first->display.pixels)
          << name << " on " << hwy::TargetName(targets[i]);
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace xs::frame
