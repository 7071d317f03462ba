#include "frame/lightmap_frame.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bake/dxt/dds_file.h"
#include "bake/lightmap/lightmap_bake.h"
#include "bake/lightmap/lightmap_compress.h"
#include "bake/lightmap/lightmap_files.h"
#include "raster/decoded_texels.h"

namespace xs::frame {

const char* LightmapSourceName(LightmapSource source) {
  return source == LightmapSource::kDxt5 ? "dxt5" : "float";
}

namespace {

std::string Hex64(uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(v));
  return text;
}

// The bounding rectangle per page of a mesh's charts, in page order (LightmapSession::Prepare's rule).
std::vector<bake::LightmapChartRect> PageBounds(const bake::LightmapMeshLayout& ml) {
  std::vector<bake::LightmapChartRect> bounds;
  for (const bake::LightmapChartRect& r : ml.charts) {
    auto it = std::find_if(bounds.begin(), bounds.end(),
                           [&](const bake::LightmapChartRect& b) { return b.page == r.page; });
    if (it == bounds.end()) {
      bounds.push_back(r);
    } else {
      it->x0 = std::min(it->x0, r.x0);
      it->y0 = std::min(it->y0, r.y0);
      it->x1 = std::max(it->x1, r.x1);
      it->y1 = std::max(it->y1, r.y1);
    }
  }
  std::sort(
      bounds.begin(), bounds.end(),
      [](const bake::LightmapChartRect& a, const bake::LightmapChartRect& b) { return a.page < b.page; });
  return bounds;
}

// Nonempty: why the JSON's layout is not the rebuilt one.
std::string LayoutDifference(const nlohmann::ordered_json& j, const bake::LightmapLayout& layout) {
  const auto& pages = j.at("pages");
  if (pages.size() != layout.pages.size())
    return std::to_string(pages.size()) + " page(s) in the bake, " + std::to_string(layout.pages.size()) +
           " in the scene's layout";
  for (size_t p = 0; p < pages.size(); ++p) {
    if (pages[p].at("width").get<uint32_t>() != layout.pages[p].width ||
        pages[p].at("height").get<uint32_t>() != layout.pages[p].height)
      return "page " + std::to_string(p) + " has another size";
  }
  const auto& meshes = j.at("meshes");
  if (meshes.size() != layout.meshes.size())
    return std::to_string(meshes.size()) + " mesh(es) in the bake, " + std::to_string(layout.meshes.size()) +
           " in the scene";
  for (size_t m = 0; m < meshes.size(); ++m) {
    const bake::LightmapMeshLayout& ml = layout.meshes[m];
    if (meshes[m].at("lightmapped").get<bool>() != ml.lightmapped ||
        meshes[m].at("charts").get<uint32_t>() != ml.charts.size())
      return "mesh " + std::to_string(m) + " has other charts";
    const std::vector<bake::LightmapChartRect> bounds = PageBounds(ml);
    const auto& rects = meshes[m].at("rects");
    if (rects.size() != bounds.size()) return "mesh " + std::to_string(m) + " has other rectangles";
    for (size_t r = 0; r < bounds.size(); ++r) {
      const auto& jr = rects[r];
      if (jr.at("page").get<uint32_t>() != bounds[r].page || jr.at("x0").get<uint32_t>() != bounds[r].x0 ||
          jr.at("y0").get<uint32_t>() != bounds[r].y0 || jr.at("x1").get<uint32_t>() != bounds[r].x1 ||
          jr.at("y1").get<uint32_t>() != bounds[r].y1)
        return "mesh " + std::to_string(m) + " has other rectangles";
    }
  }
  return "";
}

core::Expected<std::vector<float>> Channel(bake::ExrChannels& exr, const std::string& name,
                                           const std::string& path) {
  auto it = exr.channels.find(name);
  if (it == exr.channels.end())
    return core::MakeError("light map page '" + path + "' has no channel " + name);
  return std::move(it->second);
}

}  // namespace

core::Expected<std::shared_ptr<FrameLightmap>> LoadFrameLightmap(const scenes::Scene& scene,
                                                                 const std::string& dir,
                                                                 const FrameLightmapOptions& options) {
  const std::filesystem::path folder(dir);
  const std::string json_path = (folder / "lightmap.json").string();
  const auto fail = [&](const std::string& why) {
    return core::MakeError("light map '" + dir + "': " + why);
  };
  std::ifstream in(json_path, std::ios::binary);
  if (!in) return fail("no lightmap.json (not a bake folder of `xenoscope bake lightmap`)");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return fail("lightmap.json is not JSON");
  auto lm = std::make_shared<FrameLightmap>();
  lm->dir = dir;
  lm->frame_options = options;
  bake::LightmapLayout layout;
  try {
    if (j.at("format").get<std::string>() != "xenoscope-lightmap" ||
        j.at("version").get<int>() != bake::kLightmapFormatVersion)
      return fail("lightmap.json is not format xenoscope-lightmap version " +
                  std::to_string(bake::kLightmapFormatVersion));
    const uint64_t hash = bake::SceneContentHash(scene);
    const std::string baked_hash = j.at("scene_hash").get<std::string>();
    if (baked_hash != Hex64(hash))
      return fail("baked from another scene ('" + j.at("scene").get<std::string>() + "', content hash " +
                  baked_hash + ", not " + Hex64(hash) + " of '" + scene.source + "')");
    lm->scene_hash = hash;
    const std::optional<bake::LightmapOptions> bake_options =
        bake::LightmapOptionsFromJson(j.at("options").dump());
    if (!bake_options) return fail("lightmap.json has options this version does not read");
    lm->options = *bake_options;
    core::Expected<bake::LightmapLayout> rebuilt = bake::BuildLightmapLayout(scene, lm->options);
    if (!rebuilt) return fail(rebuilt.error().message);
    layout = std::move(*rebuilt);
    if (const std::string why = LayoutDifference(j, layout); !why.empty())
      return fail("its layout differs from the scene's (" + why + ")");
  } catch (const nlohmann::json::exception&) {
    return fail("lightmap.json lacks a field or has one of another type");
  }
  lm->pages = layout.pages;

  // Pages.
  if (options.source == LightmapSource::kDxt5) {
    // Halo's DXT5 pages (bake/lightmap/lightmap_compress.h) through raster's texture unit.
    lm->textures.reserve(layout.pages.size() * 2 * bake::kLightmapCompressedVectors);  // no reallocation
    for (size_t p = 0; p < layout.pages.size(); ++p) {
      auto page = std::make_unique<shaders::Dxt5LightmapPage>();
      try {
        const auto& dxt5 = j.at("pages").at(p).at("dxt5");
        for (int k = 0; k < bake::kLightmapCompressedVectors; ++k) {
          page->map.range[static_cast<size_t>(k)] = dxt5.at("range").at(static_cast<size_t>(k)).get<float>();
          for (const bool b : {false, true}) {
            const std::string path = (folder / bake::LightmapDdsFileName(p, k, b)).string();
            core::Expected<bake::DdsBc3Image> dds = bake::ReadDdsBc3(path);
            if (!dds) return fail(dds.error().message);
            if (dds->width_px != layout.pages[p].width || dds->height_px != layout.pages[p].height)
              return fail("'" + path + "' is not the page's size");
            std::vector<raster::TextureLevel> levels(1);
            levels[0].width_px = dds->width_px;
            levels[0].height_px = dds->height_px;
            levels[0].bytes = dds->blocks;
            lm->textures.push_back(
                raster::MakeTexture2DFromLevels(raster::TextureFormat::k_DXT4_5, std::move(levels)));
            raster::PrepareDecodedTexels(lm->textures.back());
            const raster::Texture* t = &lm->textures.back();
            if (k < 4)
              (b ? page->map.linear_b : page->map.linear_a)[static_cast<size_t>(k)] = t;
            else
              (b ? page->map.intensity_b : page->map.intensity_a) = t;
          }
        }
      } catch (const nlohmann::json::exception&) {
        return fail(
            "no DXT5 pages (baked with --no-compress, or before they existed): use --lightmap-source float");
      }
      lm->sources.push_back(std::move(page));
    }
  }
  for (size_t p = 0; p < layout.pages.size() && options.source == LightmapSource::kFloat; ++p) {
    const std::string name =
        options.full_sh ? bake::LightmapPageFileName(p) : bake::LightmapShippedFileName(p);
    const std::string path = (folder / name).string();
    core::Expected<bake::ExrChannels> exr = bake::ReadExrChannels(path);
    if (!exr) return fail(exr.error().message);
    if (static_cast<uint32_t>(exr->width) != layout.pages[p].width ||
        static_cast<uint32_t>(exr->height) != layout.pages[p].height)
      return fail("page '" + name + "' is not " + std::to_string(layout.pages[p].width) + " x " +
                  std::to_string(layout.pages[p].height));
    auto page = std::make_unique<shaders::FloatLightmapPage>();
    page->width = layout.pages[p].width;
    page->height = layout.pages[p].height;
    page->full = options.full_sh;
    static constexpr const char* kSuffix[3] = {".R", ".G", ".B"};
    for (size_t c = 0; c < 3; ++c) {
      if (options.full_sh) {
        for (size_t i = 0; i < 9; ++i) {
          core::Expected<std::vector<float>> ch =
              Channel(exr.value(), "sh" + std::to_string(i) + kSuffix[c], path);
          if (!ch) return fail(ch.error().message);
          page->sh9[3 * i + c] = std::move(*ch);
        }
        continue;
      }
      for (size_t i = 0; i < 4; ++i) {
        core::Expected<std::vector<float>> ch =
            Channel(exr.value(), "lsh" + std::to_string(i) + kSuffix[c], path);
        if (!ch) return fail(ch.error().message);
        page->shipped[3 * i + c] = std::move(*ch);
      }
      core::Expected<std::vector<float>> ch =
          Channel(exr.value(), std::string("dominant") + kSuffix[c], path);
      if (!ch) return fail(ch.error().message);
      page->shipped[12 + c] = std::move(*ch);
    }
    lm->sources.push_back(std::move(page));
  }

  // Per mesh, per page: the corners to draw and their light-map uv.
  lm->lightmapped.assign(scene.meshes.size(), false);
  lm->batches.resize(scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size() && m < layout.meshes.size(); ++m) {
    const bake::LightmapMeshLayout& ml = layout.meshes[m];
    if (!ml.lightmapped) continue;
    lm->lightmapped[m] = true;
    std::vector<LightmapDrawBatch>& batches = lm->batches[m];
    const size_t triangles = scene.meshes[m].indices.size() / 3;
    for (size_t t = 0; t < triangles && t < ml.triangle_chart.size(); ++t) {
      // Degenerate triangles (no chart) draw nothing; they are skipped.
      if (ml.triangle_chart[t] < 0) continue;
      const uint32_t page = ml.charts[static_cast<size_t>(ml.triangle_chart[t])].page;
      auto it = std::find_if(batches.begin(), batches.end(),
                             [&](const LightmapDrawBatch& b) { return b.page == page; });
      if (it == batches.end()) {
        batches.push_back({page, {}, {}});
        it = batches.end() - 1;
      }
      const double w = layout.pages[page].width, h = layout.pages[page].height;
      for (size_t c = 0; c < 3; ++c) {
        const size_t corner = 3 * t + c;
        it->corners.push_back(static_cast<uint32_t>(corner));
        it->uv.push_back(static_cast<float>(ml.corner_px[corner].x / w));
        it->uv.push_back(static_cast<float>(ml.corner_px[corner].y / h));
      }
    }
    std::sort(batches.begin(), batches.end(),
              [](const LightmapDrawBatch& a, const LightmapDrawBatch& b) { return a.page < b.page; });
  }
  lm->origin = "from " + dir;
  return lm;
}

}  // namespace xs::frame
