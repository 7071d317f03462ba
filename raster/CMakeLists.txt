# xs_raster: the tile-based pipeline (setup -> bins -> execute -> output merger into EDRAM -> resolve) and the
# texture unit. Depends on xenos_formats and core (docs/architecture.md), GLM for vector math, TBB for
# workers.
file(GLOB XS_RASTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(xs_raster ${XS_RASTER_SOURCES})
add_library(xs::raster ALIAS xs_raster)
target_include_directories(xs_raster PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_raster PUBLIC xs::formats xs::core glm::glm TBB::tbb xs::strict_fp
                                PRIVATE xs::warnings xs::sanitize)
