# xenoscope: the command-line tool. Parsing and printing only; one function per command.
file(GLOB XS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(xenoscope ${XS_CLI_SOURCES})
target_link_libraries(xenoscope PRIVATE $<TARGET_NAME_IF_EXISTS:xs_compare> xs::frame xs::formats xs::core xs::raster xs::scenes xs::shaders xs::bake xs::dxt_references CLI11::CLI11 nlohmann_json::nlohmann_json xs::build)
