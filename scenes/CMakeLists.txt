# xs_scenes: glTF 2.0 (tinygltf) and built-in scenes -> Scene. Depends on raster (and below) and core.
file(GLOB XS_SCENES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(xs_scenes ${XS_SCENES_SOURCES})
add_library(xs::scenes ALIAS xs_scenes)
target_include_directories(xs_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_scenes PUBLIC xs::shaders xs::core glm::glm xs::strict_fp
                                PRIVATE TinyGLTF::TinyGLTF xs::warnings xs::sanitize)
