// The report page's sources (report/web/), embedded at build time. Owns nothing but access to them.
//   report.html  the template: <!--XS_STYLE-->, <!--XS_SCRIPTS-->, <!--XS_DATA--> are replaced by report.cpp
//   report.css   the page's style
//   decoders.js  XsDecode: the Xenos channel decoders, pixel decode, reconstruction and display transforms,
//                tested bit for bit against xenos_formats / shaders_cpp (tests/report/)
//   report.js    the views
#pragma once

#include <string_view>

namespace xs::report {

std::string_view ReportHtmlTemplate();
std::string_view ReportCss();
std::string_view DecodersJs();
std::string_view ReportJs();

}  // namespace xs::report
