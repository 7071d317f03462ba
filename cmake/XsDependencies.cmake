# All dependencies come from Debian 12 packages (scripts/install-deps.sh installs them) and are found
# here with find_package; nothing is vendored or downloaded. Each module links only what it uses.
find_package(glm CONFIG REQUIRED)                       # libglm-dev: vector math (raster, shaders_cpp)
find_package(OpenEXR CONFIG REQUIRED)                   # libopenexr-dev: EXR tables and HDR images
find_package(OpenImageIO CONFIG REQUIRED)               # libopenimageio-dev: PNG/EXR/HDR image I/O (core)
find_package(embree 3 CONFIG REQUIRED)                  # libembree-dev: visibility rays (bake)
find_package(TinyGLTF CONFIG REQUIRED)                  # libtinygltf-dev: glTF 2.0 loading (scenes)
find_package(TBB CONFIG REQUIRED)                       # libtbb-dev: worker threads (raster, tests)
find_package(CLI11 CONFIG REQUIRED)                     # libcli11-dev: argument parsing (cli)
find_package(nlohmann_json 3 CONFIG REQUIRED)           # nlohmann-json3-dev: JSON output (cli)
find_package(hwy CONFIG REQUIRED)                       # libhwy-dev: Google Highway SIMD lanes, run-time dispatch (shaders_cpp)
find_package(PNG REQUIRED)                              # libpng-dev: the display PNG writer (core/png_encode.h)
find_package(ZLIB REQUIRED)                             # zlib1g-dev: crc32 of raw dumps, deflate of report data
if(XS_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)                   # libgtest-dev: the test suite
endif()
find_package(benchmark CONFIG QUIET)                    # libbenchmark-dev: micro-benchmarks (optional)
# The BC3 encoder's references, for its tests and `xenoscope bench bc3_encode` only (never in a product path):
# (Debian 12's libsquish.pc has an empty prefix, so its include path is "/include": found by hand instead.)
find_library(XS_SQUISH_LIBRARY squish REQUIRED)         # libsquish-dev: cluster-fit DXT5 encoder
find_path(XS_SQUISH_INCLUDE_DIR squish.h REQUIRED)
find_path(XS_STB_INCLUDE_DIR stb_dxt.h PATH_SUFFIXES stb REQUIRED)  # libstb-dev: stb_dxt.h (header only)

# Debian 12's OpenImageIOConfig.cmake lists /usr/include/opencv4 in the imported target's include directories
# although libopenimageio-dev does not depend on OpenCV's headers; CMake refuses a non-existent include path.
# Drop include directories that do not exist rather than installing OpenCV for nothing.
foreach(xs_oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  get_target_property(xs_oiio_includes ${xs_oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
  if(xs_oiio_includes)
    set(xs_oiio_kept "")
    foreach(dir IN LISTS xs_oiio_includes)
      if(EXISTS "${dir}")
        list(APPEND xs_oiio_kept "${dir}")
      endif()
    endforeach()
    set_target_properties(${xs_oiio_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${xs_oiio_kept}")
  endif()
endforeach()
