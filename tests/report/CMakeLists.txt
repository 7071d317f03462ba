# The report: base64 / deflate / shuffle and the folder errors (plain gtest), the JavaScript decoders against
# xenos_formats in headless Chromium, and the page's own self-test on a small compare run in headless Chromium
# (screenshots kept under ${CMAKE_BINARY_DIR}/report-artifacts).
file(GLOB XS_REPORT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(XS_REPORT_TESTS AND TARGET xs_report)
  find_program(XS_CHROMIUM NAMES chromium chromium-browser)
  xs_add_gtest(xs_report_tests SOURCES ${XS_REPORT_TESTS} LINK xs::report ZLIB::ZLIB nlohmann_json::nlohmann_json)
  target_include_directories(xs_report_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(xs_report_tests PRIVATE XS_CHROMIUM="${XS_CHROMIUM}"
                                                    XS_REPORT_ARTIFACTS="${CMAKE_BINARY_DIR}/report-artifacts")
endif()
