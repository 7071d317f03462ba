file(GLOB XS_SCENES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
xs_add_gtest(xs_scenes_tests SOURCES ${XS_SCENES_TESTS} LINK xs::scenes nlohmann_json::nlohmann_json)
target_include_directories(xs_scenes_tests PRIVATE ${PROJECT_SOURCE_DIR})
# Golden images (golden_test.cpp): the checked-in manifest and PNGs, and where a failing run writes
# actual/expected/difference images.
target_compile_definitions(xs_scenes_tests PRIVATE XS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
                                                   XS_GOLDEN_FAILURE_DIR="${CMAKE_BINARY_DIR}/golden-failures")
