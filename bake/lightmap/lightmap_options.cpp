#include "bake/lightmap/lightmap_options.h"

#include <nlohmann/json.hpp>

namespace xs::bake {

std::optional<uint32_t> LightmapQualitySamples(std::string_view name) {
  for (const LightmapQualityPreset& preset : kLightmapQualities) {
    if (name == preset.name) return preset.samples;
  }
  return std::nullopt;
}

std::string LightmapOptionsJson(const LightmapOptions& options) {
  nlohmann::ordered_json j;
  j["texels_per_meter"] = options.texels_per_meter;
  j["page_size_cap_px"] = options.page_size_cap_px;
  j["gutter_px"] = options.gutter_px;
  j["samples"] = options.samples;
  j["quality"] = options.quality;
  j["bounces"] = options.bounces;
  j["seed"] = options.seed;
  j["punctual"] = options.punctual == LightmapPunctual::kStatic ? "static" : "dynamic";
  j["denoise"] = options.denoise;
  j["seams"] = options.seams;
  return j.dump();
}

std::optional<LightmapOptions> LightmapOptionsFromJson(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  try {
    LightmapOptions o;
    o.texels_per_meter = j.at("texels_per_meter").get<double>();
    o.page_size_cap_px = j.at("page_size_cap_px").get<uint32_t>();
    o.gutter_px = j.at("gutter_px").get<uint32_t>();
    o.samples = j.at("samples").get<uint32_t>();
    o.quality = j.at("quality").get<std::string>();
    o.bounces = j.at("bounces").get<uint32_t>();
    o.seed = j.at("seed").get<uint64_t>();
    o.punctual = j.at("punctual").get<std::string>() == "static" ? LightmapPunctual::kStatic
                                                                 : LightmapPunctual::kDynamic;
    o.denoise = j.at("denoise").get<bool>();
    o.seams = j.at("seams").get<bool>();
    if (LightmapOptionsJson(o) != text || o.samples == 0) return std::nullopt;
    return o;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace xs::bake
