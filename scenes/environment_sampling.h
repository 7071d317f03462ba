// Sampling an environment map (SceneEnvironment kind kMap) along a direction: the one rule the frame (its
// background, SH probe and reflection cube, frame/environment.h) and the light-map bake (its sky,
// bake/lightmap/lightmap_transport.h) share, so that both see the same environment. Owns: the bilinear rule,
// the rotation and the scale. Does not own: reading the file (scenes/environment_map.h) or the directions of
// the layouts (shaders_cpp/math/sky_map.h, followed exactly).
//
// Radiance (cd/m^2) along world direction d: the map direction m = Ry(-rotation) d (the map turned by
// +rotation about +Y, right-handed, so +Z moves towards +X), sampled bilinearly between texel centres
// (equirect: wrapping across the longitude seam, clamped at the pole rows; cube: within the face m hits,
// clamped at its edges; the OpenEXR layouts, ImfEnvmap.h, between their point texels, clamped, since their
// edge texels already lie on the face edges or the seam), in double, times radiance_scale (the file's values
// x 2^(--envmap-scale)).
#pragma once

#include <glm/glm.hpp>

#include "scenes/environment_map.h"
#include "scenes/scene.h"

namespace xs::scenes {

// The map's own value along map direction m (unscaled, unrotated). m need not be unit; zero gives texel 0.
glm::dvec3 SampleEnvironmentMap(const EnvironmentMapImage& map, const glm::dvec3& m);

// Scene radiance along world direction d for a kMap environment (see the header comment); zero without a map.
glm::dvec3 EnvironmentMapRadiance(const SceneEnvironment& env, const glm::dvec3& d);

}  // namespace xs::scenes
