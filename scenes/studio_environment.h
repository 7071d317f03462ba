// The environment a glTF file gets when it brings no light of its own (no KHR_lights_punctual) and the
// command line names none (cli/scene_source.cpp applies it): a neutral procedural "studio", so that a model's
// base colours read at the metered exposure the way they do in glTF viewers' default look-dev environments,
// instead of the outdoor Preetham sky whose 1e5 lux sun and black ground blow the lit side out and crush the
// rest. Owns: the studio's luminance distribution. Does not own: how an environment map is rendered
// (frame/environment.h).
//
// Luminance along unit direction d = (x, y, z), neutral grey (R = G = B, Rec.709 linear), cd/m^2:
//   L(d) = kStudioLuminance * (0.35 + 0.25 * (y + 1) + 6 * max(0, d . k)^16)
// with k = normalize(-1, 2, 1.5) (a soft key up and to the left of the default camera, which looks along -Z
// from +Z). Why: the smooth floor-to-ceiling gradient (0.35 below to 0.85 overhead, a 2.4:1 ratio, like a
// grey studio with a darker floor) gives every orientation light, so no side is black; the one broad key
// (lobe half-width ~17 degrees, peak 2.5x) gives shape and a visible highlight on glossy surfaces, and is
// weak enough that a white Lambertian surface facing it is lit only ~1.6x the average, well inside the tone
// curve at the metered exposure (tests/frame/studio_environment_test.cpp). No sun, no colour: the base
// colours are shown as they are.
#pragma once

#include <memory>

#include "scenes/environment_map.h"
#include "scenes/scene.h"

namespace xs::scenes {

inline constexpr float kStudioLuminance = 1000.0f;  // cd/m^2: a lit interior's level, a choice

// L(d) above, without kStudioLuminance.
double StudioRelativeLuminance(double x, double y, double z);

// The studio as an equirect map (256 x 128 texels, each L at its centre) in a kMap environment.
SceneEnvironment StudioEnvironment();

}  // namespace xs::scenes
