// Limits of the scenes module: the largest inputs the glTF loader accepts, checked from counts in the
// file before anything is allocated. Owns: those numbers and why they keep the arithmetic safe. Does not
// own: image size limits (core/image_io.h) or raster limits (raster/limits.h).
#pragma once

#include <cstdint>

namespace xs::scenes {

// A .gltf/.glb file and every external buffer or image it names: at most 1 GiB each. tinygltf takes sizes
// as unsigned int and hands image sizes to stb as int, so anything at or above 2^31 would wrap.
inline constexpr uint64_t kMaxGltfFileBytes = uint64_t{1} << 30;

// Elements in one accessor: 2^28. With strides below 2^31 (glTF caps them at 252), offset + stride * count
// stays below 2^60 and never wraps a uint64_t.
inline constexpr uint64_t kMaxAccessorElements = uint64_t{1} << 28;

// Vertices and triangles in the whole flattened scene (after instancing, strip/fan expansion and flat-normal
// unwelding): 2^26 each. 3 * triangles indices and every index fit a uint32_t with room to spare, and a
// small hostile file (a huge count without a bufferView, or one mesh instanced by many nodes) is refused
// before it can ask for more than ~5 GiB of vertex data (2^26 vertices x 72 bytes of attributes).
inline constexpr uint64_t kMaxSceneVertices = uint64_t{1} << 26;
inline constexpr uint64_t kMaxSceneTriangles = uint64_t{1} << 26;

// JSON nesting depth: tinygltf converts "extras" and "extensions" to its Value type recursively, so a file
// nested deeper than this is refused before parsing instead of overflowing the stack.
inline constexpr int kMaxJsonDepth = 256;

}  // namespace xs::scenes
