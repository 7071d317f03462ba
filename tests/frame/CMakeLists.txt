file(GLOB XS_FRAME_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
xs_add_gtest(xs_frame_tests SOURCES ${XS_FRAME_TESTS} LINK xs::frame nlohmann_json::nlohmann_json hwy::hwy
              OpenEXR::OpenEXR LABELS threaded)  # OpenEXR: writes envmap-tagged EXRs; threaded: the tsan preset
target_include_directories(xs_frame_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(xs_frame_tests PRIVATE XS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
                                                 XS_GOLDEN_FAILURE_DIR="${CMAKE_BINARY_DIR}/golden-failures")
