# xs_frame: the Halo 3 frame (passes, targets, states) over raster/, shaders_cpp/ and the baked data.
# Links every module it includes directly (bake, scenes, shaders, raster, formats, core), not only the top one,
# so that a header it uses never arrives by accident through another module's link line.
file(GLOB XS_FRAME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(xs_frame ${XS_FRAME_SOURCES})
add_library(xs::frame ALIAS xs_frame)
target_include_directories(xs_frame PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_frame PUBLIC xs::bake xs::scenes xs::shaders xs::raster xs::formats xs::core glm::glm
                               TBB::tbb xs::strict_fp PRIVATE nlohmann_json::nlohmann_json xs::warnings xs::sanitize)
