# xs_bake: offline precomputation — area-specular tables, prefiltered environment maps, SH light maps and
# probes, PRT transfer with Embree visibility. Deterministic for a seed. Depends on scenes (and below) and core.
file(GLOB XS_BAKE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/lightmap/*.cpp)
if(NOT XS_BAKE_SOURCES)
  return()  # no sources yet
endif()
add_library(xs_bake ${XS_BAKE_SOURCES})
add_library(xs::bake ALIAS xs_bake)
target_include_directories(xs_bake PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_bake PUBLIC xs::shaders xs::core glm::glm TBB::tbb xs::strict_fp
                              PRIVATE embree OpenEXR::OpenEXR nlohmann_json::nlohmann_json xs::warnings xs::sanitize)
if(TARGET xs_scenes)
  target_link_libraries(xs_bake PUBLIC xs::scenes)
endif()
