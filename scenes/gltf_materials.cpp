// glTF images, samplers, texture references and materials -> Scene (gltf_converter.h; the rules are
// gltf_loader.h's and scenes/material_mapping.h's).
#include "scenes/gltf_converter.h"

#include <cstddef>
#include <string>

namespace xs::scenes::gltf {

core::Status Converter::ConvertImages() {
  image_ok_.assign(model_.images.size(), false);
  for (std::size_t i = 0; i < model_.images.size(); ++i) {
    const tinygltf::Image& image = model_.images[i];
    SceneImage scene_image;
    scene_image.name = !image.name.empty() ? image.name
                       : (!image.uri.empty() && image.uri.rfind("data:", 0) != 0)
                           ? image.uri
                           : "image " + Str(uint64_t{i});
    if (const auto refused = failures_.refused.find(static_cast<int>(i));
        refused != failures_.refused.end()) {
      return core::MakeError("image " + Str(uint64_t{i}) + " ('" + scene_image.name +
                             "'): " + refused->second);
    }
    const std::size_t bytes_per_channel = image.bits == 16 ? 2 : 1;
    const bool decoded = !image.image.empty() && image.width > 0 && image.height > 0 &&
                         image.component == 4 && (image.bits == 8 || image.bits == 16) &&
                         image.image.size() == static_cast<std::size_t>(image.width) *
                                                   static_cast<std::size_t>(image.height) * 4 *
                                                   bytes_per_channel;
    if (decoded) {
      scene_image.pixels.width = image.width;
      scene_image.pixels.height = image.height;
      const std::size_t values = image.image.size() / bytes_per_channel;
      scene_image.pixels.pixels.resize(values);
      for (std::size_t v = 0; v < values; ++v) {
        if (bytes_per_channel == 1) {
          scene_image.pixels.pixels[v] = image.image[v];
        } else {
          uint16_t code;  // stb returns native-endian 16-bit codes; round to the nearest 8-bit code
          std::memcpy(&code, &image.image[v * 2], 2);
          scene_image.pixels.pixels[v] = static_cast<uint8_t>((uint32_t{code} * 255u + 32767u) / 65535u);
        }
      }
      image_ok_[i] = true;
    } else {
      const auto failure = failures_.reasons.find(static_cast<int>(i));
      const std::string reason = failure != failures_.reasons.end() ? failure->second
                                 : image.image.empty()              ? "not found or unreadable"
                                                                    : "unexpected decoded layout";
      Warn("image " + Str(uint64_t{i}) + " ('" + scene_image.name + "') not decoded (" + reason +
           "); textures using it are ignored");
    }
    scene_.images.push_back(std::move(scene_image));
  }
  return core::OkStatus();
}

void Converter::ConvertSamplers() {
  const auto filter = [&](int value, bool min, std::size_t index) {
    switch (value) {
      case -1:
        return GltfFilter::kUnset;
      case 9728:
        return GltfFilter::kNearest;
      case 9729:
        return GltfFilter::kLinear;
      case 9984:
      case 9985:
      case 9986:
      case 9987:
        if (min) return static_cast<GltfFilter>(value);
        break;
      default:
        break;
    }
    Warn("sampler " + Str(uint64_t{index}) + ": invalid " + (min ? "minFilter " : "magFilter ") + Str(value) +
         ", left unset");
    return GltfFilter::kUnset;
  };
  const auto wrap = [&](int value, std::size_t index) {
    switch (value) {
      case 33071:
        return GltfWrap::kClampToEdge;
      case 33648:
        return GltfWrap::kMirroredRepeat;
      case 10497:
        return GltfWrap::kRepeat;
      default:
        break;
    }
    Warn("sampler " + Str(uint64_t{index}) + ": invalid wrap mode " + Str(value) + ", using REPEAT");
    return GltfWrap::kRepeat;
  };
  for (std::size_t i = 0; i < model_.samplers.size(); ++i) {
    const tinygltf::Sampler& sampler = model_.samplers[i];
    SceneSampler out;
    out.name = sampler.name;
    out.mag_filter = filter(sampler.magFilter, false, i);
    out.min_filter = filter(sampler.minFilter, true, i);
    out.wrap_s = wrap(sampler.wrapS, i);
    out.wrap_t = wrap(sampler.wrapT, i);
    scene_.samplers.push_back(out);
  }
}

core::Expected<SceneTextureRef> Converter::TextureRef(const tinygltf::TextureInfo& info,
                                                      const std::string& what) {
  return TextureRef(info.index, info.texCoord, info.extensions, 1.0f, what);
}

core::Expected<SceneTextureRef> Converter::TextureRef(int texture, int texcoord,
                                                      const tinygltf::ExtensionMap& extensions, float scale,
                                                      const std::string& what) {
  SceneTextureRef ref;
  if (texture < 0) return ref;
  if (static_cast<std::size_t>(texture) >= model_.textures.size()) {
    return core::MakeError(what + ": texture " + Str(texture) + " out of range (" +
                           Str(uint64_t{model_.textures.size()}) + " textures)");
  }
  const tinygltf::Texture& tex = model_.textures[static_cast<std::size_t>(texture)];
  if (tex.sampler >= 0 && static_cast<std::size_t>(tex.sampler) >= model_.samplers.size()) {
    return core::MakeError("texture " + Str(texture) + ": sampler " + Str(tex.sampler) + " out of range");
  }
  if (tex.source >= 0 && static_cast<std::size_t>(tex.source) >= model_.images.size()) {
    return core::MakeError("texture " + Str(texture) + ": image " + Str(tex.source) + " out of range");
  }
  if (tex.source < 0) {
    // KHR_texture_basisu, EXT_texture_webp, MSFT_texture_dds... without a PNG/JPEG fallback: one warning per
    // texture, naming the extensions that carry its only source.
    if (warned_sourceless_.insert(texture).second) {
      std::set<std::string> carriers;
      for (const auto& entry : tex.extensions) carriers.insert(entry.first);
      Warn("texture " + Str(texture) + " has no PNG or JPEG source" +
           (carriers.empty() ? std::string() : " (only " + Join(carriers) + ")") + ", ignored wherever used");
    }
    return ref;
  }
  if (!image_ok_[static_cast<std::size_t>(tex.source)]) return ref;  // already warned

  ref.scale = scale;
  ref.texcoord = texcoord;
  const auto transform = extensions.find("KHR_texture_transform");
  if (transform != extensions.end() && transform->second.IsObject()) {
    const tinygltf::Value& t = transform->second;
    const auto invalid = [&](const char* field) {
      Warn(what + ": KHR_texture_transform " + field + " is not valid (finite floats), ignored");
    };
    if (t.Has("offset")) {
      if (const auto offset = Vec2(t.Get("offset"))) {
        ref.transform.offset = *offset;
      } else {
        invalid("offset");
      }
    }
    if (t.Has("rotation")) {
      if (const auto rotation = Number(t.Get("rotation"))) {
        ref.transform.rotation_rad = static_cast<float>(*rotation);
      } else {
        invalid("rotation");
      }
    }
    if (t.Has("scale")) {
      if (const auto uv_scale = Vec2(t.Get("scale"))) {
        ref.transform.scale = *uv_scale;
      } else {
        invalid("scale");
      }
    }
    if (t.Has("texCoord")) {
      const auto set = Number(t.Get("texCoord"));
      if (set && *set >= 0.0 && *set <= 255.0 && *set == std::floor(*set)) {
        ref.texcoord = static_cast<int>(*set);
      } else {
        invalid("texCoord");
      }
    }
  }
  if (ref.texcoord != 0 && ref.texcoord != 1) {
    Warn(what + ": uses TEXCOORD_" + Str(ref.texcoord) +
         ", only TEXCOORD_0 and TEXCOORD_1 are loaded; ignored");
    return SceneTextureRef{};
  }
  ref.image = tex.source;
  ref.sampler = tex.sampler;
  return ref;
}

core::Status Converter::ConvertMaterials() {
  for (std::size_t i = 0; i < model_.materials.size(); ++i) {
    const tinygltf::Material& material = model_.materials[i];
    const std::string what = "material " + Str(uint64_t{i});
    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    SceneMaterial out;
    out.name = material.name;
    const auto factor = [&](double value, float fallback, const char* name) {
      if (FitsFloat(value)) return static_cast<float>(value);
      Warn(what + ": " + name + " is not a finite float, using the default");
      return fallback;
    };
    if (pbr.baseColorFactor.size() == 4 && AllFitFloat(pbr.baseColorFactor)) {
      out.base_color_factor = glm::vec4(glm::dvec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                                   pbr.baseColorFactor[2], pbr.baseColorFactor[3]));
    } else if (!pbr.baseColorFactor.empty()) {
      Warn(what + ": baseColorFactor is not 4 finite numbers, using white");
    }
    out.metallic_factor = factor(pbr.metallicFactor, 1.0f, "metallicFactor");
    out.roughness_factor = factor(pbr.roughnessFactor, 1.0f, "roughnessFactor");
    if (material.emissiveFactor.size() == 3 && AllFitFloat(material.emissiveFactor)) {
      out.emissive_factor = glm::vec3(
          glm::dvec3(material.emissiveFactor[0], material.emissiveFactor[1], material.emissiveFactor[2]));
    } else if (!material.emissiveFactor.empty()) {
      Warn(what + ": emissiveFactor is not 3 finite numbers, using black");
    }
    const auto strength = material.extensions.find("KHR_materials_emissive_strength");
    if (strength != material.extensions.end() && strength->second.IsObject() &&
        strength->second.Has("emissiveStrength")) {
      const std::optional<double> value = Number(strength->second.Get("emissiveStrength"));
      if (value && *value >= 0.0) {
        out.emissive_strength = static_cast<float>(*value);
      } else {
        Warn(what + ": emissiveStrength is not a finite number >= 0, using 1");
      }
    }
    out.unlit = material.extensions.count("KHR_materials_unlit") > 0;
    if (material.alphaMode == "OPAQUE") {
      out.alpha_mode = AlphaMode::kOpaque;
    } else if (material.alphaMode == "MASK") {
      out.alpha_mode = AlphaMode::kMask;
    } else if (material.alphaMode == "BLEND") {
      out.alpha_mode = AlphaMode::kBlend;
    } else {
      Warn(what + ": unknown alphaMode '" + material.alphaMode + "', using OPAQUE");
    }
    out.alpha_cutoff = factor(material.alphaCutoff, 0.5f, "alphaCutoff");
    out.double_sided = material.doubleSided;

    const auto texture = [&](core::Expected<SceneTextureRef> ref, SceneTextureRef& slot) -> core::Status {
      if (!ref) return ref.error();
      slot = *ref;
      return core::OkStatus();
    };
    if (core::Status s =
            texture(TextureRef(pbr.baseColorTexture, what + " baseColorTexture"), out.base_color_texture);
        !s) {
      return s;
    }
    if (core::Status s = texture(TextureRef(pbr.metallicRoughnessTexture, what + " metallicRoughnessTexture"),
                                 out.metallic_roughness_texture);
        !s) {
      return s;
    }
    if (core::Status s = texture(TextureRef(material.normalTexture.index, material.normalTexture.texCoord,
                                            material.normalTexture.extensions,
                                            factor(material.normalTexture.scale, 1.0f, "normalTexture.scale"),
                                            what + " normalTexture"),
                                 out.normal_texture);
        !s) {
      return s;
    }
    if (core::Status s =
            texture(TextureRef(material.occlusionTexture.index, material.occlusionTexture.texCoord,
                               material.occlusionTexture.extensions,
                               factor(material.occlusionTexture.strength, 1.0f, "occlusionTexture.strength"),
                               what + " occlusionTexture"),
                    out.occlusion_texture);
        !s) {
      return s;
    }
    if (core::Status s =
            texture(TextureRef(material.emissiveTexture, what + " emissiveTexture"), out.emissive_texture);
        !s) {
      return s;
    }
    scene_.materials.push_back(std::move(out));
  }
  return core::OkStatus();
}

int Converter::DefaultMaterial() {
  if (default_material_ < 0) {
    SceneMaterial material;
    material.name = "default";
    default_material_ = static_cast<int>(scene_.materials.size());
    scene_.materials.push_back(material);
  }
  return default_material_;
}

}  // namespace xs::scenes::gltf
