# xs_compare: one scene under several HDR schemes -> images, error and banding metrics, the report.
# Depends on frame (and below) and core.
file(GLOB XS_COMPARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(xs_compare ${XS_COMPARE_SOURCES})
add_library(xs::compare ALIAS xs_compare)
target_include_directories(xs_compare PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_compare PUBLIC xs::frame xs::core glm::glm xs::strict_fp
                                 PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB xs::warnings xs::sanitize)
