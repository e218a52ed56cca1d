#pragma once
// What the controller may know of the ground (perception): the terrain height
// at a world x-y. WalkingController without one is blind, as the paper's
// robot: it plans each landing at the stance foot's height and the contact
// switch ends the swing wherever the ground is. With one, the landing height
// is the stance foot's plus the map's step from there to the landing point.

namespace pab::control {

class GroundMap {
 public:
  virtual ~GroundMap() = default;
  // [m] terrain height at world (x, y); called in the control tick, so it
  // must not allocate.
  virtual double heightAt(double x, double y) const = 0;
};

}  // namespace pab::control
