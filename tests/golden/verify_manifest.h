// The frame-golden tests' one verification step: a manifest verified by the golden library exactly as
// `xenoscope golden verify MANIFEST` does (2 threads, failure images into build/<preset>/golden-failures/),
// every case expected to pass, with the update command in the failure message.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "golden/golden_run.h"

namespace xs::golden_test {

inline void ExpectManifestPasses(const std::filesystem::path& manifest) {
  golden::RunOptions options;
  options.out_folder = XS_GOLDEN_FAILURE_DIR;
  options.threads = 2;
  options.progress = false;
  std::string error;
  const golden::RunReport report = golden::Verify(manifest, options, &error);
  ASSERT_TRUE(error.empty()) << error;
  for (const golden::CaseResult& r : report.cases) {
    EXPECT_TRUE(r.outcome == golden::Outcome::kPass) << golden::CaseLine(r);
    if (r.outcome == golden::Outcome::kPass) std::printf("%s\n", golden::CaseLine(r).c_str());
  }
  EXPECT_EQ(report.exit_code, golden::kExitPass)
      << "if the change is intended: xenoscope golden update tests/golden/" << manifest.filename().string();
}

}  // namespace xs::golden_test
