# CLI tests run the built binary (its path is compiled in) and check stdout, stderr and the exit status.
file(GLOB XS_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
xs_add_gtest(xs_cli_tests SOURCES ${XS_CLI_TESTS} LINK xs::formats xs::core xs::shaders nlohmann_json::nlohmann_json
              OpenEXR::OpenEXR)  # OpenEXR: writes envmap-tagged EXRs
target_include_directories(xs_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(xs_cli_tests PRIVATE XS_CLI_PATH="$<TARGET_FILE:xenoscope>"
                                               XS_CLI_LIGHTMAP_CACHE="${CMAKE_BINARY_DIR}/lightmap-cache")
add_dependencies(xs_cli_tests xenoscope)
# The bench workloads' scenes (cli/bench_workloads.cpp, compiled in) rendered by the fast path against the
# reference path, across thread counts and Highway targets.
xs_add_gtest(xs_bench_workloads_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_workloads_frames.cpp
             ${PROJECT_SOURCE_DIR}/cli/bench_workloads.cpp LINK xs::shaders xs::bake hwy::hwy)
target_include_directories(xs_bench_workloads_tests PRIVATE ${PROJECT_SOURCE_DIR})
