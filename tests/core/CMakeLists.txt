file(GLOB XS_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
xs_add_gtest(xs_core_tests SOURCES ${XS_CORE_TESTS} LINK xs::core OpenImageIO::OpenImageIO)
