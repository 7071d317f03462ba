# Tests mirror the modules; each module's tests link only that module and what it depends on.
include(GoogleTest)

# xs_add_gtest(NAME SOURCES... LINK libs... [LABELS labels...])
function(xs_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} GTest::gtest GTest::gtest_main xs::build)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(xenos_formats)
add_subdirectory(core)
add_subdirectory(raster)
add_subdirectory(shaders_cpp)
add_subdirectory(scenes)
add_subdirectory(bake)
add_subdirectory(frame)
add_subdirectory(compare)
add_subdirectory(report)
add_subdirectory(golden)
add_subdirectory(cli)
add_subdirectory(fuzz)  # corpus replay of the fuzz harnesses
