// The `stops` built-in scene: an exposure wedge for measuring a render-target scheme's usable range from
// rendered pixels (compare/stops_wedge_measure.h). Owns: the wedge's layout, its emission values and where
// each column lands on screen. Does not own: the scene types (scene.h), the measurement.
//
// A flat wall facing an orthographic camera (ymag = 1: the wall's y in [-1, 1] fills the frame's height; the
// visible half-width is the viewport aspect), drawn unlit in effect: every patch is emissive with black base
// colour, the environment is uniform black, there are no lights and no visible sky, so each pixel's radiance
// is exactly its patch's emission (emissive_factor 1 x emissive_strength, cd/m^2; material_mapping.h).
// Rows, top to bottom: one band per stop k = +8 ... -24 (kMaxStop ... kMinStop) whose column c of
// kColumnsPerStop holds 2^(k + (c + 0.5) / kColumnsPerStop) cd/m^2 (a smooth gradient through [2^k, 2^(k+1))
// in steps of 2^(1/64) = 1.09 %); then three saturated ramps (pure red, green, blue) through stops
// kRampMinStop ... kRampMaxStop. The wall spans x in [-kHalfWidthM, kHalfWidthM]; the frame must be at least
// that wide (aspect >= 1.6) for every column to show.
// White: with exposure 0 stops, display white (exposed 1) is 1 cd/m^2, the band k = 0's left edge; so the
// stops are relative to white. `xenoscope compare stops` renders at exposure 0 unless told otherwise.
#pragma once

#include <cstdint>
#include <optional>

#include "scenes/scene.h"

namespace xs::scenes {

struct StopsWedge {
  static constexpr int kMinStop = -24;
  static constexpr int kMaxStop = 8;
  static constexpr int kBands = kMaxStop - kMinStop + 1;
  static constexpr int kColumnsPerStop = 64;
  static constexpr int kRamps = 3;
  static constexpr int kRampMinStop = -8;
  static constexpr int kRampMaxStop = 2;
  static constexpr int kRampColumns = 64;
  static constexpr int kRows = kBands + kRamps;
  static constexpr float kHalfWidthM = 1.6f;
  static constexpr float kHalfHeightM = 1.0f;

  // Emission of band `band` (0 = kMaxStop, top) column `column`, cd/m^2: float(2^(stop + (c + 0.5) / 64)).
  static float BandRadiance(int band, int column);
  static int BandStop(int band) { return kMaxStop - band; }
  // The pixel whose centre lies in the middle of a cell (row 0 = top), for a frame of width x height; nullopt
  // when the frame is too narrow for the wall or a cell is under 2 px.
  struct Pixel {
    uint32_t x = 0, y = 0;
  };
  static std::optional<Pixel> CellPixel(int row, int column, int columns_in_row, uint32_t width_px,
                                        uint32_t height_px);
};

Scene MakeStopsWedgeScene();

}  // namespace xs::scenes
