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
if(XS_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)                   # libgtest-dev: the test suite
endif()
find_package(benchmark CONFIG QUIET)                    # libbenchmark-dev: micro-benchmarks (optional)
