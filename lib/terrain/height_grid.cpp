#include "terrain/height_grid.hpp"

#include <algorithm>
#include <cmath>

namespace pab::terrain {

double HeightGrid::heightAt(double x, double y) const {
  if (empty()) return 0.0;
  const double fx = std::floor((x - x0) / resolution), fy = std::floor((y - y0) / resolution);
  if (fx < 0.0 || fy < 0.0 || fx >= nx || fy >= ny) return 0.0;
  return top[static_cast<std::size_t>(fy) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(fx)];
}

double HeightGrid::maxHeight() const { return top.empty() ? 0.0 : *std::max_element(top.begin(), top.end()); }

}  // namespace pab::terrain
