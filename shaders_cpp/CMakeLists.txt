# xs_shaders: the Halo 3 lighting and material math (SH, Cook-Torrance, area specular, environment maps, PRT,
# light-map decode, sky models, post) as pure functions of GLM types, plus pixel shaders for raster's contract.
# Depends on raster (and below) and core (docs/architecture.md).
file(GLOB XS_SHADERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT XS_SHADERS_SOURCES)
  return()  # no sources yet
endif()
add_library(xs_shaders ${XS_SHADERS_SOURCES})
add_library(xs::shaders ALIAS xs_shaders)
target_include_directories(xs_shaders PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_shaders PUBLIC xs::raster xs::core glm::glm xs::strict_fp PRIVATE xs::warnings xs::sanitize)
