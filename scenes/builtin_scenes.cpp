#include "scenes/builtin_scenes.h"

#include "scenes/builtin_assembly.h"
#include "scenes/stops_wedge.h"

namespace xs::scenes {

const std::vector<BuiltinSceneInfo>& BuiltinScenes() {
  static const std::vector<BuiltinSceneInfo> kScenes = {
      {"hangar",
       "interior 24x9x36 m, one 10x6 m opening onto a sunlit apron and Preetham sky; armoured figure "
       "silhouetted, dark side bays, polished and metal surfaces, 4 point lights + a ceiling spot, "
       "glass panes, emissive strips; the sun's bounce light comes from the light map"},
      {"outdoor",
       "60 m walled yard under a Preetham sky, sun 35 deg up: spheres of varying roughness (dielectric and "
       "gold), "
       "boxes, chrome ring, metal post, glass ball and cube; eye-height camera"},
      {"stops",
       "exposure wedge: emissive gradient bands, one per stop from -24 to +8 relative to white (1 cd/m^2 "
       "at exposure 0), and red, green and blue ramps; orthographic (scenes/stops_wedge.h)"},
  };
  return kScenes;
}

std::optional<Scene> MakeBuiltinScene(std::string_view name) {
  if (name == "hangar") return builtin_detail::MakeHangar();
  if (name == "outdoor") return builtin_detail::MakeOutdoor();
  if (name == "stops") return MakeStopsWedgeScene();
  return std::nullopt;
}

bool IsBuiltinScene(std::string_view name) {
  for (const BuiltinSceneInfo& info : BuiltinScenes())
    if (info.name == name) return true;
  return false;
}

}  // namespace xs::scenes
