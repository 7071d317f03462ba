// "dynamic lights": per punctual light, the opaque meshes once more over the restored depth (EQUAL), added
// with ONE/ONE to the colour only. A light with a range (KHR_lights_punctual) lights only the meshes whose
// bounding sphere meets its range sphere, inside the screen rectangle of that sphere (scissor); the range
// window makes its contribution reach 0 there, so nothing is cut off. Lights without a range light every mesh
// on the whole screen. The shader is the light-only one (shaders_cpp/pixel/light_only_shader.h): the punctual
// term of the layered material on the G-buffer, the same bytes as the whole material under this one light.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "bake/lightmap/lightmap_options.h"
#include "frame/passes.h"
#include "shaders_cpp/pixel/hdr_split_shader.h"
#include "shaders_cpp/pixel/light_only_shader.h"
#include "xenos_formats/depth_stencil.h"

namespace xs::frame {

namespace {

// The screen rectangle a sphere can touch: the 8 corners of its bounding cube projected; the whole target
// when a corner lies at or behind the camera plane (w <= 0). Conservative, so a scissor by it drops no pixel
// the light lights.
raster::Scissor SphereScissor(const glm::mat4& clip, const glm::vec3& centre, float radius, uint32_t width_px,
                              uint32_t height_px) {
  raster::Scissor scissor;
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p = centre + radius * glm::vec3(corner & 1 ? 1.0f : -1.0f, corner & 2 ? 1.0f : -1.0f,
                                                    corner & 4 ? 1.0f : -1.0f);
    const glm::vec4 c = clip * glm::vec4(p, 1.0f);
    if (!(c.w > 1e-6f)) return scissor;  // disabled: the whole target
    const double x = (static_cast<double>(c.x) / c.w * 0.5 + 0.5) * width_px;
    const double y = (0.5 - static_cast<double>(c.y) / c.w * 0.5) * height_px;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  scissor.enable = true;
  scissor.x0 = static_cast<int32_t>(std::clamp(std::floor(x0) - 1.0, 0.0, static_cast<double>(width_px)));
  scissor.y0 = static_cast<int32_t>(std::clamp(std::floor(y0) - 1.0, 0.0, static_cast<double>(height_px)));
  scissor.x1 = static_cast<int32_t>(std::clamp(std::ceil(x1) + 1.0, 0.0, static_cast<double>(width_px)));
  scissor.y1 = static_cast<int32_t>(std::clamp(std::ceil(y1) + 1.0, 0.0, static_cast<double>(height_px)));
  return scissor;
}

// Per-tile light lists. A tile's surfaces lie, in window coordinates, inside its pixel rectangle (widened by
// 2 px: pixel centres, MSAA sample offsets) times the depth range of its samples (widened by 4 quanta of
// D24 plus 2^-19 relative for 20e4, to cover the encode's rounding); the world box of that frustum piece's 8
// corners contains it (a frustum piece is the convex hull of its corners). Samples still at the clear depth
// (sky, 1.0) form a second, thin piece at the far plane. A light whose range sphere (radius widened by 0.1 %
// + 1 cm for the float error of positions) misses both boxes adds 0 to every pixel of the tile (the range
// window is 0 at d >= range; the scissor and the mesh culling rest on the same fact), so the tile is off in
// its pass's raster::TileMask.
constexpr int32_t kLightTilePx = 16;

struct DepthPiece {
  bool any = false;
  glm::dvec3 lo{0.0}, hi{0.0};  // world box
};

struct LightTiles {
  int32_t tiles_x = 0, tiles_y = 0;
  std::vector<std::array<DepthPiece, 2>> pieces;  // [surfaces, far plane] per tile
};

LightTiles MakeLightTiles(const LitContext& context, const raster::SurfaceImage& depth) {
  LightTiles tiles;
  const int32_t w = static_cast<int32_t>(depth.width_px), h = static_cast<int32_t>(depth.height_px);
  tiles.tiles_x = (w + kLightTilePx - 1) / kLightTilePx;
  tiles.tiles_y = (h + kLightTilePx - 1) / kLightTilePx;
  tiles.pieces.resize(static_cast<size_t>(tiles.tiles_x) * tiles.tiles_y);
  const glm::dmat4 from_clip = glm::inverse(glm::dmat4(context.clip));
  const double quantum = 1.0 / 16777215.0;
  for (int32_t ty = 0; ty < tiles.tiles_y; ++ty)
    for (int32_t tx = 0; tx < tiles.tiles_x; ++tx) {
      const int32_t x0 = tx * kLightTilePx, y0 = ty * kLightTilePx;
      const int32_t x1 = std::min(w, x0 + kLightTilePx), y1 = std::min(h, y0 + kLightTilePx);
      double z_lo = 2.0, z_hi = -1.0;
      bool far = false;
      for (int32_t y = y0; y < y1; ++y)
        for (int32_t x = x0; x < x1; ++x)
          for (uint32_t s = 0; s < depth.samples; ++s) {
            const uint32_t bits = formats::DepthBitsOf(
                depth.words[depth.WordIndex(static_cast<uint32_t>(x), static_cast<uint32_t>(y), s)]);
            if (bits == formats::DepthBitsOf(kDepthClearBits)) {
              far = true;
              continue;
            }
            const double z = formats::DecodeDepth24(depth.depth_format, bits);
            z_lo = std::min(z_lo, z), z_hi = std::max(z_hi, z);
          }
      const auto piece = [&](double za, double zb) {
        DepthPiece p;
        p.any = true;
        za = std::max(0.0, za - 4.0 * quantum - za * 0x1p-19);
        zb = std::min(1.0, zb + 4.0 * quantum + zb * 0x1p-19);
        p.lo = glm::dvec3(1e300), p.hi = glm::dvec3(-1e300);
        for (int corner = 0; corner < 8; ++corner) {
          const double px = (corner & 1 ? x1 + 2 : x0 - 2), py = (corner & 2 ? y1 + 2 : y0 - 2);
          const glm::dvec4 c(px / w * 2.0 - 1.0, 1.0 - py / h * 2.0, corner & 4 ? zb : za, 1.0);
          const glm::dvec4 q = from_clip * c;
          if (!(q.w > 1e-12)) {  // behind the eye: unbounded
            p.lo = glm::dvec3(-1e300), p.hi = glm::dvec3(1e300);
            return p;
          }
          const glm::dvec3 world = glm::dvec3(q) / q.w;
          p.lo = glm::min(p.lo, world), p.hi = glm::max(p.hi, world);
        }
        return p;
      };
      auto& out = tiles.pieces[static_cast<size_t>(ty) * tiles.tiles_x + tx];
      if (z_lo <= z_hi) out[0] = piece(z_lo, z_hi);
      if (far) out[1] = piece(1.0, 1.0);
    }
  return tiles;
}

bool SphereMeetsBox(const glm::dvec3& centre, double radius, const DepthPiece& box) {
  if (!box.any) return false;
  const glm::dvec3 d = glm::max(glm::max(box.lo - centre, centre - box.hi), glm::dvec3(0.0));
  return glm::dot(d, d) < radius * radius;
}

// The tiles `light` can reach; null when that is all of them.
std::shared_ptr<const raster::TileMask> LightTileMask(const LightTiles& tiles,
                                                      const shaders::PunctualLight& light, bool& none) {
  auto mask = std::make_shared<raster::TileMask>();
  mask->tile_px = kLightTilePx;
  mask->tiles_x = tiles.tiles_x;
  mask->tiles_y = tiles.tiles_y;
  mask->on.resize(tiles.pieces.size());
  const glm::dvec3 centre(light.position);
  const double radius = static_cast<double>(light.range_m) * 1.001 + 0.01;
  bool all = true;
  none = true;
  for (size_t t = 0; t < tiles.pieces.size(); ++t) {
    const bool on = SphereMeetsBox(centre, radius, tiles.pieces[t][0]) ||
                    SphereMeetsBox(centre, radius, tiles.pieces[t][1]);
    mask->on[t] = on ? 1 : 0;
    all = all && on;
    none = none && !on;
  }
  if (all) return nullptr;
  return mask;
}

// The light-only shader of mesh `m` for `light` (light_only_shader.h: the same bytes as the layered material
// under this light alone, without self-illumination), times the exposure, through the scheme's split.
const raster::PixelShader* AddLightOnlyShader(DrawStore& store, const LitContext& context, size_t m,
                                              const shaders::PunctualLight& light,
                                              const GBufferImages& gbuffer) {
  const PreparedScene& prepared = context.prepared;
  auto shader = std::make_unique<shaders::LightOnlyShader>();
  shader->params = prepared.meshes[m].material.params;
  shader->params.exposure = context.exposure;
  shader->params.self_illum_intensity = 0.0f;  // added once, by static lighting
  shader->light = light;
  shader->attenuation = shaders::DistanceAttenuation::kInverseSquareRangeWindow;
  shader->eye = context.eye;
  shader->alpha = prepared.meshes[m].material.alpha;
  shader->two_sided = prepared.meshes[m].material.double_sided;
  shader->gbuffer = {&gbuffer.albedo, &gbuffer.normal, &gbuffer.blocks};
  const raster::PixelShader* inner = store.Add(std::move(shader));
  return store.Add(std::make_unique<shaders::HdrSplitShader>(inner, context.options.scheme));
}

}  // namespace

core::Expected<uint64_t> DrawDynamicLights(raster::Renderer& renderer, DrawStore& store,
                                           const LitContext& context, const GBufferImages& gbuffer,
                                           const raster::SurfaceImage& depth) {
  const scenes::Scene& scene = context.scene();
  const PreparedScene& prepared = context.prepared;
  const FrameOptions& options = context.options;
  // Colour only: the lights add no coverage (alpha keeps the opaque pass's value; for fp32, target 1's second
  // channel is alpha).
  raster::PipelineState additive;
  for (size_t t = 0; t < context.formats.size(); ++t) {
    additive.blend[t] = raster::AdditiveBlend();
    additive.blend[t].write_mask = context.fp32() && t == 1 ? 0x1 : 0x7;
  }
  uint64_t draws = 0;
  LightTiles tiles;  // made for the first light with a range
  const bool baked_lights =
      prepared.lightmap != nullptr && prepared.lightmap->options.punctual == bake::LightmapPunctual::kStatic;
  for (const shaders::PunctualLight& light : prepared.dynamic_lights) {
    const bool bounded = options.light_culling && light.range_m > 0.0f &&
                         light.kind != shaders::PunctualLightKind::kDirectional;
    const raster::Scissor scissor = bounded ? SphereScissor(context.clip, light.position, light.range_m,
                                                            options.width_px, options.height_px)
                                            : raster::Scissor{};
    if (scissor.enable && (scissor.x0 >= scissor.x1 || scissor.y0 >= scissor.y1)) continue;
    std::shared_ptr<const raster::TileMask> tile_mask;
    if (bounded) {
      if (tiles.pieces.empty()) tiles = MakeLightTiles(context, depth);
      bool none = false;
      tile_mask = LightTileMask(tiles, light, none);
      if (none) continue;
    }
    for (size_t m : OpaqueMeshes(scene)) {
      // A light map baked with `--punctual static` already holds these lights (their direct light and
      // bounces, and through the dominant light their specular), as Halo's static lights: light-mapped
      // meshes do not get them again here.
      if (baked_lights && prepared.lightmap->lightmapped[m]) continue;
      if (bounded && glm::length(prepared.meshes[m].bounds_center - light.position) >=
                         light.range_m + prepared.meshes[m].bounds_radius)
        continue;
      ++draws;
      if (context.skip_blended) continue;
      raster::PipelineState state =
          MaterialState(scene.materials[static_cast<size_t>(scene.meshes[m].material)]);
      state.blend = additive.blend;
      state.scissor = scissor;
      state.tile_mask = tile_mask;
      state.depth_stencil = DepthState(raster::CompareFunc::kEqual, false);
      const raster::PixelShader* shader = AddLightOnlyShader(store, context, m, light, gbuffer);
      if (core::Status ok = DrawMesh(renderer, context, m, VisibilityVarying::kOne, shader, state); !ok)
        return core::MakeError(ok.error().message);
    }
  }
  return draws;
}

}  // namespace xs::frame
