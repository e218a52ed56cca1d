#include "support/random_urdf.hpp"

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>

namespace pab::test {

namespace {

struct Generator {
  std::mt19937 rng;
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  int index(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }

  std::string vector3(double lo, double hi) {
    std::ostringstream out;
    out << std::setprecision(17) << uniform(lo, hi) << ' ' << uniform(lo, hi) << ' ' << uniform(lo, hi);
    return out.str();
  }
  std::string origin() {
    return "<origin xyz=\"" + vector3(-0.3, 0.3) + "\" rpy=\"" + vector3(-M_PI, M_PI) + "\"/>";
  }
  std::string axis() {
    Eigen::Vector3d a(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    std::ostringstream out;
    out << std::setprecision(17) << "<axis xyz=\"" << a.x() << ' ' << a.y() << ' ' << a.z() << "\"/>";
    return out.str();
  }
  // A solid box's inertia (so the triangle inequality holds), rotated at random.
  std::string inertial() {
    const double mass = uniform(0.1, 3.0);
    const double a = uniform(0.02, 0.4), b = uniform(0.02, 0.4), c = uniform(0.02, 0.4);
    const Eigen::Vector3d moments(mass * (b * b + c * c) / 12, mass * (a * a + c * c) / 12,
                                  mass * (a * a + b * b) / 12);
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1))
            .normalized()
            .toRotationMatrix();
    const Eigen::Matrix3d I = R * moments.asDiagonal() * R.transpose();
    std::ostringstream out;
    out << std::setprecision(17) << "<inertial>" << origin() << "<mass value=\"" << mass
        << "\"/><inertia ixx=\"" << I(0, 0) << "\" ixy=\"" << I(0, 1) << "\" ixz=\"" << I(0, 2)
        << "\" iyy=\"" << I(1, 1) << "\" iyz=\"" << I(1, 2) << "\" izz=\"" << I(2, 2)
        << "\"/></inertial>";
    return out.str();
  }
};

}  // namespace

std::string randomTreeUrdf(const RandomTreeOptions& options) {
  Generator g{std::mt19937(options.seed)};
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<robot name=\"random_tree_" << options.seed << "\">\n";
  out << "<link name=\"link0\">" << g.inertial() << "</link>\n";
  std::vector<std::string> links{"link0"};
  const int total = options.movableJoints + options.fixedJoints;
  int fixedLeft = options.fixedJoints;
  for (int k = 1; k <= total; ++k) {
    const std::string parent = links[static_cast<std::size_t>(g.index(static_cast<int>(links.size())))];
    const std::string child = "link" + std::to_string(k);
    // Spread the fixed joints over the tree: pick fixed with the remaining share.
    const bool fixed = fixedLeft > 0 && g.uniform(0, 1) < double(fixedLeft) / double(total - k + 1);
    std::string type = "fixed";
    if (fixed) {
      --fixedLeft;
    } else {
      const int kind = g.index(3);
      type = kind == 0 ? "revolute" : kind == 1 ? "continuous" : "prismatic";
    }
    const bool massive = !fixed || fixedLeft % 2 == 0;
    out << "<link name=\"" << child << "\">" << (massive ? g.inertial() : std::string()) << "</link>\n";
    out << "<joint name=\"joint" << k << "\" type=\"" << type << "\"><parent link=\"" << parent
        << "\"/><child link=\"" << child << "\"/>" << g.origin();
    if (type != "fixed") out << g.axis();
    if (type == "revolute") out << "<limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"10\"/>";
    if (type == "prismatic") out << "<limit lower=\"-0.5\" upper=\"0.5\" effort=\"10\" velocity=\"1\"/>";
    out << "</joint>\n";
    links.push_back(child);
  }
  out << "</robot>\n";
  return out.str();
}

}  // namespace pab::test
