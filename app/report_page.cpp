#include "app/report_page.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "app/html_parts.h"

namespace erp::app {

std::string report_page(const nlohmann::json& r) {
  std::ostringstream h;
  const int n = r["volume_size"];
  const int shown = std::max(192, std::min(320, 2 * n));
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>erp report: ER-Perspective "
       "against a ground truth</title>"
    << kPageStyle << "</head><body>\n";
  h << "<h1>ER-Perspective against a ground truth</h1>\n<p>Checker phantoms of " << n
    << "^3 voxels, "
    << "images " << 2 * n << " x " << 2 * n
    << " with the image plane on the front face at 2 pixels per voxel (the paper's setting). "
       "The reference is erp's image-order ray caster: K x K rays per pixel, sampled where each "
       "ray crosses each slice plane, box-filtered per pixel, with K chosen for 2 rays per voxel "
       "on every slice. Built in "
    << fixed(r.value("seconds", 0.0), 1) << " s with " << r["threads"].get<int>()
    << " threads.</p>\n";

  h << "<h2>Figures 6 and 7: undersampling, ER-Perspective, oversampling, reference</h2>\n";
  for (const auto& s : r["scenes"]) {
    h << "<h3>" << s["title"].get<std::string>() << "</h3>\n<div>";
    for (const char* m : {"under", "er", "over", "reference"}) {
      std::string caption =
          std::string(m) + ": " + std::to_string(s["samples"][m].get<long long>()) + " samples";
      if (std::string(m) == "reference") {
        caption += ", " + std::to_string(s["rays_per_pixel"].get<int>()) + "^2 rays per pixel";
      } else {
        caption += ", " + fixed(s["vs_reference"][m]["psnr_db"], 1) + " dB vs reference";
      }
      h << figure(s["images"][m], caption, shown);
    }
    h << "</div>\n";
  }

  h << "<h2>Distance to the reference</h2>\n<table><tr><th>scene</th><th>method</th>"
       "<th>PSNR dB</th><th>largest channel diff /255</th><th>largest grey diff /256</th>"
       "<th>mean grey diff /256</th></tr>\n";
  for (const auto& s : r["scenes"]) {
    for (const char* m : {"under", "er", "over"}) {
      const auto& d = s["vs_reference"][m];
      h << "<tr><td>" << s["id"].get<std::string>() << "</td><td>" << m << "</td><td>"
        << fixed(d["psnr_db"], 2) << "</td><td>" << d["max_abs"].get<int>() << "</td><td>"
        << fixed(d["max_grey"], 1) << "</td><td>" << fixed(d["mean_grey"], 2) << "</td></tr>\n";
    }
  }
  h << "</table>\n";

  h << "<h2>The filter between the baseplane and the image</h2>\n<p>PSNR dB against the "
       "reference of each method through each warp filter (footprint: a tent widened to the "
       "pixel's footprint on the baseplane, the default; bilinear: a tent of one baseplane ray; "
       "gaussian: sigma half the footprint).</p>\n<table><tr><th>scene</th><th>method</th>"
       "<th>footprint</th><th>bilinear</th><th>gaussian</th></tr>\n";
  for (const auto& s : r["scenes"]) {
    for (const char* m : {"under", "er", "over"}) {
      h << "<tr><td>" << s["id"].get<std::string>() << "</td><td>" << m << "</td>";
      for (const char* f : {"footprint", "bilinear", "gaussian"}) {
        h << "<td>" << fixed(s["warp_filters"][f][m]["psnr_db"], 2) << "</td>";
      }
      h << "</tr>\n";
    }
  }
  h << "</table>\n";

  h << "<h2>Figure 8: difference images</h2>\n<p class=\"note\">Grey-level differences "
       "(BT.601 grey of the 8-bit images), each scaled so that its largest difference shows "
       "white; the caption gives the actual range.</p>\n";
  for (const auto& s : r["scenes"]) {
    h << "<h3>" << s["title"].get<std::string>() << "</h3>\n<div>";
    for (const auto& [name, d] : s["differences"].items()) {
      const std::string caption = name + ": 0 to " + fixed(d["max_grey"], 1) + "/256 (x" +
                                  fixed(d["gain"], 1) + "), mean " + fixed(d["mean_grey"], 2);
      h << figure(d["file"], caption, shown);
    }
    h << "</div>\n";
  }

  const auto& claim = r["claim"];
  h << "<h2>The paper's \"at most 5/256\"</h2>\n<p>ER against oversampling on "
    << claim["scene"].get<std::string>()
    << " (the paper's Figure 7 scene), by image size:</p>\n<table><tr><th>image</th>"
       "<th>pixels per voxel</th><th>largest grey diff /256</th><th>at pixel</th>"
       "<th>mean grey diff /256</th><th>PSNR dB</th></tr>\n";
  for (const auto& row : claim["rows"]) {
    h << "<tr><td>" << row["image_size"].get<int>() << "</td><td>"
      << fixed(row["pixels_per_voxel"], 3) << "</td><td>" << fixed(row["max_grey"], 1)
      << "</td><td>" << row["max_grey_at"][0].get<int>() << ", " << row["max_grey_at"][1].get<int>()
      << "</td><td>" << fixed(row["mean_grey"], 2) << "</td><td>" << fixed(row["psnr_db"], 1)
      << "</td></tr>\n";
  }
  h << "</table>\n" << figure(r["plots"]["claim"], "ER vs oversampling by image size", 520) << "\n";

  h << "<h2>Figure 9: work against eye distance</h2>\n<p>In-volume samples per frame from each "
       "method's plan, beside the paper's equations 10 (oversampling), 11 (undersampling), 13 and "
       "14 (ER's upper and lower bounds, 4N^3 and N^3); and samples per slice with the eye N/4 in "
       "front.</p>\n"
    << figure(r["plots"]["work"], "samples per frame against eye distance", 520)
    << figure(r["plots"]["per_slice"], "samples per slice, eye N/4 in front", 520) << "\n";
  h << "<table><tr><th>eye distance</th><th>under</th><th>eq. 11</th><th>ER</th>"
       "<th>eq. 14 .. 13</th><th>over</th><th>eq. 10</th></tr>\n";
  for (const auto& row : r["work"]["rows"]) {
    auto count = [](const nlohmann::json& v) {
      return v.is_null() ? std::string("past the window limit")
                         : std::to_string(v.get<long long>());
    };
    h << "<tr><td>" << fixed(row["e"], 2) << "</td><td>" << count(row["under"]) << "</td><td>"
      << fixed(row["eq11"], 0) << "</td><td>" << count(row["er"]) << "</td><td>"
      << fixed(row["eq14"], 0) << " .. " << fixed(row["eq13"], 0) << "</td><td>"
      << count(row["over"]) << "</td><td>" << fixed(row["eq10"], 0) << "</td></tr>\n";
  }
  h << "</table>\n";

  const auto& merges = r["cascaded_merges"];
  h << "<h2>The effective filter of two cascaded Bartlett merges</h2>\n<p>A unit impulse on one "
       "ray of region 2, merged down to the baseplane twice, read at the baseplane ray it is "
       "centred under (checker:64, paper view): the weight each region-2 ray gets, summed over "
       "y, against the paper's one 9-tap tent (its equation 6). The fixed-point resampler's "
       "words are read over 2^"
    << merges["accum_bits"].get<int>() << "; its largest difference from float over the 9 x 9 "
    << "footprint is " << merges["largest_fixed_minus_float"].get<double>()
    << ".</p>\n<table><tr><th>offset</th>";
  for (int d = -4; d <= 4; ++d) h << "<th>" << d << "</th>";
  h << "</tr>\n";
  for (const auto& [key, label] : {std::pair<const char*, const char*>{"paper_along_x", "paper"},
                                   {"float_along_x", "float"},
                                   {"fixed_along_x", "fixed point"}}) {
    h << "<tr><td>" << label << " (x16)</td>";
    for (const auto& v : merges[key]) h << "<td>" << fixed(16 * v.get<double>(), 4) << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";

  const auto& p = r["precision"];
  h << "<h2>Fixed point against float</h2>\n<p>The golden model's widths against the float "
       "reference on "
    << p["source"].get<std::string>() << " (<code>erp precision</code>, budget "
    << fixed(p["budget"]["psnr_db"], 0) << " dB and " << p["budget"]["max_abs"].get<int>()
    << "/255): with the default widths " << fixed(p["defaults"]["psnr_db"], 2) << " dB, max "
    << p["defaults"]["max_abs"].get<int>() << "/255; with every format at its narrowest found "
    << "together " << fixed(p["joint"]["psnr_db"], 2) << " dB, max "
    << p["joint"]["max_abs"].get<int>() << "/255.</p>\n"
    << figure(p["plot"], "each width swept alone, the others at their defaults", 640)
    << "\n<table><tr><th>format</th><th>default bits</th><th>narrowest alone</th>"
       "<th>narrowest together</th></tr>\n";
  for (const auto& [name, bits] : p["defaults"]["formats"].items()) {
    h << "<tr><td>" << name << "</td><td>" << bits.get<int>() << "</td><td>"
      << p["narrowest_alone"][name].get<int>() << "</td><td>"
      << p["joint"]["formats"][name].get<int>() << "</td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  return h.str();
}

}  // namespace erp::app
