#include "reference/phantom.h"

#include <vector>

#include "reference/error.h"

namespace erp {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto end = s.find(sep, start);
    parts.push_back(s.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return parts;
}

int parse_int(const std::string& text, const std::string& what, int lo, int hi) {
  std::size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || value < lo || value > hi) {
    throw InputError("phantom " + what + " '" + text + "' is not a whole number in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return value;
}

// Fills the floor, left wall and rear wall (uint8 codes; everything else stays empty);
// `solid(u, v)` decides per in-plane coordinate.
template <typename Solid>
void fill_planes(Volume& v, int thickness, Solid solid) {
  const int n = v.dims[0];
  const auto wall = static_cast<std::uint8_t>(kPhantomWallValue);
  const auto floor = static_cast<std::uint8_t>(kPhantomFloorValue);
  std::uint8_t* data = v.bytes.data();
  for (int z = n - thickness; z < n; ++z) {  // rear wall
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        if (solid(x, y)) data[v.index(x, y, z)] = wall;
      }
    }
  }
  for (int z = 0; z < n; ++z) {  // left wall
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < thickness; ++x) {
        if (solid(y, z)) data[v.index(x, y, z)] = wall;
      }
    }
  }
  for (int z = 0; z < n; ++z) {  // the floor, over both walls
    for (int y = n - thickness; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        if (solid(x, z)) data[v.index(x, y, z)] = floor;
      }
    }
  }
}

}  // namespace

Volume make_phantom(const std::string& spec) {
  const auto parts = split(spec, ':');
  const std::string& name = parts[0];
  if (name != "checker" && name != "grid") {
    throw InputError("unknown phantom '" + name +
                     "' (expected checker[:N[:CUBE]] or grid[:N[:PITCH]])");
  }
  if (parts.size() > 3) throw InputError("phantom '" + spec + "' has too many fields");
  const int n = parts.size() > 1 ? parse_int(parts[1], "size", 8, 1024) : 256;
  Volume v;
  v.dims = {n, n, n};
  v.natural_range = {0, 255};
  v.allocate(VoxelType::kUint8);
  if (name == "checker") {
    const int cube = parts.size() > 2 ? parse_int(parts[2], "cube size", 1, n / 2) : 5;
    fill_planes(v, cube, [cube](int u, int w) { return ((u / cube) + (w / cube)) % 2 == 0; });
  } else {
    const int pitch = parts.size() > 2 ? parse_int(parts[2], "line pitch", 2, n / 2) : 3;
    fill_planes(v, 2, [pitch](int u, int w) { return u % pitch == 0 || w % pitch == 0; });
  }
  return v;
}

PaperView paper_view(int n) { return paper_view({n, n, n}); }

PaperView paper_view(const std::array<int, 3>& d) {
  const Vec3 c{0.5 * d[0], 0.5 * d[1], 0.5 * d[2]};
  return {{c.x, c.y, -0.25 * d[2]}, c, {0, -1, 0}, 127.0};
}

}  // namespace erp
