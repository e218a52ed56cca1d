#pragma once
// Contacts of a box with a height-grid terrain (internal to lib/sim).
//
// The terrain's column tops are horizontal, so a box corner below the top of
// its column touches it with normal +z, depth top - z; the deepest corners
// are kept, as ODE's box-plane collider keeps them. On a terrain of height 0
// this gives ODE's box-plane contacts (tests/unit/sim/terrain_contact_test).
// Corners only meet tops: a box pushed sideways into a column's wall is not
// stopped by it, so the terrain suits steps much lower than the feet's boxes
// are long (a few centimetres for Mercury), not walls.

#include <ode/ode.h>

#include "terrain/height_grid.hpp"

namespace pab::sim {

// Writes up to max_contacts contact geoms for `box` (a dBox geom on a body)
// into `contacts` (stride bytes apart, as dCollide), deepest first; returns
// how many. g1 is the box, g2 is 0 (the static terrain). No allocation.
int collideBoxWithTerrain(dGeomID box, const terrain::HeightGrid& terrain, int max_contacts,
                          dContactGeom* contacts, int stride);

}  // namespace pab::sim
