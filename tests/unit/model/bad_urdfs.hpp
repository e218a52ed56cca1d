#pragma once
// Broken URDFs, one fault each, shared by the loader test and the `pab model`
// command test. `expected` is a phrase the one-line error must contain.

#include <string>
#include <vector>

namespace pab::model::testing {

struct BadUrdf {
  std::string name;
  std::string text;
  std::string expected;
};

inline std::string goodLink(const std::string& name) {
  return "<link name=\"" + name + "\"><inertial><mass value=\"1\"/>"
         "<inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>";
}

inline std::string joint(const std::string& name, const std::string& parent, const std::string& child,
                         const std::string& type = "continuous", const std::string& extra = "") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><axis xyz=\"0 0 1\"/>" + extra + "</joint>";
}

inline std::vector<BadUrdf> badUrdfs() {
  const std::string head = "<?xml version=\"1.0\"?>\n<robot name=\"bad\">\n";
  const std::string tail = "\n</robot>\n";
  return {
      {"malformed_xml", head + goodLink("base") + "<link name=\"a\">" + tail, "XML"},
      {"revolute_without_limits",
       head + goodLink("base") + goodLink("a") + joint("j", "base", "a", "revolute") + tail, "limit"},
      {"negative_mass",
       head + goodLink("base") +
           "<link name=\"a\"><inertial><mass value=\"-2\"/>"
           "<inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>" +
           joint("j", "base", "a") + tail,
       "link 'a' has mass -2"},
      {"inertia_not_positive_definite",
       head + goodLink("base") +
           "<link name=\"a\"><inertial><mass value=\"1\"/>"
           "<inertia ixx=\"0.1\" ixy=\"0.5\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>" +
           joint("j", "base", "a") + tail,
       "link 'a' inertia is not positive definite"},
      {"inertia_breaking_the_triangle_inequality",
       head + goodLink("base") +
           "<link name=\"a\"><inertial><mass value=\"1\"/>"
           "<inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.3\"/></inertial></link>" +
           joint("j", "base", "a") + tail,
       "link 'a' inertia is not a rigid body's: principal moments 0.1, 0.1, 0.3 kg m^2 break the triangle inequality"},
      {"joint_moving_no_mass",
       head + goodLink("base") + "<link name=\"a\"/>" + joint("j", "base", "a") + tail,
       "joint 'j' moves no mass"},
      {"mimic_joint",
       head + goodLink("base") + goodLink("a") + goodLink("b") + joint("j", "base", "a") +
           joint("k", "base", "b", "continuous", "<mimic joint=\"j\" multiplier=\"1\"/>") + tail,
       "joint 'k' mimics joint 'j': PAB does not support mimic joints"},
      {"world_fixed_to_the_robot",
       head + "<link name=\"world\"/>" + goodLink("base") + goodLink("a") + joint("fix", "world", "base", "fixed") +
           joint("j", "base", "a") + tail,
       "the root link 'world' is massless and not joined to the robot by a single floating joint (joint 'fix')"},
      {"negative_effort_limit",
       head + goodLink("base") + goodLink("a") +
           joint("j", "base", "a", "revolute", "<limit lower=\"-1\" upper=\"1\" effort=\"-5\" velocity=\"1\"/>") +
           tail,
       "joint 'j' has a negative effort limit (-5)"},
      {"negative_velocity_limit",
       head + goodLink("base") + goodLink("a") +
           joint("j", "base", "a", "revolute", "<limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"-2\"/>") +
           tail,
       "joint 'j' has a negative velocity limit (-2)"},
      {"two_roots", head + goodLink("base") + goodLink("other") + goodLink("a") + joint("j", "base", "a") + tail,
       "root"},
      {"joint_loop",
       head + goodLink("a") + goodLink("b") + goodLink("c") + joint("ab", "a", "b") + joint("bc", "b", "c") +
           joint("ca", "c", "a") + tail,
       "root"},
  };
}

}  // namespace pab::model::testing
