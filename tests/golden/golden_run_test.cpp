// The golden library (golden/): update then verify passes; every outcome and its idiff exit status (pass,
// warn, fail, size mismatch, file error, expected failure); a changed pixel fails with actual, expected and
// diff images whose diff is checked pixel by pixel here; the tolerance rule's thresholds on hand-made images;
// manifest errors naming the file and the JSON location; JUnit XML accepted by a strict XML parser (xmllint,
// Debian libxml2-utils) with one testcase per case and the diff image as an attachment.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/image_io.h"
#include "golden/golden_run.h"
#include "golden/manifest.h"
#include "golden/tolerance.h"

namespace xs::golden {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteAll(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

core::ImageRgba8 Solid(int w, int h, uint8_t v) {
  core::ImageRgba8 image;
  image.width = w;
  image.height = h;
  image.pixels.assign(static_cast<std::size_t>(w * h * 4), v);
  return image;
}

// --- the tolerance rule on hand-made images ----------------------------------------------------------------

TEST(GoldenTolerance, FailPercentHardFailAndWarnLikeIdiff) {
  const core::ImageRgba8 expected = Solid(10, 100, 100);  // 1000 pixels
  core::ImageRgba8 actual = expected;
  actual.pixels[0] = 102;          // pixel 0: error 2 (R)
  actual.pixels[4 * 1 + 3] = 101;  // pixel 1: error 1 (alpha counts too)
  golden::ToleranceRule rule;
  rule.fail = 0;
  rule.fail_percent = 0.2;  // 2 of 1000 pixels over 0 is 0.2 %: not more than 0.2 %
  golden::DisplayDiff d = golden::JudgeDisplay(actual, expected, rule);
  EXPECT_EQ(d.differing_px, 2u);
  EXPECT_EQ(d.max_error, 2);
  EXPECT_EQ(d.over_fail_px, 2u);
  EXPECT_EQ(d.verdict, golden::Verdict::kPass);
  rule.fail_percent = 0.1;
  EXPECT_EQ(golden::JudgeDisplay(actual, expected, rule).verdict, golden::Verdict::kFail);
  rule.fail = 1;  // only pixel 0 is over 1: 0.1 %, not more
  EXPECT_EQ(golden::JudgeDisplay(actual, expected, rule).verdict, golden::Verdict::kPass);
  rule.hard_fail = 1;  // pixel 0 is over the hard limit
  EXPECT_EQ(golden::JudgeDisplay(actual, expected, rule).verdict, golden::Verdict::kFail);
  rule.hard_fail = 2;
  rule.warn = 0;  // 2 pixels over 0 > 0 %
  EXPECT_EQ(golden::JudgeDisplay(actual, expected, rule).verdict, golden::Verdict::kWarn);
  rule.warn_percent = 0.5;
  rule.hard_warn = 1;
  EXPECT_EQ(golden::JudgeDisplay(actual, expected, rule).verdict, golden::Verdict::kWarn);
  rule.hard_warn = 2;
  EXPECT_EQ(golden::JudgeDisplay(actual, expected, rule).verdict, golden::Verdict::kPass);
  // Today's frame rule: at most 1 code in at most 0.1 % of the pixels.
  golden::ToleranceRule frames;
  frames.fail = 0;
  frames.fail_percent = 0.1;
  frames.hard_fail = 1;
  core::ImageRgba8 one = expected;
  one.pixels[8] = 99;  // one pixel, one code
  EXPECT_EQ(golden::JudgeDisplay(one, expected, frames).verdict, golden::Verdict::kPass);
  one.pixels[8] = 98;  // two codes
  EXPECT_EQ(golden::JudgeDisplay(one, expected, frames).verdict, golden::Verdict::kFail);
}

TEST(GoldenTolerance, DifferenceImageIsEightTimesTheCodeDifference) {
  const core::ImageRgba8 expected = Solid(2, 1, 100);
  core::ImageRgba8 actual = expected;
  actual.pixels[1] = 103;  // G of pixel 0: 3 codes
  actual.pixels[4] = 0;    // R of pixel 1: 100 codes -> clamped
  actual.pixels[7] = 0;    // alpha: the diff stays opaque
  const core::ImageRgba8 diff = golden::DifferenceImage(actual, expected);
  EXPECT_EQ(diff.pixels, (std::vector<uint8_t>{0, 24, 0, 255, 255, 0, 0, 255}));
}

// --- whole runs
// ---------------------------------------------------------------------------------------------

class GoldenRunTest : public testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/xs_golden_XXXXXX";
    dir_ = mkdtemp(name);
    manifest_ = dir_ / "goldens.json";
    // Two quick unlit cases of the built-in outdoor scene (an 8-bit and a 7e3 target) and a note kept.
    WriteAll(manifest_, R"({
  "comment": "kept by update",
  "hash": "fnv1a64",
  "defaults": { "scene": "outdoor", "width": 48, "height": 27 },
  "cases": [
    { "name": "b_8888", "format": "8_8_8_8" },
    { "name": "a_7e3", "format": "2_10_10_10_float", "msaa": 2 }
  ]
}
)");
    options_.out_folder = dir_ / "out";
    options_.progress = false;
    options_.threads = 1;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  golden::RunReport Run(bool update) {
    error_.clear();
    return update ? golden::Update(manifest_, options_, &error_)
                  : golden::Verify(manifest_, options_, &error_);
  }
  json Manifest() const { return json::parse(ReadAll(manifest_)); }
  void Save(const json& j) const { WriteAll(manifest_, j.dump(2)); }
  const golden::CaseResult& Case(const golden::RunReport& r, const std::string& name) {
    for (const golden::CaseResult& c : r.cases)
      if (c.name == name) return c;
    static golden::CaseResult none;
    ADD_FAILURE() << "no case " << name;
    return none;
  }

  fs::path dir_, manifest_;
  golden::RunOptions options_;
  std::string error_;
};

TEST_F(GoldenRunTest, UpdateThenVerifyPassesAndKeepsTheManifest) {
  const golden::RunReport updated = Run(true);
  ASSERT_EQ(updated.exit_code, 0) << error_;
  const json m = Manifest();
  EXPECT_EQ(m["comment"], "kept by update");
  ASSERT_EQ(m["cases"].size(), 2u);
  EXPECT_EQ(m["cases"][0]["name"], "b_8888");  // order kept
  EXPECT_EQ(m["cases"][1]["name"], "a_7e3");
  EXPECT_EQ(m["cases"][0]["expected"]["raw_bytes"], 48u * 27u * 4u);
  EXPECT_EQ(m["cases"][1]["expected"]["raw_bytes"], 48u * 27u * 4u * 2u);  // two samples per pixel
  EXPECT_EQ(m["cases"][0]["expected"]["png"], "b_8888.png");
  EXPECT_TRUE(fs::exists(dir_ / "b_8888.png"));
  EXPECT_TRUE(fs::exists(dir_ / "a_7e3.png"));
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  const golden::RunReport verified = Run(false);
  EXPECT_EQ(verified.exit_code, golden::kExitPass) << error_;
  ASSERT_EQ(verified.cases.size(), 2u);
  for (const golden::CaseResult& c : verified.cases)
    EXPECT_EQ(c.outcome, golden::Outcome::kPass) << c.message;
  EXPECT_FALSE(fs::exists(options_.out_folder));  // nothing written when everything passes
}

TEST_F(GoldenRunTest, ChangedPixelFailsWithActualExpectedAndDiff) {
  ASSERT_EQ(Run(true).exit_code, 0) << error_;
  // The expected image gets one pixel 5 codes brighter; the checksum no longer matches either.
  const core::Expected<core::ImageRgba8> read = core::ReadImageRgba8((dir_ / "b_8888.png").string());
  ASSERT_TRUE(read);
  core::ImageRgba8 changed = *read;
  core::ImageRgba8* png = &changed;
  const std::size_t at = (static_cast<std::size_t>(10) * 48 + 20) * 4;
  png->pixels[at] = static_cast<uint8_t>(png->pixels[at] < 128 ? png->pixels[at] + 5 : png->pixels[at] - 5);
  ASSERT_TRUE(core::WriteImagePng8((dir_ / "b_8888.png").string(), *png));
  json m = Manifest();
  m["cases"][0]["expected"]["raw_fnv1a64"] = "0x0123456789abcdef";
  Save(m);
  const golden::RunReport r = Run(false);
  EXPECT_EQ(r.exit_code, golden::kExitFail);
  EXPECT_EQ(Case(r, "b_8888").outcome, golden::Outcome::kFail);
  EXPECT_NE(Case(r, "b_8888").message.find("no tolerance"), std::string::npos) << Case(r, "b_8888").message;
  EXPECT_EQ(Case(r, "a_7e3").outcome, golden::Outcome::kPass);
  const core::Expected<core::ImageRgba8> diff =
      core::ReadImageRgba8((options_.out_folder / "b_8888-diff.png").string());
  ASSERT_TRUE(diff);
  for (std::size_t i = 0; i < diff->pixels.size(); ++i) {
    const uint8_t want = i == at ? 40 : i % 4 == 3 ? 255 : 0;
    ASSERT_EQ(diff->pixels[i], want) << "byte " << i;
  }
  EXPECT_TRUE(fs::exists(options_.out_folder / "b_8888-actual.png"));
  EXPECT_TRUE(fs::exists(options_.out_folder / "b_8888-expected.png"));

  // Under a tolerance: 5 codes in 1 of 1296 pixels.
  m["cases"][0]["tolerance"] = {{"fail", 0}, {"failpercent", 0.1}, {"hardfail", 5}};
  Save(m);
  EXPECT_EQ(Run(false).exit_code, golden::kExitPass);
  m["cases"][0]["tolerance"] = {{"fail", 0}, {"failpercent", 0.05}};
  Save(m);
  EXPECT_EQ(Run(false).exit_code, golden::kExitFail);
  m["cases"][0]["tolerance"] = {{"hardfail", 10}, {"warn", 4}};
  Save(m);
  const golden::RunReport warned = Run(false);
  EXPECT_EQ(warned.exit_code, golden::kExitWarn);
  EXPECT_EQ(Case(warned, "b_8888").outcome, golden::Outcome::kWarn);

  // The expected-failure list: the failing case is XFAIL (exit 0), a passing one XPASS (a warning).
  m["cases"][0]["tolerance"] = {{"hardfail", 0}};
  m["expected_failures"] = json::array({{{"case", "b_8888"}, {"reason", "known bad pixel"}}});
  Save(m);
  golden::RunReport x = Run(false);
  EXPECT_EQ(x.exit_code, golden::kExitPass);
  EXPECT_EQ(Case(x, "b_8888").outcome, golden::Outcome::kExpectedFailure);
  EXPECT_NE(Case(x, "b_8888").message.find("known bad pixel"), std::string::npos);
  m["expected_failures"] = json::array({{{"case", "a_7e3"}, {"reason", "was broken"}}});
  Save(m);
  x = Run(false);
  EXPECT_EQ(x.exit_code, golden::kExitFail);  // b fails again, a passes unexpectedly: the worst is 2
  EXPECT_EQ(Case(x, "a_7e3").outcome, golden::Outcome::kUnexpectedPass);
}

TEST_F(GoldenRunTest, SizeMismatchAndFileErrors) {
  ASSERT_EQ(Run(true).exit_code, 0) << error_;
  json m = Manifest();
  m["cases"][0]["expected"]["raw_bytes"] = 12;
  Save(m);
  golden::RunReport r = Run(false);
  EXPECT_EQ(r.exit_code, golden::kExitSize);
  EXPECT_EQ(Case(r, "b_8888").outcome, golden::Outcome::kSize);

  m = Manifest();
  m["cases"][0]["expected"]["raw_bytes"] = 48 * 27 * 4;
  m["cases"][0]["expected"]["raw_fnv1a64"] = "0x0123456789abcdef";
  Save(m);
  ASSERT_TRUE(core::WriteImagePng8((dir_ / "b_8888.png").string(), Solid(2, 2, 7)));
  r = Run(false);
  EXPECT_EQ(r.exit_code, golden::kExitSize);
  EXPECT_NE(Case(r, "b_8888").message.find("48x27 vs expected 2x2"), std::string::npos);

  fs::remove(dir_ / "b_8888.png");
  r = Run(false);
  EXPECT_EQ(r.exit_code, golden::kExitFileError);
  EXPECT_EQ(Case(r, "b_8888").outcome, golden::Outcome::kError);

  m["cases"][0]["scene"] = "no_such_scene";
  Save(m);
  r = Run(false);
  EXPECT_EQ(r.exit_code, golden::kExitFileError);
  EXPECT_NE(Case(r, "b_8888").message.find("no_such_scene"), std::string::npos);
  // update refuses too, and leaves the manifest as it was
  const std::string before = ReadAll(manifest_);
  EXPECT_EQ(Run(true).exit_code, golden::kExitFileError);
  EXPECT_NE(error_.find("/cases/0"), std::string::npos) << error_;
  EXPECT_EQ(ReadAll(manifest_), before);
}

TEST_F(GoldenRunTest, ManifestErrorsNameTheFileAndTheJsonLocation) {
  const std::string path = manifest_.string();
  WriteAll(manifest_, "{\n  \"cases\": [\n    { \"name\": \"x\" \"scene\": 1 }\n  ]\n}\n");
  golden::RunReport r = Run(false);
  EXPECT_EQ(r.exit_code, golden::kExitFileError);
  EXPECT_EQ(error_.rfind(path + ": 3:", 0), 0u) << error_;
  EXPECT_EQ(error_.find('\n'), std::string::npos);
  const auto expect_error = [&](const std::string& text, const std::string& location) {
    WriteAll(manifest_, text);
    EXPECT_EQ(Run(false).exit_code, golden::kExitFileError);
    EXPECT_EQ(error_.rfind(path + ": " + location + ": ", 0), 0u) << error_;
  };
  expect_error(R"({"cases": [{"name": "x", "scene": "outdoor", "scheme": "9bit"}]})", "/cases/0/scheme");
  expect_error(R"({"cases": [{"name": "x", "scene": "outdoor", "scheme": "7e3", "msaa": 3}]})",
               "/cases/0/msaa");
  expect_error(R"({"cases": [{"name": "x", "scene": "outdoor"}]})", "/cases/0");
  expect_error(R"({"cases": [{"name": "x", "scene": "outdoor", "format": "8_8_8_8", "colour": 1}]})",
               "/cases/0/colour");
  expect_error(R"({"cases": [{"name": "x", "scene": "outdoor", "format": "8_8_8_8"},
                             {"name": "x", "scene": "outdoor", "format": "8_8_8_8"}]})",
               "/cases/1/name");
  expect_error(R"({"defaults": {"tolerance": {"failpercent": 1}}, "cases": []})", "/defaults/tolerance");
  expect_error(R"({"expected_failures": [{"case": "y", "reason": "r"}], "cases": []})", "/expected_failures");
  expect_error(R"({"cases": [{"name": "x", "scene": "outdoor", "format": "8_8_8_8",
                              "expected": {"raw_fnv1a64": ["0x12"]}}]})",
               "/cases/0/expected/raw_fnv1a64/0");
  // A number beyond double: nlohmann throws out_of_range (406), not parse_error; it escaped and aborted until
  // the golden_manifest fuzzer found it (tests/fuzz/golden_manifest/found_number_overflow_out_of_range_406).
  WriteAll(manifest_, R"({"cases": 1E999})");
  EXPECT_EQ(Run(false).exit_code, golden::kExitFileError);
  EXPECT_EQ(error_, path + ": not valid JSON: number overflow parsing '1E999'");
  fs::remove(manifest_);
  EXPECT_EQ(Run(false).exit_code, golden::kExitFileError);
  EXPECT_EQ(error_, path + ": cannot be read");
}

TEST_F(GoldenRunTest, JunitXmlIsStrictXmlWithOneTestcasePerCase) {
  ASSERT_EQ(Run(true).exit_code, 0) << error_;
  json m = Manifest();
  m["cases"][0]["expected"]["raw_fnv1a64"] = json::array({"0x0123456789abcdef"});  // fails: no tolerance
  m["expected_failures"] = json::array({{{"case", "a_7e3"}, {"reason", "x < y & \"quoted\""}}});
  m["cases"][1]["expected"]["raw_fnv1a64"] = "0x0123456789abcdef";
  Save(m);
  const golden::RunReport r = Run(false);
  EXPECT_EQ(r.exit_code, golden::kExitFail);
  const std::string xml = golden::JunitXml(r);
  const fs::path file = dir_ / "junit.xml";
  WriteAll(file, xml);
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "xmllint (Debian libxml2-utils, scripts/install-deps.sh) is not installed";
  const std::string command =
      "xmllint --noout '" + file.string() + "' 2>'" + (dir_ / "lint.txt").string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << ReadAll(dir_ / "lint.txt") << xml;
  // The structure: xmllint --xpath counts, so the check does not rely on string search in our own output.
  const auto xpath = [&](const std::string& expression) {
    const std::string out = (dir_ / "xpath.txt").string();
    const std::string c =
        "xmllint --xpath '" + expression + "' '" + file.string() + "' >'" + out + "' 2>/dev/null";
    EXPECT_EQ(std::system(c.c_str()), 0) << expression;
    std::string text = ReadAll(out);
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
  };
  EXPECT_EQ(xpath("count(/testsuites/testsuite/testcase)"), "2");
  EXPECT_EQ(xpath("string(/testsuites/@failures)"), "1");
  EXPECT_EQ(xpath("count(/testsuites/testsuite/testcase[@name=\"b_8888\"]/failure)"), "1");
  EXPECT_EQ(xpath("count(/testsuites/testsuite/testcase[@name=\"a_7e3\"]/skipped)"), "1");
  EXPECT_NE(xpath("string(/testsuites/testsuite/testcase[@name=\"a_7e3\"]/skipped/@message)")
                .find("x < y & \"quoted\""),
            std::string::npos);
  const std::string attachment =
      "[[ATTACHMENT|" + fs::absolute(options_.out_folder / "b_8888-diff.png").string() + "]]";
  EXPECT_NE(xpath("string(/testsuites/testsuite/testcase[@name=\"b_8888\"]/system-out)").find(attachment),
            std::string::npos);
}

}  // namespace
}  // namespace xs::golden
