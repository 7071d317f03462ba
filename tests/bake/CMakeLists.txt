file(GLOB XS_BAKE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/dxt/*_test.cpp)
xs_add_gtest(xs_bake_tests SOURCES ${XS_BAKE_TESTS} LINK xs::bake LABELS threaded)  # threaded: run by the tsan test preset
target_include_directories(xs_bake_tests PRIVATE ${PROJECT_SOURCE_DIR})
# The BC3 encoder's references (test and benchmark only): libsquish's cluster fit and stb_dxt.
target_link_libraries(xs_bake_tests PRIVATE xs::dxt_references OpenImageIO::OpenImageIO)
