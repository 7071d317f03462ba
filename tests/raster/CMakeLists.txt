file(GLOB XS_RASTER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
xs_add_gtest(xs_raster_tests SOURCES ${XS_RASTER_TESTS} LINK xs::raster LABELS threaded)  # threaded: run by the tsan test preset
target_include_directories(xs_raster_tests PRIVATE ${PROJECT_SOURCE_DIR})
