# xs_shaders: the Halo 3 lighting and material math (SH, Cook-Torrance, area specular, environment maps, PRT,
# light-map decode, sky models, post) as pure functions of GLM types, plus pixel shaders for raster's contract.
# Depends on raster (and below) and core.
# Three folders, one library: math/ (the equations as pure functions: SH, BRDF, area specular, PRT, sky
# models, environment-map sampling, light-map decode, the layered material's sum and its 16-lane form material_lanes.h), pixel/ (raster::PixelShader
# implementations built on math/: layered material, albedo+normal G-buffer, sky background, HDR split) and
# post/ (image post-processing: bloom, exposure, tone curve); lanes/ (header-only: 16-lane float/int/mask types and
# the transcendentals on Google Highway, included per SIMD target by the files that dispatch). pixel/ and post/
# include math/ and lanes/; lanes/ includes math/transcendentals.h.
file(GLOB XS_SHADERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/math/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/pixel/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/post/*.cpp)
add_library(xs_shaders ${XS_SHADERS_SOURCES})
add_library(xs::shaders ALIAS xs_shaders)
target_include_directories(xs_shaders PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_shaders PUBLIC xs::raster xs::core glm::glm hwy::hwy xs::strict_fp PRIVATE xs::warnings xs::sanitize)
