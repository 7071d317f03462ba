# xs_core: errors as values, text parsing, image I/O over OpenImageIO, atomic file output, progress, the
# parallel loop (parallel_for.h, over TBB).
# Usable by every module but xenos_formats (docs/architecture.md).
file(GLOB XS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(xs_core ${XS_CORE_SOURCES})
add_library(xs::core ALIAS xs_core)
target_include_directories(xs_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_core PUBLIC xs::strict_fp TBB::tbb PRIVATE OpenImageIO::OpenImageIO xs::warnings xs::sanitize)
