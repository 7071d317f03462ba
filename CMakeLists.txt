# xenoscope — a bit-exact CPU model of the Xbox 360 (Xenos) render-target path.
# Module graph (docs/architecture.md): xenos_formats <- raster <- shaders_cpp <- scenes <- bake <- frame <- compare <- cli,
# with core/ usable by all but xenos_formats. Each module is one library whose links state exactly its edges.
cmake_minimum_required(VERSION 3.25)
project(xenoscope VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(XS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(XS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(XS_WERROR "Treat warnings as errors" ON)

include(cmake/XsFlags.cmake)
include(cmake/XsDependencies.cmake)

add_subdirectory(xenos_formats)
add_subdirectory(core)
add_subdirectory(raster)
add_subdirectory(shaders_cpp)
add_subdirectory(scenes)
add_subdirectory(bake)
add_subdirectory(frame)
add_subdirectory(compare)
add_subdirectory(cli)

if(XS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
