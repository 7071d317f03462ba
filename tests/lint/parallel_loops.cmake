# Lint: every TBB parallel algorithm of the project goes through xs::core::ParallelFor (core/parallel_for.h).
# Under ThreadSanitizer that wrapper annotates a loop's spawn and join and has TSan ignore a TBB worker only
# outside loop bodies; the body of a raw tbb::parallel_for / parallel_reduce / task_group would run on a
# worker still in ignore mode, so TSan would check none of it (README, "tsan" paragraph).
#
#   cmake -DXS_SOURCE_DIR=<tree> -P tests/lint/parallel_loops.cmake
#
# Scans every .h/.hpp/.cpp/.cc under XS_SOURCE_DIR except build folders, core/ (the wrapper itself) and the
# allowed files below, and fails naming each offending file:line.
cmake_minimum_required(VERSION 3.25)
if(NOT XS_SOURCE_DIR)
  message(FATAL_ERROR "parallel_loops.cmake: set -DXS_SOURCE_DIR=<source tree>")
endif()

# Allowed raw TBB algorithms, each with its reason.
#  tests/xenos_formats/float_sweep.h: the 2^32-pattern codec sweeps need a reduction (parallel_reduce), which
#    ParallelFor does not offer; they run in xs_formats_tests, which the tsan preset does not build (label
#    `threaded` is raster, frame, compare and bake only), and their bodies only read the codec under test
#    and return a value (no shared writes to check).
set(allowed "tests/xenos_formats/float_sweep.h")
# Skipped folders: the wrapper, build trees, and this lint's own failing fixture.
set(skipped_prefixes "core/" "build/" "tests/lint/fixture/")

set(pattern "(tbb::|tbb/)(parallel_[a-z_]+|task_group)")
file(GLOB_RECURSE files RELATIVE "${XS_SOURCE_DIR}" "${XS_SOURCE_DIR}/*.h" "${XS_SOURCE_DIR}/*.hpp"
     "${XS_SOURCE_DIR}/*.cpp" "${XS_SOURCE_DIR}/*.cc")
set(found "")
set(scanned 0)
foreach(file IN LISTS files)
  set(skip OFF)
  foreach(prefix IN LISTS skipped_prefixes)
    string(FIND "${file}" "${prefix}" at)
    if(at EQUAL 0)
      set(skip ON)
    endif()
  endforeach()
  if(skip OR file IN_LIST allowed)
    continue()
  endif()
  math(EXPR scanned "${scanned} + 1")
  file(STRINGS "${XS_SOURCE_DIR}/${file}" lines)
  set(line_number 0)
  foreach(line IN LISTS lines)
    math(EXPR line_number "${line_number} + 1")
    if(line MATCHES "${pattern}")
      string(APPEND found "${file}:${line_number}: raw TBB '${CMAKE_MATCH_0}': use xs::core::ParallelFor "
                          "(core/parallel_for.h) so ThreadSanitizer checks the loop body\n")
    endif()
  endforeach()
endforeach()
if(scanned EQUAL 0)
  message(FATAL_ERROR "parallel_loops.cmake: no source file found under '${XS_SOURCE_DIR}'")
endif()
if(found)
  message(FATAL_ERROR "${found}")
endif()
message(STATUS "parallel_loops: ${scanned} files, no raw TBB parallel algorithm outside core/")
