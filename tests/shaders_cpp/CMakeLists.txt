# The tests mirror shaders_cpp/'s folders (math/, pixel/, post/, lanes/).
file(GLOB XS_SHADERS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/math/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/pixel/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/post/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/lanes/*_test.cpp)
xs_add_gtest(xs_shaders_tests SOURCES ${XS_SHADERS_TESTS} LINK xs::shaders OpenEXR::OpenEXR)  # OpenEXR: ImfEnvmap as the oracle
target_include_directories(xs_shaders_tests PRIVATE ${PROJECT_SOURCE_DIR})
