#pragma once
// Pieces the HTML pages (erp report, erp estimate --html) share: a number's text, a figure,
// the style sheet.

#include <string>

namespace erp::app {

std::string fixed(double v, int digits);
std::string figure(const std::string& file, const std::string& caption, int width);
extern const char* const kPageStyle;

}  // namespace erp::app
