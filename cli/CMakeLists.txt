# xenoscope: the command-line tool. Parsing and printing only; one function per command. Depends on compare (and
# below) and core.
file(GLOB XS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(xenoscope ${XS_CLI_SOURCES})
target_link_libraries(xenoscope PRIVATE xs::compare xs::report xs::golden xs::core xs::dxt_references CLI11::CLI11 nlohmann_json::nlohmann_json xs::build)
