# xs_bake: offline precomputation — area-specular tables, prefiltered environment maps, SH light maps and
# probes, PRT transfer with Embree visibility. Deterministic for a seed. Depends on scenes (and below) and core.
file(GLOB XS_BAKE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/dxt/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/lightmap/*.cpp)
list(REMOVE_ITEM XS_BAKE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/area_specular_tables.cpp)

# The area-specular integrator, one object file shared by the library and the build-time host tool that
# integrates the frame's tables (bake/area_specular_frame_tables.h), so both run the same code.
add_library(xs_area_specular_integrator OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/area_specular_tables.cpp)
target_include_directories(xs_area_specular_integrator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_area_specular_integrator PUBLIC xs::shaders xs::core glm::glm TBB::tbb xs::strict_fp
                                                  PRIVATE xs::warnings xs::sanitize)
add_executable(xs_area_specular_table_gen ${CMAKE_CURRENT_SOURCE_DIR}/tools/area_specular_table_gen.cpp
                                          $<TARGET_OBJECTS:xs_area_specular_integrator>)
target_link_libraries(xs_area_specular_table_gen PRIVATE xs_area_specular_integrator xs::warnings xs::sanitize)
set_target_properties(xs_area_specular_table_gen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(XS_AREA_TABLES_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/area_specular_frame_tables.inc)
add_custom_command(OUTPUT ${XS_AREA_TABLES_INC}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND xs_area_specular_table_gen ${XS_AREA_TABLES_INC}
  DEPENDS xs_area_specular_table_gen
  COMMENT "Integrating the frame's area-specular tables (bake/area_specular_frame_tables.h)" VERBATIM)

add_library(xs_bake ${XS_BAKE_SOURCES} $<TARGET_OBJECTS:xs_area_specular_integrator> ${XS_AREA_TABLES_INC})
target_include_directories(xs_bake PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_library(xs::bake ALIAS xs_bake)
target_include_directories(xs_bake PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_bake PUBLIC xs::scenes xs::core glm::glm TBB::tbb xs::strict_fp
                              PRIVATE embree OpenEXR::OpenEXR nlohmann_json::nlohmann_json xs::warnings xs::sanitize)

# The BC3 encoder's references (libsquish, stb_dxt) for tests and the benchmark only.
add_library(xs_dxt_references STATIC ${CMAKE_CURRENT_SOURCE_DIR}/dxt/references/reference_encoders.cpp)
add_library(xs::dxt_references ALIAS xs_dxt_references)
target_include_directories(xs_dxt_references PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${XS_STB_INCLUDE_DIR} ${XS_SQUISH_INCLUDE_DIR})
target_link_libraries(xs_dxt_references PUBLIC xs::formats PRIVATE ${XS_SQUISH_LIBRARY} xs::strict_fp)
