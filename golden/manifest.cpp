#include "golden/manifest.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "bake/lightmap/lightmap_options.h"

namespace xs::golden {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// A bad value: carries its JSON pointer.
struct BadValue {
  std::string pointer, what;
};

core::Expected<std::string> ReadWhole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::MakeError(path.string() + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  if (!in.good() && !in.eof()) return core::MakeError(path.string() + ": cannot be read");
  return s.str();
}

// "line:column" of a byte offset (1-based), for syntax errors.
std::string LineColumn(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

core::Expected<Json> ParseText(const fs::path& path, const std::string& text) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    const std::size_t colon = what.rfind(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    return core::MakeError(path.string() + ": " + LineColumn(text, e.byte > 0 ? e.byte - 1 : 0) +
                           ": not valid JSON: " + what);
  } catch (const Json::out_of_range& e) {  // a number beyond double, e.g. 1E999 (error 406; found by fuzzing)
    std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    return core::MakeError(path.string() + ": not valid JSON: " + what);
  }
}

std::optional<uint64_t> ParseHex64(const std::string& text) {
  if (text.size() != 18 || text[0] != '0' || text[1] != 'x') return std::nullopt;
  uint64_t v = 0;
  for (std::size_t i = 2; i < text.size(); ++i) {
    const char c = text[i];
    int d = -1;
    if (c >= '0' && c <= '9') d = c - '0';
    if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
    if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
    if (d < 0) return std::nullopt;
    v = v * 16 + static_cast<uint64_t>(d);
  }
  return v;
}

uint32_t UnsignedIn(const Json& v, const std::string& pointer, uint32_t lo, uint32_t hi) {
  if (!v.is_number_integer() || v.get<int64_t>() < lo || v.get<int64_t>() > hi)
    throw BadValue{pointer,
                   "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"};
  return static_cast<uint32_t>(v.get<int64_t>());
}

std::string String(const Json& v, const std::string& pointer) {
  if (!v.is_string()) throw BadValue{pointer, "expected a string"};
  return v.get<std::string>();
}

double NonNegative(const Json& v, const std::string& pointer, double hi) {
  if (!v.is_number() || !(v.get<double>() >= 0.0) || v.get<double>() > hi)
    throw BadValue{pointer, "expected a number in [0, " + std::to_string(static_cast<int>(hi)) + "]"};
  return v.get<double>();
}

ToleranceRule ParseTolerance(const Json& t, const std::string& pointer) {
  if (!t.is_object()) throw BadValue{pointer, "expected an object"};
  ToleranceRule rule;
  for (const auto& [key, value] : t.items()) {
    const std::string at = pointer + "/" + key;
    if (key == "fail")
      rule.fail = static_cast<int>(UnsignedIn(value, at, 0, 255));
    else if (key == "failpercent")
      rule.fail_percent = NonNegative(value, at, 100.0);
    else if (key == "hardfail")
      rule.hard_fail = static_cast<int>(UnsignedIn(value, at, 0, 255));
    else if (key == "warn")
      rule.warn = static_cast<int>(UnsignedIn(value, at, 0, 255));
    else if (key == "warnpercent")
      rule.warn_percent = NonNegative(value, at, 100.0);
    else if (key == "hardwarn")
      rule.hard_warn = static_cast<int>(UnsignedIn(value, at, 0, 255));
    else
      throw BadValue{
          at, "unknown tolerance key (accepted: fail, failpercent, hardfail, warn, warnpercent, hardwarn)"};
  }
  if (!rule.fail && !rule.hard_fail)
    throw BadValue{pointer,
                   "a tolerance needs \"fail\" or \"hardfail\" (else a display difference would pass)"};
  return rule;
}

std::string SchemeNames() {
  std::string list;
  for (const formats::HdrScheme& s : formats::AllHdrSchemes()) list += (list.empty() ? "" : ", ") + s.Name();
  return list;
}

// Applies one case option; returns false for a key that is not an option.
bool ApplyOption(CaseSpec& c, const std::string& key, const Json& value, const std::string& at) {
  if (key == "scene") {
    c.scene = String(value, at);
    if (c.scene.empty()) throw BadValue{at, "empty scene"};
  } else if (key == "scheme") {
    const std::string name = String(value, at);
    c.scheme = formats::ParseHdrScheme(name);
    if (!c.scheme) throw BadValue{at, "unknown scheme '" + name + "' (accepted: " + SchemeNames() + ")"};
  } else if (key == "format") {
    const std::string name = String(value, at);
    c.format = formats::ParseColorFormat(name);
    if (!c.format)
      throw BadValue{
          at, "unknown colour format '" + name + "' (accepted: " + formats::ColorFormatNameList() + ")"};
  } else if (key == "width") {
    c.width_px = UnsignedIn(value, at, 1, formats::kEdramMaxSurfaceWidthPx);
  } else if (key == "height") {
    c.height_px = UnsignedIn(value, at, 1, formats::kEdramMaxSurfaceHeightPx);
  } else if (key == "msaa") {
    const std::optional<formats::MsaaSamples> msaa =
        formats::MsaaFromSampleCount(UnsignedIn(value, at, 1, 4));
    if (!msaa) throw BadValue{at, "msaa must be 1, 2 or 4"};
    c.msaa = *msaa;
  } else if (key == "exposure") {
    if (value.is_string() && value.get<std::string>() == "auto") {
      c.exposure_stops.reset();
    } else if (value.is_number() && std::isfinite(value.get<double>()) &&
               std::fabs(value.get<double>()) <= 64.0) {
      c.exposure_stops = value.get<float>();
    } else {
      throw BadValue{at, "expected \"auto\" or a number of stops in [-64, 64]"};
    }
  } else if (key == "bloom") {
    if (!value.is_boolean()) throw BadValue{at, "expected true or false"};
    c.bloom = value.get<bool>();
  } else if (key == "display") {
    const std::string d = String(value, at);
    if (d != "pwl" && d != "srgb") throw BadValue{at, "expected \"pwl\" or \"srgb\""};
    c.display = d == "pwl" ? shaders::DisplayTransfer::kPwlGamma : shaders::DisplayTransfer::kSrgb;
  } else if (key == "float_blend") {
    c.float_blend = String(value, at);
    if (c.float_blend != "emulate" && c.float_blend != "skip" && c.float_blend != "refuse" &&
        c.float_blend != "host")
      throw BadValue{at, "expected \"emulate\", \"skip\", \"refuse\" or \"host\""};
  } else if (key == "prt_strata") {
    c.prt_strata = UnsignedIn(value, at, 0, 64);
  } else if (key == "lightmap") {
    c.lightmap = String(value, at);
    if (c.lightmap != "none" && !bake::LightmapQualitySamples(c.lightmap))
      throw BadValue{at, "expected \"none\", \"draft\", \"low\", \"medium\" or \"high\""};
  } else if (key == "lightmap_source") {
    c.lightmap_source = String(value, at);
    if (c.lightmap_source != "float" && c.lightmap_source != "dxt5")
      throw BadValue{at, "expected \"float\" or \"dxt5\""};
  } else if (key == "tolerance") {
    c.tolerance = ParseTolerance(value, at);
  } else if (key == "envmap") {
    c.envmap = String(value, at);
    if (c.envmap.empty()) throw BadValue{at, "empty file name"};
  } else if (key == "envmap_rotation") {
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      throw BadValue{at, "expected a finite number of degrees"};
    c.envmap_rotation_deg = value.get<double>();
  } else if (key == "envmap_scale") {
    if (!value.is_number() || !std::isfinite(value.get<double>()) || std::fabs(value.get<double>()) > 64.0)
      throw BadValue{at, "expected a number of stops in [-64, 64]"};
    c.envmap_scale_stops = value.get<double>();
  } else {
    return false;
  }
  return true;
}

constexpr const char* kOptionList =
    "scene, scheme, format, width, height, msaa, exposure, bloom, display, float_blend, prt_strata, "
    "lightmap, lightmap_source, tolerance, envmap, envmap_rotation, envmap_scale";

void ParseExpected(CaseSpec& c, const Json& e, const std::string& at) {
  if (!e.is_object()) throw BadValue{at, "expected an object"};
  for (const auto& [key, value] : e.items()) {
    const std::string here = at + "/" + key;
    if (key == "raw_bytes") {
      if (!value.is_number_unsigned()) throw BadValue{here, "expected a byte count"};
      c.raw_bytes = value.get<uint64_t>();
    } else if (key == "raw_fnv1a64") {
      const Json list = value.is_array() ? value : Json::array({value});
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string where = value.is_array() ? here + "/" + std::to_string(i) : here;
        const std::optional<uint64_t> h =
            list[i].is_string() ? ParseHex64(list[i].get<std::string>()) : std::nullopt;
        if (!h) throw BadValue{where, "expected \"0x\" and 16 hex digits"};
        c.raw_fnv1a64.push_back(*h);
      }
    } else if (key == "png") {
      c.png = String(value, here);
      if (c.png.empty()) throw BadValue{here, "empty file name"};
    } else {
      throw BadValue{here, "unknown key (accepted: raw_bytes, raw_fnv1a64, png)"};
    }
  }
}

bool ValidName(const std::string& name) {
  if (name.empty() || name.size() > 128 || name[0] == '.') return false;
  for (char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    ch == '_' || ch == '-' || ch == '+' || ch == '.';
    if (!ok) return false;
  }
  return true;
}

Manifest Interpret(const Json& root, const fs::path& path) {
  if (!root.is_object()) throw BadValue{"", "expected a JSON object at the top"};
  Manifest m;
  m.path = path;
  m.folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  CaseSpec defaults;
  std::map<std::string, std::string> expected_failures;
  for (const auto& [key, value] : root.items()) {
    if (key == "comment" || key == "cases") continue;
    if (key == "hash") {
      if (value != "fnv1a64") throw BadValue{"/hash", "only \"fnv1a64\" is known"};
    } else if (key == "defaults") {
      if (!value.is_object()) throw BadValue{"/defaults", "expected an object"};
      for (const auto& [k, v] : value.items()) {
        if (!ApplyOption(defaults, k, v, "/defaults/" + k))
          throw BadValue{"/defaults/" + k, std::string("unknown option (accepted: ") + kOptionList + ")"};
      }
    } else if (key == "expected_failures") {
      if (!value.is_array()) throw BadValue{"/expected_failures", "expected an array"};
      for (std::size_t i = 0; i < value.size(); ++i) {
        const std::string at = "/expected_failures/" + std::to_string(i);
        const Json& e = value[i];
        if (!e.is_object() || !e.contains("case") || !e.contains("reason") || e.size() != 2)
          throw BadValue{at, "expected { \"case\": NAME, \"reason\": TEXT }"};
        const std::string reason = String(e["reason"], at + "/reason");
        if (reason.empty()) throw BadValue{at + "/reason", "give the reason"};
        expected_failures[String(e["case"], at + "/case")] = reason;
      }
    } else {
      throw BadValue{"/" + key, "unknown key (accepted: comment, hash, defaults, expected_failures, cases)"};
    }
  }
  if (!root.contains("cases") || !root["cases"].is_array())
    throw BadValue{"/cases", "expected an array of cases"};
  std::set<std::string> names;
  const Json& cases = root["cases"];
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string at = "/cases/" + std::to_string(i);
    const Json& j = cases[i];
    if (!j.is_object()) throw BadValue{at, "expected an object"};
    CaseSpec c = defaults;
    c.pointer = at;
    for (const auto& [key, value] : j.items()) {
      const std::string here = at + "/" + key;
      if (key == "name") {
        c.name = String(value, here);
        if (!ValidName(c.name))
          throw BadValue{here, "a name is 1-128 of A-Z a-z 0-9 _ - + . (not starting with .)"};
      } else if (key == "expected") {
        ParseExpected(c, value, here);
      } else if (key == "comment") {
      } else if (key == "scheme" || key == "format") {
        c.scheme.reset();
        c.format.reset();
        ApplyOption(c, key, value, here);
      } else if (!ApplyOption(c, key, value, here)) {
        throw BadValue{here,
                       std::string("unknown key (accepted: name, comment, expected, ") + kOptionList + ")"};
      }
    }
    if (c.name.empty()) throw BadValue{at, "the case has no \"name\""};
    if (!names.insert(c.name).second) throw BadValue{at + "/name", "case '" + c.name + "' is listed twice"};
    if (c.scene.empty()) throw BadValue{at, "the case has no \"scene\""};
    if (c.scheme.has_value() == c.format.has_value())
      throw BadValue{at, "give exactly one of \"scheme\" (the frame) or \"format\" (unlit)"};
    if (c.format && (c.float_blend == "emulate" || c.float_blend == "skip"))
      throw BadValue{at + "/float_blend", "with a format: \"refuse\" or \"host\""};
    if (c.scheme && (c.float_blend == "host" || c.float_blend == "refuse"))
      throw BadValue{at + "/float_blend", "with a scheme: \"emulate\" or \"skip\""};
    if (c.format && !c.envmap.empty())
      throw BadValue{at + "/envmap", "an environment map needs a \"scheme\""};
    if (c.envmap.empty() && (c.envmap_rotation_deg != 0.0 || c.envmap_scale_stops != 0.0))
      throw BadValue{at, "\"envmap_rotation\" and \"envmap_scale\" need \"envmap\""};
    if (c.png.empty()) c.png = c.name + ".png";
    if (const auto it = expected_failures.find(c.name); it != expected_failures.end()) {
      c.expected_failure = it->second;
      expected_failures.erase(it);
    }
    m.cases.push_back(std::move(c));
  }
  if (!expected_failures.empty())
    throw BadValue{"/expected_failures", "names no case '" + expected_failures.begin()->first + "'"};
  return m;
}

}  // namespace

uint64_t Fnv1a64(const std::vector<uint8_t>& bytes, uint64_t hash) {
  for (uint8_t b : bytes) {
    hash ^= b;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::string Hex64(uint64_t value) {
  char text[19];
  std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(value));
  return text;
}

core::Expected<Manifest> LoadManifest(const fs::path& path) {
  const core::Expected<std::string> text = ReadWhole(path);
  if (!text) return core::MakeError(text.error().message);
  const core::Expected<Json> root = ParseText(path, *text);
  if (!root) return core::MakeError(root.error().message);
  try {
    return Interpret(*root, path);
  } catch (const BadValue& bad) {
    return core::MakeError(path.string() + ": " + (bad.pointer.empty() ? "/" : bad.pointer) + ": " +
                           bad.what);
  }
}

core::Expected<std::string> RewriteManifest(const fs::path& path, const std::vector<CaseUpdate>& updates) {
  const core::Expected<std::string> text = ReadWhole(path);
  if (!text) return core::MakeError(text.error().message);
  const core::Expected<Json> parsed = ParseText(path, *text);
  if (!parsed) return core::MakeError(parsed.error().message);
  Json root = *parsed;
  std::map<std::string, const CaseUpdate*> by_name;
  for (const CaseUpdate& u : updates) by_name[u.name] = &u;
  for (Json& c : root["cases"]) {
    const auto it = by_name.find(c.value("name", ""));
    if (it == by_name.end()) continue;
    Json expected = Json::object();
    expected["raw_bytes"] = it->second->raw_bytes;
    expected["raw_fnv1a64"] = Hex64(it->second->raw_fnv1a64);
    expected["png"] = it->second->png;
    c["expected"] = expected;
  }
  return root.dump(2) + "\n";
}

}  // namespace xs::golden
