# The golden library (golden/) and the project's frame goldens, which run through it (frames.json).
file(GLOB XS_GOLDEN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(XS_GOLDEN_TESTS AND TARGET xs_golden)
  xs_add_gtest(xs_golden_tests SOURCES ${XS_GOLDEN_TESTS} LINK xs::golden nlohmann_json::nlohmann_json)
  target_include_directories(xs_golden_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(xs_golden_tests PRIVATE XS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
                                                    XS_GOLDEN_FAILURE_DIR="${CMAKE_BINARY_DIR}/golden-failures"
                                                    XS_LIGHTMAP_CACHE_DIR="${CMAKE_BINARY_DIR}/lightmap-cache")
endif()
