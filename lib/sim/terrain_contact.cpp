#include "sim/terrain_contact.hpp"

#include <algorithm>
#include <array>

namespace pab::sim {

int collideBoxWithTerrain(dGeomID box, const terrain::HeightGrid& terrain, int max_contacts,
                          dContactGeom* contacts, int stride) {
  const dReal* p = dGeomGetPosition(box);
  const dReal* R = dGeomGetRotation(box);  // 3 x 4, row major
  dVector3 lengths;
  dGeomBoxGetLengths(box, lengths);

  struct Corner {
    double x, y, z, depth;
  };
  std::array<Corner, 8> below{};
  int count = 0;
  for (int k = 0; k < 8; ++k) {
    const double a = (k & 1 ? 0.5 : -0.5) * lengths[0];
    const double b = (k & 2 ? 0.5 : -0.5) * lengths[1];
    const double c = (k & 4 ? 0.5 : -0.5) * lengths[2];
    const double x = p[0] + R[0] * a + R[1] * b + R[2] * c;
    const double y = p[1] + R[4] * a + R[5] * b + R[6] * c;
    const double z = p[2] + R[8] * a + R[9] * b + R[10] * c;
    const double depth = terrain.heightAt(x, y) - z;
    if (depth <= 0.0) continue;
    int at = count++;  // insertion, deepest first
    for (; at > 0 && below[static_cast<std::size_t>(at - 1)].depth < depth; --at)
      below[static_cast<std::size_t>(at)] = below[static_cast<std::size_t>(at - 1)];
    below[static_cast<std::size_t>(at)] = {x, y, z, depth};
  }
  const int n = std::min(count, max_contacts);
  for (int i = 0; i < n; ++i) {
    auto* out = reinterpret_cast<dContactGeom*>(reinterpret_cast<char*>(contacts) + i * stride);
    const Corner& corner = below[static_cast<std::size_t>(i)];
    out->pos[0] = corner.x;
    out->pos[1] = corner.y;
    out->pos[2] = corner.z;
    out->normal[0] = 0.0;
    out->normal[1] = 0.0;
    out->normal[2] = 1.0;
    out->depth = corner.depth;
    out->g1 = box;
    out->g2 = nullptr;
    out->side1 = -1;
    out->side2 = -1;
  }
  return n;
}

}  // namespace pab::sim
