# Warnings and floating-point strictness live in INTERFACE targets (docs/architecture.md: never global flags).
# Bit-exactness is the product: every FP operation must be the IEEE single operation the source says,
# so contraction into FMA is off and fast-math is never enabled. -fno-math-errno only drops errno writes from
# sqrt and friends (their results are the same IEEE values) so that they inline and vectorise.
add_library(xs_strict_fp INTERFACE)
add_library(xs::strict_fp ALIAS xs_strict_fp)
target_compile_options(xs_strict_fp INTERFACE
  -ffp-contract=off -fno-fast-math -fno-math-errno)

add_library(xs_warnings INTERFACE)
add_library(xs::warnings ALIAS xs_warnings)
target_compile_options(xs_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -Werror=switch)
if(XS_WERROR)
  target_compile_options(xs_warnings INTERFACE -Werror)
endif()

add_library(xs_sanitize INTERFACE)
add_library(xs::sanitize ALIAS xs_sanitize)
if(XS_SANITIZE)
  target_compile_options(xs_sanitize INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(xs_sanitize INTERFACE -fsanitize=address,undefined)
endif()
# The fuzz preset: every library carries libFuzzer's coverage counters too (the harnesses add the driver), so
# the fuzzer is guided by the code under test, not only by the harness file.
if(XS_FUZZ)
  target_compile_options(xs_sanitize INTERFACE -fsanitize=fuzzer-no-link)
endif()
# ThreadSanitizer (the tsan preset): every target of the project; TBB itself is not instrumented (README).
option(XS_TSAN "Build with ThreadSanitizer" OFF)
if(XS_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Every project target links this one bundle.
add_library(xs_build INTERFACE)
add_library(xs::build ALIAS xs_build)
target_link_libraries(xs_build INTERFACE xs_strict_fp xs_warnings xs_sanitize)
