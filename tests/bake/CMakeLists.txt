file(GLOB XS_BAKE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
xs_add_gtest(xs_bake_tests SOURCES ${XS_BAKE_TESTS} LINK xs::bake)
target_include_directories(xs_bake_tests PRIVATE ${PROJECT_SOURCE_DIR})
