file(GLOB XS_SHADERS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(XS_SHADERS_TESTS AND TARGET xs_shaders)
  xs_add_gtest(xs_shaders_tests SOURCES ${XS_SHADERS_TESTS} LINK xs::shaders OpenEXR::OpenEXR)  # OpenEXR: ImfEnvmap as the oracle
  target_include_directories(xs_shaders_tests PRIVATE ${PROJECT_SOURCE_DIR})
endif()
