# xs_frame: the Halo 3 frame (passes, targets, states) over raster/, shaders_cpp/ and the baked data.
# Depends on bake (and below) and core.
file(GLOB XS_FRAME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT XS_FRAME_SOURCES)
  return()  # no sources yet
endif()
add_library(xs_frame ${XS_FRAME_SOURCES})
add_library(xs::frame ALIAS xs_frame)
target_include_directories(xs_frame PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_frame PUBLIC xs::bake xs::scenes xs::shaders xs::raster xs::formats xs::core glm::glm
                               TBB::tbb xs::strict_fp PRIVATE nlohmann_json::nlohmann_json xs::warnings xs::sanitize)
