#include "model/model.hpp"

#include <stdexcept>

namespace pab::model {

const char* toString(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
  }
  return "unknown";
}

namespace {

template <class Items>
std::optional<int> findByName(const Items& items, std::string_view name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

int required(std::optional<int> index, const char* what, std::string_view name,
             const std::string& model) {
  if (!index) {
    throw std::out_of_range("model '" + model + "' has no " + what + " named '" +
                            std::string(name) + "'");
  }
  return *index;
}

}  // namespace

std::optional<int> Model::findJoint(std::string_view jointName) const {
  return findByName(joints, jointName);
}
std::optional<int> Model::findFrame(std::string_view frameName) const {
  return findByName(frames, frameName);
}
std::optional<int> Model::findBody(std::string_view linkName) const {
  return findByName(bodies, linkName);
}
int Model::jointIndex(std::string_view jointName) const {
  return required(findJoint(jointName), "joint", jointName, name);
}
int Model::frameIndex(std::string_view frameName) const {
  return required(findFrame(frameName), "frame", frameName, name);
}
int Model::bodyIndex(std::string_view linkName) const {
  return required(findBody(linkName), "body", linkName, name);
}

}  // namespace pab::model
