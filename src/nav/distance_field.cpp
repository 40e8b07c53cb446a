#include "nav/distance_field.hpp"

#include <cmath>
#include <limits>

namespace mba::nav {

namespace {

constexpr double kInfinity = 1e20;

// One-dimensional squared distance transform of f: the lower envelope of
// the parabolas (x - q)^2 + f(q), written into d. v and z are scratch space.
void transform_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<std::size_t>& v,
                  std::vector<double>& z) {
  const std::size_t n = f.size();
  const auto intersection = [&](std::size_t q, std::size_t p) {
    const double dq = static_cast<double>(q);
    const double dp = static_cast<double>(p);
    return ((f[q] + dq * dq) - (f[p] + dp * dp)) / (2.0 * (dq - dp));
  };
  std::size_t k = 0;
  v[0] = 0;
  z[0] = -kInfinity;
  z[1] = kInfinity;
  for (std::size_t q = 1; q < n; ++q) {
    double s = intersection(q, v[k]);
    while (s <= z[k]) {  // z[0] is -infinity: the loop stops at k = 0
      --k;
      s = intersection(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInfinity;
  }
  k = 0;
  for (std::size_t q = 0; q < n; ++q) {
    while (z[k + 1] < static_cast<double>(q)) ++k;
    const double offset = static_cast<double>(q) - static_cast<double>(v[k]);
    d[q] = offset * offset + f[v[k]];
  }
}

}  // namespace

DistanceField::DistanceField(const OccupancyGrid& grid, bool unknown_is_obstacle)
    : width_(grid.width()),
      height_(grid.height()),
      frame_(1, 1, grid.resolution(), grid.origin()),
      distances_(grid.size()) {
  const std::size_t w = static_cast<std::size_t>(width_);
  const std::size_t h = static_cast<std::size_t>(height_);
  std::vector<double> squared(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const std::int8_t value = grid.data()[i];
    const bool obstacle = OccupancyGrid::is_occupied_value(value) || (unknown_is_obstacle && value < 0);
    squared[i] = obstacle ? 0.0 : kInfinity;
  }
  const std::size_t longest = std::max(w, h);
  std::vector<double> f(longest);
  std::vector<double> d(longest);
  std::vector<std::size_t> v(longest);
  std::vector<double> z(longest + 1);
  f.resize(h);
  d.resize(h);
  for (std::size_t x = 0; x < w; ++x) {  // columns
    for (std::size_t y = 0; y < h; ++y) f[y] = squared[y * w + x];
    transform_1d(f, d, v, z);
    for (std::size_t y = 0; y < h; ++y) squared[y * w + x] = d[y];
  }
  f.resize(w);
  d.resize(w);
  for (std::size_t y = 0; y < h; ++y) {  // rows
    for (std::size_t x = 0; x < w; ++x) f[x] = squared[y * w + x];
    transform_1d(f, d, v, z);
    for (std::size_t x = 0; x < w; ++x) {
      distances_[y * w + x] = static_cast<float>(std::sqrt(d[x]) * grid.resolution());
    }
  }
}

double DistanceField::at_world(Vec2 p) const {
  const Vec2 g = frame_.to_grid(p);
  if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < width_ && g.y < height_)) return 0.0;  // NaN too
  return at({static_cast<int>(g.x), static_cast<int>(g.y)});
}

}  // namespace mba::nav
