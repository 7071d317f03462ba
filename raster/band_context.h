// What the execution of one predicated-tiling band's bins reads and writes: the target set, the EDRAM words
// and where each surface of the band lies in them. Owns: BandContext and BinRect (not resolve.h's PixelRect).
// Does not own: the placement itself (predicated_tiling.cpp) or the storage (edram_storage.h). Several
// threads share one BandContext; each writes only the pixels of its own bin (renderer.h invariants).
#pragma once

#include <cstdint>

#include "raster/edram_storage.h"
#include "raster/renderer.h"

namespace xs::raster {

// Half-open pixel rectangle [x0, x1) x [y0, y1) in target coordinates.
struct BinRect {
  int32_t x0, y0, x1, y1;
};

struct BandContext {
  const RendererOptions* options = nullptr;
  const TargetSetup* targets = nullptr;
  uint32_t* edram = nullptr;                            // EdramStorage::Data()
  const SurfaceAddressing* color_addressing = nullptr;  // one per colour target, for this band's rows
  SurfaceAddressing depth_addressing;
  int32_t band_y0 = 0;  // first target row of the band: EDRAM row 0
  uint32_t samples = 1;
  const SampleOffset* sample_offsets = nullptr;  // `samples` of them
};

}  // namespace xs::raster
