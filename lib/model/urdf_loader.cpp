#include "model/urdf_loader.hpp"
#include "model/urdf_parse.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "common/input_error.hpp"
#include "model/configuration.hpp"
#include "model/crba.hpp"
#include "model/data.hpp"

namespace pab::model {

namespace {

// urdfdom reports errors only through console_bridge: collect them (the
// first is the cause, later ones its consequences) instead of printing them.
class ConsoleCapture final : public console_bridge::OutputHandler {
 public:
  ConsoleCapture() { console_bridge::useOutputHandler(this); }
  ~ConsoleCapture() override { console_bridge::restorePreviousOutputHandler(); }
  ConsoleCapture(const ConsoleCapture&) = delete;
  ConsoleCapture& operator=(const ConsoleCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_.push_back(text);
  }
  std::string firstError() const { return errors_.empty() ? std::string() : errors_.front(); }
  // "cause; consequence; ..."
  std::string allErrors() const {
    std::string text;
    for (const std::string& e : errors_) text += (text.empty() ? "" : "; ") + e;
    return text;
  }

 private:
  std::vector<std::string> errors_;
};

// 1-based line of offset `at` in the text.
int lineAt(const std::string& xml, std::size_t at) {
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<long>(at), '\n'));
}

bool isNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':' || c == '.';
}

// The element whose start tag holds offset `at` (an attribute value holds no
// '<', so the last '<' before it opens that tag).
std::string tagAt(const std::string& xml, std::size_t at) {
  const std::size_t open = xml.rfind('<', at);
  if (open == std::string::npos) return {};
  std::size_t end = open + 1;
  while (end < xml.size() && isNameChar(xml[end])) ++end;
  return xml.substr(open + 1, end - open - 1);
}

// The attribute whose `="value"` starts at offset `at`.
std::string attributeAt(const std::string& xml, std::size_t at) {
  std::size_t begin = at;
  while (begin > 0 && isNameChar(xml[begin - 1])) --begin;
  return xml.substr(begin, at - begin);
}

// What an error is about: a quoted `value` in the file, and the element or
// attribute `word` it belongs to ("joint", "mass", "lower"), with the word
// before that (urdfdom's "origin xyz": the <origin>'s xyz).
struct Subject {
  std::string value;
  std::string word;
  std::string before = {};
};

// Among the occurrences of `="value"`, the one the subject names: a <word>
// named so (a link and a joint may share a name), else the attribute or
// element `word` (an unrelated element may hold the same text), else
// anything named so, else the first. Failing all, the value as one
// space-separated component of an attribute value (urdfdom's "component
// [nan]" of xyz="nan 0 0"). Its line; 0 when the text is absent.
int lineOfSubject(const std::string& xml, const Subject& subject) {
  const std::string needle = "=\"" + subject.value + "\"";
  int best_score = -1, best_line = 0;
  for (std::size_t at = xml.find(needle); at != std::string::npos; at = xml.find(needle, at + 1)) {
    const std::string tag = tagAt(xml, at), attribute = attributeAt(xml, at);
    const bool about_word = attribute == subject.word || tag == subject.word;
    const int score = attribute == "name" && tag == subject.word ? 4
                      : about_word                               ? 2 + (tag == subject.before)
                      : attribute == "name"                      ? 1
                                                                 : 0;
    if (score > best_score) best_score = score, best_line = lineAt(xml, at);
  }
  if (best_score >= 0 || subject.value.empty()) return best_line;
  const auto separates = [](char c) { return c == '"' || std::isspace(static_cast<unsigned char>(c)); };
  for (std::size_t at = xml.find(subject.value); at != std::string::npos; at = xml.find(subject.value, at + 1)) {
    const std::size_t end = at + subject.value.size();
    if (at == 0 || end >= xml.size() || !separates(xml[at - 1]) || !separates(xml[end])) continue;
    // Inside an attribute value: the quote before it opens one (`="`).
    const std::size_t quote = xml.rfind('"', at - 1);
    if (quote == std::string::npos || quote == 0 || xml[quote - 1] != '=') continue;
    if (xml.find('"', quote + 1) < end) continue;
    return lineAt(xml, at);
  }
  return 0;
}

Placement toPlacement(const urdf::Pose& pose) {
  Placement out;
  out.rotation = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                    pose.rotation.z).normalized().toRotationMatrix();
  out.translation = {pose.position.x, pose.position.y, pose.position.z};
  return out;
}

// A link as found in the depth-first walk: the movable joint whose body it is
// welded to (-1: the base) and its frame in that body's frame.
struct LinkRecord {
  urdf::LinkConstSharedPtr link;
  int owner = -1;
  Placement placementInOwner;
};

struct MovableRecord {
  urdf::JointConstSharedPtr joint;
  int owner = -1;            // movable record of the parent body, -1: base
  Placement placementInOwner;
};

class Builder {
 public:
  Builder(const std::string& xml, const std::string& source) : xml_(xml), source_(source) {}

  // At the <element> named `name` ("link" or "joint") when given.
  [[noreturn]] void fail(const std::string& what, const std::string& element = {},
                         const std::string& name = {}) const {
    throw InputError(SourceLocation{source_, name.empty() ? 0 : lineOfSubject(xml_, {name, element}), 0}, what);
  }

  void walk(const urdf::ModelInterface& urdf, const urdf::LinkConstSharedPtr& link, int owner,
            const Placement& placement) {
    links_.push_back({link, owner, placement});
    for (const auto& joint : link->child_joints) {
      const auto child = urdf.getLink(joint->child_link_name);
      const Placement origin = placement * toPlacement(joint->parent_to_joint_origin_transform);
      switch (joint->type) {
        case urdf::Joint::FIXED:
          walk(urdf, child, owner, origin);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          const int index = static_cast<int>(movables_.size());
          movables_.push_back({joint, owner, origin});
          walk(urdf, child, index, Placement{});
          break;
        }
        default:
          fail("joint '" + joint->name +
                   "' has a type PAB does not support (only revolute, continuous, prismatic, fixed; "
                   "the root link is the floating base)",
               "joint", joint->name);
      }
    }
  }

  // The root link, or, for the ROS idiom of a massless `world` root with one
  // floating joint, that joint's child (the floating base is implied anyway).
  // Any other massless `world` root (the ROS fixed-base idiom, a fixed joint
  // to the robot) is refused: it would become a floating base named world.
  urdf::LinkConstSharedPtr floatingBase(const urdf::ModelInterface& urdf) const {
    const urdf::LinkConstSharedPtr root = urdf.getRoot();
    if (root->name == "world" && !root->inertial) {
      if (root->child_joints.size() == 1 && root->child_joints[0]->type == urdf::Joint::FLOATING)
        return urdf.getLink(root->child_joints[0]->child_link_name);
      const std::string joint = root->child_joints.empty() ? std::string() : root->child_joints[0]->name;
      fail("the root link 'world' is massless and not joined to the robot by a single floating joint" +
               (joint.empty() ? std::string() : " (joint '" + joint + "')") +
               ": PAB's root link is the floating base and cannot be fixed to the world; drop the world link or "
               "make its joint floating",
           "link", "world");
    }
    return root;
  }

  // Body order: the requested joints first, then the rest depth-first.
  std::vector<int> order(const std::vector<std::string>& requested) const {
    std::vector<int> out;
    std::vector<bool> placed(movables_.size(), false);
    for (const std::string& name : requested) {
      int found = -1;
      for (std::size_t m = 0; m < movables_.size(); ++m) {
        if (movables_[m].joint->name == name) found = static_cast<int>(m);
      }
      if (found < 0) fail("joint order names '" + name + "', which is not a movable joint of the model");
      if (placed[static_cast<std::size_t>(found)]) fail("joint order names '" + name + "' twice");
      const int owner = movables_[static_cast<std::size_t>(found)].owner;
      if (owner >= 0 && !placed[static_cast<std::size_t>(owner)]) {
        fail("joint order puts '" + name + "' before its parent joint '" +
             movables_[static_cast<std::size_t>(owner)].joint->name + "'");
      }
      placed[static_cast<std::size_t>(found)] = true;
      out.push_back(found);
    }
    for (std::size_t m = 0; m < movables_.size(); ++m) {
      if (!placed[m]) out.push_back(static_cast<int>(m));
    }
    return out;
  }

  SpatialInertia linkInertia(const urdf::Link& link) const {
    if (!link.inertial) return {};
    const urdf::Inertial& in = *link.inertial;
    if (!std::isfinite(in.mass) || in.mass < 0.0) {
      std::ostringstream what;
      what << "link '" << link.name << "' has mass " << in.mass << " kg; mass must be >= 0";
      fail(what.str(), "link", link.name);
    }
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I.allFinite()) fail("link '" + link.name + "' has a non-finite inertia", "link", link.name);
    if (in.mass > 0.0) {
      const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
      if (moments.minCoeff() <= 0.0) {
        std::ostringstream what;
        what << "link '" << link.name
             << "' inertia is not positive definite (principal moments " << moments[0] << ", "
             << moments[1] << ", " << moments[2] << " kg m^2)";
        fail(what.str(), "link", link.name);
      }
      // A rigid body's principal moments obey the triangle inequality (each
      // is a sum of two of the body's second moments); a tolerance of 1e-9 of
      // the largest keeps rods and discs, whose bound holds with equality.
      if (moments[0] + moments[1] < moments[2] * (1.0 - 1e-9)) {
        std::ostringstream what;
        what << "link '" << link.name << "' inertia is not a rigid body's: principal moments " << moments[0] << ", "
             << moments[1] << ", " << moments[2] << " kg m^2 break the triangle inequality (" << moments[0] << " + "
             << moments[1] << " < " << moments[2] << ")";
        fail(what.str(), "link", link.name);
      }
    } else if (!I.isZero(0.0)) {
      fail("link '" + link.name + "' has zero mass but a non-zero inertia", "link", link.name);
    }
    const Placement frame = toPlacement(in.origin);  // inertial frame in the link frame
    return SpatialInertia::fromMassCom(in.mass, frame.translation,
                                       frame.rotation * I * frame.rotation.transpose());
  }

  Joint makeJoint(const MovableRecord& record) const {
    const urdf::Joint& u = *record.joint;
    Joint joint;
    joint.name = u.name;
    joint.type = u.type == urdf::Joint::PRISMATIC  ? JointType::Prismatic
                 : u.type == urdf::Joint::REVOLUTE ? JointType::Revolute
                                                   : JointType::Continuous;
    joint.placementInParent = record.placementInOwner;
    const Eigen::Vector3d axis(u.axis.x, u.axis.y, u.axis.z);
    if (!(axis.norm() > 1e-9)) fail("joint '" + u.name + "' has a zero axis", "joint", u.name);
    joint.axis = axis.normalized();
    constexpr double inf = std::numeric_limits<double>::infinity();
    joint.lowerLimit = -inf;
    joint.upperLimit = inf;
    if (u.limits) {
      if (joint.type != JointType::Continuous) {
        joint.lowerLimit = u.limits->lower;
        joint.upperLimit = u.limits->upper;
        if (joint.lowerLimit > joint.upperLimit) {
          fail("joint '" + u.name + "' has lower limit above upper limit", "joint", u.name);
        }
      }
      joint.effortLimit = u.limits->effort;
      joint.velocityLimit = u.limits->velocity;
      if (joint.effortLimit < 0.0 || joint.velocityLimit < 0.0) {
        std::ostringstream what;
        what << "joint '" << u.name << "' has a negative " << (joint.effortLimit < 0.0 ? "effort" : "velocity")
             << " limit (" << (joint.effortLimit < 0.0 ? joint.effortLimit : joint.velocityLimit)
             << "); limits are magnitudes, >= 0";
        fail(what.str(), "joint", u.name);
      }
    }
    // A mimic joint is driven by another one; PAB's joints are all independent
    // degrees of freedom, so ignoring <mimic> would give the model one too many.
    if (u.mimic) {
      fail("joint '" + u.name + "' mimics joint '" + u.mimic->joint_name +
               "': PAB does not support mimic joints (every movable joint is its own degree of freedom)",
           "joint", u.name);
    }
    if (u.dynamics) {
      joint.damping = u.dynamics->damping;
      joint.friction = u.dynamics->friction;
    }
    return joint;
  }

  Model build(const urdf::ModelInterface& urdf, const ModelOptions& options) {
    const urdf::LinkConstSharedPtr base = floatingBase(urdf);
    walk(urdf, base, -1, Placement{});
    const std::vector<int> bodyOf = [&] {
      const std::vector<int> sequence = order(options.jointOrder);
      std::vector<int> body(movables_.size());
      for (std::size_t k = 0; k < sequence.size(); ++k) {
        body[static_cast<std::size_t>(sequence[k])] = static_cast<int>(k) + 1;
      }
      return body;
    }();
    auto ownerBody = [&](int owner) { return owner < 0 ? 0 : bodyOf[static_cast<std::size_t>(owner)]; };

    Model model;
    model.name = urdf.getName();
    model.sourceFile = source_;
    model.nj = static_cast<int>(movables_.size());
    model.nq = 7 + model.nj;
    model.nv = 6 + model.nj;
    model.gravity = options.gravity;
    model.bodies.resize(movables_.size() + 1);
    model.joints.resize(movables_.size());
    model.bodies[0].name = base->name;
    for (std::size_t m = 0; m < movables_.size(); ++m) {
      const int b = bodyOf[m];
      Joint joint = makeJoint(movables_[m]);
      joint.parentBody = ownerBody(movables_[m].owner);
      joint.body = b;
      joint.qIndex = 7 + b - 1;
      joint.vIndex = 6 + b - 1;
      Body& body = model.bodies[static_cast<std::size_t>(b)];
      body.name = movables_[m].joint->child_link_name;
      body.parent = joint.parentBody;
      body.joint = b - 1;
      model.bodies[static_cast<std::size_t>(joint.parentBody)].children.push_back(b);
      model.joints[static_cast<std::size_t>(b - 1)] = std::move(joint);
    }
    for (const LinkRecord& record : links_) {
      const int b = ownerBody(record.owner);
      Body& body = model.bodies[static_cast<std::size_t>(b)];
      body.inertia += linkInertia(*record.link).transformedBy(record.placementInOwner);
      model.frames.push_back({record.link->name, b, record.placementInOwner, body.name == record.link->name});
    }
    for (const Body& body : model.bodies) model.mass += body.inertia.mass;
    if (!(model.mass > 0.0)) fail("the model has no mass (no link has an <inertial> with mass > 0)");

    for (const auto& [name, inertia] : options.rotorInertia) {
      const auto joint = model.findJoint(name);
      if (!joint) fail("rotor inertia given for '" + name + "', which is not a movable joint of the model");
      if (!(inertia >= 0.0)) fail("rotor inertia of '" + name + "' must be >= 0 kg m^2");
      model.joints[static_cast<std::size_t>(*joint)].rotorInertia = inertia;
    }
    requireEveryJointMovesInertia(model);
    return model;
  }

  // A joint whose subtree has neither mass nor inertia about its axis (and no
  // rotor inertia) leaves a zero on the mass matrix's diagonal: A is singular
  // and the WBDC, which needs A^-1, cannot run. Checked at the zero
  // configuration, where a subtree with any inertia about the axis shows it.
  void requireEveryJointMovesInertia(const Model& model) const {
    Data data(model);
    const Eigen::MatrixXd& A = crba(model, data, neutralConfiguration(model));
    const double scale = A.diagonal().maxCoeff();
    for (const Joint& joint : model.joints)
      if (!(A(joint.vIndex, joint.vIndex) > 1e-12 * scale))
        fail("joint '" + joint.name + "' moves no mass: its child links have no mass or inertia about its axis "
             "(and it has no rotor inertia), so the mass matrix is singular",
             "joint", joint.name);
  }

 private:
  const std::string& xml_;
  const std::string& source_;
  std::vector<LinkRecord> links_;
  std::vector<MovableRecord> movables_;
};

// A message's word at `end` (exclusive), lower case, without punctuation:
// "Joint" of "Joint [knee]", "inertial" of "Inertial: mass".
std::string wordBefore(const std::string& message, std::size_t& end) {
  while (end > 0 && !std::isalnum(static_cast<unsigned char>(message[end - 1]))) --end;
  const std::size_t last = end;
  while (end > 0 && isNameChar(message[end - 1])) --end;
  std::string word = message.substr(end, last - end);
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word;
}

// What urdfdom's message is about: it brackets a name ("Joint [knee] is of
// type ...") or a bad value ("mass [8.0x] is not a float"), or gives a value
// in parentheses ("lower value (x) is not a valid float").
std::optional<Subject> subjectOf(const std::string& message) {
  std::size_t open = message.find('['), close = message.find(']', open);
  std::size_t end = open;
  if (open == std::string::npos || close == std::string::npos) {
    end = message.find(" value (");
    open = end == std::string::npos ? end : end + 7;
    close = message.find(')', open);
    if (open == std::string::npos || close == std::string::npos) return std::nullopt;
  }
  Subject subject{message.substr(open + 1, close - open - 1), wordBefore(message, end)};
  subject.before = wordBefore(message, end);
  return subject;
}

// The line urdfdom's message points at (0 when it cannot be told).
int lineOfMessage(const std::string& xml, const std::string& message) {
  const std::optional<Subject> subject = subjectOf(message);
  return subject ? lineOfSubject(xml, *subject) : 0;
}

}  // namespace

urdf::ModelInterfaceSharedPtr parseUrdfStrictly(const std::string& urdfXml, const std::string& sourceName) {
  urdf::ModelInterfaceSharedPtr urdf;
  std::string reason, errors;
  {
    ConsoleCapture capture;
    urdf = urdf::parseURDF(urdfXml);
    reason = capture.firstError();
    errors = capture.allErrors();
  }
  if (urdf && reason.empty()) return urdf;
  // Malformed XML: TinyXML (urdfdom's parser) knows where.
  TiXmlDocument document;
  document.Parse(urdfXml.c_str());
  if (document.Error()) {
    throw InputError(SourceLocation{sourceName, document.ErrorRow(), document.ErrorCol()},
                     std::string("malformed XML: ") + document.ErrorDesc());
  }
  if (reason.find("No root link") != std::string::npos) {
    errors += " (every link has a parent joint: the joints form a loop)";
  }
  throw InputError(SourceLocation{sourceName, lineOfMessage(urdfXml, reason), 0},
                   "not a valid URDF: " + (errors.empty() ? std::string("urdfdom rejected it") : errors));
}

Model buildModel(const std::string& urdfXml, const std::string& sourceName,
                 const ModelOptions& options) {
  const urdf::ModelInterfaceSharedPtr urdf = parseUrdfStrictly(urdfXml, sourceName);
  return Builder(urdfXml, sourceName).build(*urdf, options);
}

Model loadUrdf(const std::string& path, const ModelOptions& options) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(SourceLocation{path, 0, 0}, "cannot open the URDF file");
  std::ostringstream text;
  text << file.rdbuf();
  return buildModel(text.str(), path, options);
}

}  // namespace pab::model
