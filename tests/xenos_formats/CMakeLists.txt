# Default run: every *_test.cpp. Label `exhaustive`: every *_exhaustive.cpp (all 2^32 float patterns).
file(GLOB XS_FORMATS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB XS_FORMATS_EXHAUSTIVE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_exhaustive.cpp)
xs_add_gtest(xs_formats_tests SOURCES ${XS_FORMATS_TESTS} LINK xs::formats TBB::tbb)
target_include_directories(xs_formats_tests PRIVATE ${PROJECT_SOURCE_DIR})
if(XS_FORMATS_EXHAUSTIVE)
  xs_add_gtest(xs_formats_exhaustive SOURCES ${XS_FORMATS_EXHAUSTIVE} LINK xs::formats TBB::tbb LABELS exhaustive)
  target_include_directories(xs_formats_exhaustive PRIVATE ${PROJECT_SOURCE_DIR})
endif()
