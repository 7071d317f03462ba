# xs_bake: offline precomputation — area-specular tables, prefiltered environment maps, SH light maps and
# probes, PRT transfer with Embree visibility. Deterministic for a seed. Depends on scenes (and below) and core.
file(GLOB XS_BAKE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/dxt/*.cpp)
if(NOT XS_BAKE_SOURCES)
  return()  # no sources yet
endif()
add_library(xs_bake ${XS_BAKE_SOURCES})
add_library(xs::bake ALIAS xs_bake)
target_include_directories(xs_bake PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_bake PUBLIC xs::shaders xs::core glm::glm TBB::tbb xs::strict_fp
                              PRIVATE embree xs::warnings xs::sanitize)
if(TARGET xs_scenes)
  target_link_libraries(xs_bake PUBLIC xs::scenes)
endif()

# The BC3 encoder's references (libsquish, stb_dxt) for tests and the benchmark only.
add_library(xs_dxt_references STATIC ${CMAKE_CURRENT_SOURCE_DIR}/dxt/references/reference_encoders.cpp)
add_library(xs::dxt_references ALIAS xs_dxt_references)
target_include_directories(xs_dxt_references PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${XS_STB_INCLUDE_DIR} ${XS_SQUISH_INCLUDE_DIR})
target_link_libraries(xs_dxt_references PUBLIC xs::formats PRIVATE ${XS_SQUISH_LIBRARY} xs::strict_fp)
