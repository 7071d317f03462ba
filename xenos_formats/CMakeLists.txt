# xs_formats: hardware truth only — number formats, render-target codecs, traits, EDRAM, HDR schemes.
# Depends on the C++ standard library alone (docs/architecture.md).
file(GLOB XS_FORMATS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(xs_formats ${XS_FORMATS_SOURCES})
add_library(xs::formats ALIAS xs_formats)
target_include_directories(xs_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_formats PUBLIC xs::strict_fp PRIVATE xs::warnings xs::sanitize)
