# xs_golden: golden-image manifests (parse, render every case, verify against checksums and a display
# tolerance, update, JUnit XML) for `xenoscope golden` and the project's own frame goldens. Depends on
# compare (and below) and core.
file(GLOB XS_GOLDEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT XS_GOLDEN_SOURCES OR NOT TARGET xs_compare)
  return()
endif()
add_library(xs_golden ${XS_GOLDEN_SOURCES})
add_library(xs::golden ALIAS xs_golden)
target_include_directories(xs_golden PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_golden PUBLIC xs::compare xs::frame xs::scenes xs::raster xs::core xs::strict_fp
                                PRIVATE nlohmann_json::nlohmann_json xs::warnings xs::sanitize)
