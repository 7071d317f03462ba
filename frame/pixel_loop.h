// The per-pixel loops of the frame's CPU passes (postprocess, the resolve's reconstruction) split over
// FrameOptions::threads. Owns: the split. Each pixel is computed from its own inputs and written to its own
// slots only, so the split (and the thread count) cannot change a bit; threads <= 1 runs the loop on the
// caller, in order, as before.
#pragma once

#include <algorithm>
#include <cstddef>

#include <tbb/task_arena.h>

#include "core/parallel_for.h"

namespace xs::frame {

// body(begin, end) for consecutive ranges of `chunk` items (the last one shorter) covering [0, count), on up
// to `threads` threads.
template <typename Body>
void ForEachRange(int threads, size_t count, size_t chunk, const Body& body) {
  const size_t chunks = (count + chunk - 1) / chunk;
  if (threads <= 1 || chunks <= 1) {
    body(size_t{0}, count);
    return;
  }
  tbb::task_arena arena(threads);
  arena.execute([&] {
    core::ParallelFor(size_t{0}, chunks,
                      [&](size_t k) { body(k * chunk, std::min(count, (k + 1) * chunk)); });
  });
}

// body(begin, end) for consecutive pixel ranges covering [0, count), on up to `threads` threads.
template <typename Body>
void ForEachPixelRange(int threads, size_t count, const Body& body) {
  ForEachRange(threads, count, 16384, body);
}

}  // namespace xs::frame
