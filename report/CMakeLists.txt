# xs_report: a compare folder -> one self-contained report.html (data, decoders, views). Depends on compare
# (and below) and core. The page's sources live in web/ as ordinary files; they are embedded into the library
# at configure time (a change to any of them re-runs CMake's configure step on the next build).
if(NOT TARGET xs_compare)
  return()
endif()
set(XS_REPORT_WEB_FILES report.html report.css decoders.js report.js)
set(XS_REPORT_ASSETS "")
foreach(file IN LISTS XS_REPORT_WEB_FILES)
  set(path ${CMAKE_CURRENT_SOURCE_DIR}/web/${file})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  file(READ ${path} hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," hex "${hex}")
  string(REGEX REPLACE "[.]" "_" symbol "${file}")
  string(APPEND XS_REPORT_ASSETS
         "constexpr char k_${symbol}[] = {${hex}};\nstd::string_view Asset_${symbol}() { return {k_${symbol}, sizeof k_${symbol}}; }\n")
endforeach()
configure_file(web_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp @ONLY)

add_library(xs_report report.cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_library(xs::report ALIAS xs_report)
target_include_directories(xs_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(xs_report PUBLIC xs::compare xs::core
                                PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB xs::warnings xs::sanitize)
