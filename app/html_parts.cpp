#include "app/html_parts.h"

#include <cstdio>

namespace erp::app {

std::string fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string figure(const std::string& file, const std::string& caption, int width) {
  return "<figure><img src=\"" + file + "\" width=\"" + std::to_string(width) + "\" alt=\"" +
         caption + "\"><figcaption>" + caption + "</figcaption></figure>";
}

const char* const kPageStyle = R"(<style>
body { font-family: sans-serif; margin: 2em; max-width: 80em; color: #222; }
figure { display: inline-block; margin: 0.3em; text-align: center; vertical-align: top; }
figcaption { font-size: 0.85em; }
img { image-rendering: pixelated; border: 1px solid #ccc; }
table { border-collapse: collapse; margin: 1em 0; }
td, th { border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: right; }
th { background: #eee; }
.note { font-size: 0.9em; color: #555; }
</style>)";

}  // namespace erp::app
