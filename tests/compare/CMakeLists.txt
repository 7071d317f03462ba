file(GLOB XS_COMPARE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
xs_add_gtest(xs_compare_tests SOURCES ${XS_COMPARE_TESTS} LINK xs::compare nlohmann_json::nlohmann_json LABELS threaded)  # threaded: run by the tsan test preset
target_include_directories(xs_compare_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(xs_compare_tests PRIVATE XS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
                                                 XS_GOLDEN_FAILURE_DIR="${CMAKE_BINARY_DIR}/golden-failures")
