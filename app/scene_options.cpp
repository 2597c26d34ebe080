#include "app/scene_options.h"

#include <cmath>
#include <iostream>
#include <sstream>
#include <vector>

#include "reference/error.h"

namespace erp::app {
namespace {

std::vector<double> parse_numbers(const std::string& text, std::size_t count,
                                  const std::string& option, char sep = ',') {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, sep)) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v)) {
      throw InputError(option + " '" + text + "': '" + item + "' is not a number");
    }
    values.push_back(v);
  }
  if (values.size() != count || (!text.empty() && text.back() == sep)) {
    throw InputError(option + " '" + text + "' needs " + std::to_string(count) +
                     " numbers separated by '" + std::string(1, sep) + "'");
  }
  return values;
}

}  // namespace

Vec3 parse_vec3(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, 3, option);
  return {v[0], v[1], v[2]};
}

void SceneOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--volume", volume, "Volume file: .nrrd/.nhdr, .nii/.nii.gz, or raw with --dims");
  cmd.add_option("--phantom", phantom, "Built-in phantom: checker[:N[:CUBE]] or grid[:N[:PITCH]]");
  cmd.add_option("--dims", dims, "Raw volume dimensions X,Y,Z");
  cmd.add_option("--type", type, "Raw voxel type: uint8, uint16 or int16")->capture_default_str();
  cmd.add_option("--endian", endian, "Raw byte order: little or big")->capture_default_str();
  cmd.add_option("--spacing", spacing, "Raw voxel spacing X,Y,Z (physical units)");
  cmd.add_option("--window", window, "Stored values LO,HI mapped to intensity 0..1");
  cmd.add_option("--crop", crop,
                 "Render only the sub-volume X,Y,Z,NX,NY,NZ (first voxel, then size); the "
                 "default view then frames the crop");
  cmd.add_option("--eye", eye, "Eye position X,Y,Z (physical units)");
  cmd.add_option("--look-at", look_at, "Look-at point X,Y,Z");
  cmd.add_option(
      "--up", up,
      "Up vector X,Y,Z (default: the patient's superior; 0,-1,0 with --eye, for a phantom or "
      "for a file without orientation)");
  cmd.add_option("--view", view,
                 "Side to look from: anterior, posterior, left, right, superior or inferior (by "
                 "the file's orientation; a phantom's -z face is anterior, -y superior)");
  cmd.add_option("--fov", fov, "Vertical field of view in degrees, (0, 180)");
  cmd.add_option("--size", size, "Image size WxH")->capture_default_str();
  cmd.add_option("--tf", tf, "Transfer function: checker, ct, mri or a JSON file");
}

SceneRequest SceneOptions::request() const {
  SceneRequest r;
  r.volume_path = volume;
  r.phantom = phantom;
  const bool raw_options =
      !dims.empty() || type != "uint8" || endian != "little" || !spacing.empty();
  if (!dims.empty()) {
    const auto d = parse_numbers(dims, 3, "--dims");
    std::array<long long, 3> whole{};
    for (int a = 0; a < 3; ++a) {
      if (d[a] != std::floor(d[a]) || std::fabs(d[a]) > 1e12) {
        throw InputError("--dims '" + dims + "' needs whole numbers");
      }
      whole[a] = static_cast<long long>(d[a]);
    }
    r.raw.dims = whole;
  } else if (raw_options) {
    throw InputError("--type, --endian and --spacing describe a raw volume; give --dims too");
  }
  r.raw.type = parse_voxel_type(type);
  if (endian != "little" && endian != "big") {
    throw InputError("--endian '" + endian + "' must be little or big");
  }
  r.raw.endian = endian == "big" ? Endian::kBig : Endian::kLittle;
  if (!spacing.empty()) {
    const Vec3 s = parse_vec3(spacing, "--spacing");
    r.raw.spacing = {s.x, s.y, s.z};
  }
  if (!window.empty()) {
    const auto w = parse_numbers(window, 2, "--window");
    r.window = Window{w[0], w[1]};
  }
  if (!crop.empty()) {
    const auto c = parse_numbers(crop, 6, "--crop");
    std::array<int, 6> whole{};
    for (int i = 0; i < 6; ++i) {
      if (c[i] != std::floor(c[i]) || std::fabs(c[i]) > 1e6) {
        throw InputError("--crop '" + crop + "' needs six whole numbers X,Y,Z,NX,NY,NZ");
      }
      whole[i] = static_cast<int>(c[i]);
    }
    r.crop = whole;
  }
  if (!eye.empty()) r.eye = parse_vec3(eye, "--eye");
  if (!look_at.empty()) r.look_at = parse_vec3(look_at, "--look-at");
  if (!up.empty()) r.up = parse_vec3(up, "--up");
  if (!view.empty()) r.side = parse_side(view);
  if (!fov.empty()) r.fov_deg = parse_numbers(fov, 1, "--fov")[0];
  const auto wh = parse_numbers(size, 2, "--size", 'x');
  for (double v : wh) {
    if (v != std::floor(v) || v < 1 || v > 16384) {
      throw InputError("--size '" + size + "' needs whole numbers in [1, 16384]");
    }
  }
  r.width = static_cast<int>(wh[0]);
  r.height = static_cast<int>(wh[1]);
  r.tf = tf;
  return r;
}

Scene SceneOptions::load() const {
  Scene scene = load_scene(request());
  if (!scene.view_note.empty()) std::cerr << "erp: note: " << scene.view_note << "\n";
  return scene;
}

}  // namespace erp::app
