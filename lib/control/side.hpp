#pragma once
// Left and right, as indices into per-leg arrays.

#include <cstdint>

namespace pab::control {

enum class Side : std::uint8_t { Right = 0, Left = 1 };
constexpr Side opposite(Side s) { return s == Side::Right ? Side::Left : Side::Right; }
constexpr int index(Side s) { return static_cast<int>(s); }
constexpr Side kSides[2] = {Side::Right, Side::Left};

}  // namespace pab::control
