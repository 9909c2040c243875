#include "engine/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace eros::engine {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxNodes = 4e6;  // 32 MB of heights: far beyond any useful ground

// A uniform double in [0, 1) from the generator's top 53 bits: defined by the standard
// for std::mt19937_64, unlike std::uniform_real_distribution, so every library gives the
// same ground.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

double Heightfield::height_at(double x_m, double y_m) const {
  const double fx = std::clamp((x_m - origin_x_m) / cell_m, 0.0, static_cast<double>(columns - 1));
  const double fy = std::clamp((y_m - origin_y_m) / cell_m, 0.0, static_cast<double>(rows - 1));
  const int c = std::min(static_cast<int>(fx), columns - 2);
  const int r = std::min(static_cast<int>(fy), rows - 2);
  const double u = fx - c, v = fy - r;
  auto h = [&](int column, int row) { return heights_m[static_cast<std::size_t>(row) * columns + column]; };
  if (u + v <= 1) return h(c, r) + u * (h(c + 1, r) - h(c, r)) + v * (h(c, r + 1) - h(c, r));
  return h(c + 1, r + 1) + (1 - u) * (h(c, r + 1) - h(c + 1, r + 1)) + (1 - v) * (h(c + 1, r) - h(c + 1, r + 1));
}

std::string validate(const TerrainSettings& s) {
  std::ostringstream why;
  if (!(std::isfinite(s.roughness_m) && s.roughness_m >= 0 && s.roughness_m <= 0.2))
    why << "terrain.roughness_m must be in [0, 0.2] m, got " << s.roughness_m;
  else if (!(std::isfinite(s.cell_m) && s.cell_m >= 0.01 && s.cell_m <= 1))
    why << "terrain.cell_m must be in [0.01, 1] m, got " << s.cell_m;
  else if (!(std::isfinite(s.slope_deg) && std::abs(s.slope_deg) <= 20))
    why << "terrain.slope_deg must be in [-20, 20], got " << s.slope_deg;
  else if (!(std::isfinite(s.length_m) && s.length_m >= 2 && s.length_m <= 200))
    why << "terrain.length_m must be in [2, 200] m, got " << s.length_m;
  else if (!(std::isfinite(s.width_m) && s.width_m >= 2 && s.width_m <= 200))
    why << "terrain.width_m must be in [2, 200] m, got " << s.width_m;
  else if ((s.length_m / s.cell_m + 1) * (s.width_m / s.cell_m + 1) > kMaxNodes)
    why << "terrain: " << s.length_m << " m x " << s.width_m << " m in cells of " << s.cell_m
        << " m is more than " << kMaxNodes << " heights; use larger cells or a smaller ground";
  return why.str();
}

bool is_flat(const TerrainSettings& s) { return s.roughness_m == 0 && s.slope_deg == 0; }

std::shared_ptr<const Heightfield> make_terrain(const TerrainSettings& s) {
  if (const std::string why = validate(s); !why.empty()) throw std::invalid_argument(why);
  if (is_flat(s)) return nullptr;
  auto field = std::make_shared<Heightfield>();
  field->cell_m = s.cell_m;
  field->columns = static_cast<int>(std::ceil(s.length_m / s.cell_m)) + 1;
  field->rows = static_cast<int>(std::ceil(s.width_m / s.cell_m)) + 1;
  field->origin_x_m = -1.0;
  field->origin_y_m = -0.5 * (field->rows - 1) * s.cell_m;
  field->heights_m.resize(static_cast<std::size_t>(field->columns) * field->rows);
  std::mt19937_64 rng(static_cast<std::uint64_t>(static_cast<std::uint32_t>(s.seed)));
  const double rise = std::tan(s.slope_deg * kPi / 180);
  for (int row = 0; row < field->rows; ++row) {
    for (int column = 0; column < field->columns; ++column) {
      const double x = field->origin_x_m + column * s.cell_m, y = field->origin_y_m + row * s.cell_m;
      const double bump = s.roughness_m * (2 * unit(rng) - 1);  // drawn for every node: the pad does not shift the rest
      const double blend = smoothstep((std::hypot(x, y) - kPadFlatRadius_m) / (kPadFullRadius_m - kPadFlatRadius_m));
      field->heights_m[static_cast<std::size_t>(row) * field->columns + column] =
          blend * bump + rise * std::max(0.0, x - kPadFlatRadius_m);
    }
  }
  const auto [low, high] = std::minmax_element(field->heights_m.begin(), field->heights_m.end());
  field->min_height_m = *low;
  field->max_height_m = *high;
  return field;
}

}  // namespace eros::engine
