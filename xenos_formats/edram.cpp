// The out-of-line part of edram.h: the programmer-error report behind its checks.
#include "xenos_formats/edram.h"

#include <cstdio>
#include <cstdlib>

namespace xs::formats::edram_detail {

void CheckFailed(const char* condition, uint32_t value, uint32_t limit) {
  std::fprintf(stderr, "xenos_formats/edram.h: check failed: %s (value %u, limit %u)\n", condition, value,
               limit);
  std::abort();
}

}  // namespace xs::formats::edram_detail
