#!/bin/sh
# Writes the small HDR environment maps of the golden cases with --envmap (tests/golden/envmaps/), from
# analytic functions, with oiiotool (Debian openimageio-tools; only to regenerate, not to build or test).
#   studio_dark_64x32.exr  64 x 32 equirect (2:1, cell-centred, sky_map.h's axes): a vertical gradient
#                          from (1.0, 1.0, 1.1) cd/m^2 at the top row to (0.1, 0.09, 0.08) at the bottom row,
#                          with one 6 x 3 px softbox of (200, 190, 170) at columns 20..25, rows 6..8 (up and
#                          to the +X side of the front): a dark studio whose bright part is small.
#   faces_openexr_16x96.exr  OpenEXR cube (ImfEnvmap.h CubeMap: 16 x 96, faces +X, -X, +Y, -Y, +Z, -Z top to
#                          bottom; detected by its 1:6 shape, since oiiotool 2.4 cannot write OpenEXR's `envmap`
#                          attribute — the tagged files are tests/frame/openexr_envmap_test.cpp's, written
#                          through the OpenEXR library): each face a vertical gradient of its own colour,
#                          brighter at the face's top row, so the face order and up/down show.
# Half floats, ZIP compression; a few KiB each.
set -eu
out="$(dirname "$0")/../tests/golden/envmaps"
mkdir -p "$out"
common="--eraseattrib DateTime|Exif:ImageHistory -d half --compression zip"

oiiotool --nosoftwareattrib \
  --pattern constant:color=200,190,170 6x3 3 \
  --pattern fill:top=1.0,1.0,1.1:bottom=0.1,0.09,0.08 64x32 3 \
  --paste +20+6 $common -o "$out/studio_dark_64x32.exr"

face() {  # face colour (top row) -> a 16 x 16 gradient down to a tenth of it
  oiiotool --nosoftwareattrib --pattern "fill:top=$1:bottom=$2" 16x16 3 -o "$3"
}
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
face 8,1,1 0.8,0.1,0.1 "$tmp/px.exr"      # +X red
face 1,8,8 0.1,0.8,0.8 "$tmp/nx.exr"      # -X cyan
face 8,8,8 0.8,0.8,0.8 "$tmp/py.exr"      # +Y white (up)
face 0.5,0.4,0.3 0.05,0.04,0.03 "$tmp/ny.exr"  # -Y dark brown (ground)
face 1,1,8 0.1,0.1,0.8 "$tmp/pz.exr"      # +Z blue
face 8,8,1 0.8,0.8,0.1 "$tmp/nz.exr"      # -Z yellow
oiiotool --nosoftwareattrib "$tmp/px.exr" "$tmp/nx.exr" "$tmp/py.exr" "$tmp/ny.exr" "$tmp/pz.exr" "$tmp/nz.exr" \
  --mosaic 1x6 $common -o "$out/faces_openexr_16x96.exr"
ls -l "$out"
