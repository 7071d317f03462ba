// Choosing the view of a scene from the command line: the orbit form of the default camera (scene.h
// DefaultCamera) and picking one of a file's cameras. Owns: the framing rule with a yaw and pitch, and camera
// selection by index or name. Does not own: projection (frame/), the cameras' own data (scene.h).
//
// Framing rule (OrbitCamera): perspective, 45 degree vertical field of view; the bounding sphere of the
// scene's box (centre of the box, radius half its diagonal; r = 1 for empty or single-point bounds) seen from
// the direction o = (cos p sin y, sin p, cos p cos y) (yaw y about +Y from +Z towards +X, pitch p upwards),
// looking at the centre along -o with +Y up, at the distance d = r / sin(h) where h is the smaller of the
// vertical and horizontal half fields of view (h = min(22.5 deg, atan(aspect tan 22.5 deg))), so the whole
// sphere is inside the view for any aspect; znear = (d - r) / 2, zfar = 2 (d + r). Yaw 0, pitch 0 and aspect
// >= 1 is DefaultCamera. Pitch is limited to [-89, 89] degrees (the up vector is undefined at the poles).
#pragma once

#include <string>

#include "core/expected.h"
#include "scenes/scene.h"

namespace xs::scenes {

SceneCamera OrbitCamera(const SceneBounds& bounds, double yaw_deg, double pitch_deg, double aspect);

// `which` is an index into scene.cameras (decimal digits) or a camera's name (exact). Errors list the
// cameras there are.
core::Expected<SceneCamera> SelectSceneCamera(const Scene& scene, const std::string& which);

}  // namespace xs::scenes
