# xs_core: errors as values, text parsing, image I/O (OpenImageIO in a module loaded on first use; PNG writes
# over libpng), atomic file output, progress, the parallel loop (parallel_for.h, over TBB).
# Usable by every module but xenos_formats (docs/architecture.md).
file(GLOB XS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(xs_core ${XS_CORE_SOURCES})
add_library(xs::core ALIAS xs_core)
target_include_directories(xs_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_core PUBLIC xs::strict_fp TBB::tbb ${CMAKE_DL_LIBS} PRIVATE PNG::PNG xs::warnings xs::sanitize)

# The image codec module (core/image_codec_module.h): the only code that links OpenImageIO, dlopen'ed on the
# first image read or EXR write, so that a process that handles no image never loads OpenImageIO's ~250 shared
# libraries. Built beside the executables, where the loader looks for it; every target linking xs_core
# depends on it.
add_library(xs_image_oiio MODULE ${CMAKE_CURRENT_SOURCE_DIR}/oiio/image_oiio_module.cpp)
target_include_directories(xs_image_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_image_oiio PRIVATE OpenImageIO::OpenImageIO xs::strict_fp xs::warnings xs::sanitize)
set_target_properties(xs_image_oiio PROPERTIES OUTPUT_NAME xs_image_oiio PREFIX lib
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(xs_image_oiio PRIVATE -Wl,--no-undefined)
add_dependencies(xs_core xs_image_oiio)
