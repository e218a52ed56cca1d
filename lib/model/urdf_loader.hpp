#pragma once
// Building a Model from a URDF (parsed with urdfdom). The root link carries the
// 6-DOF floating base (a massless root named `world` with a single floating
// joint is skipped: its child is the base; any other massless `world` root,
// such as one fixed to the robot, is refused); revolute, continuous, prismatic
// and fixed joints are supported, <mimic> is not. Anything else, or a
// physically invalid description (negative effort or velocity limits
// included), throws pab::InputError with the file name and one line saying
// what is wrong.

#include <string>

#include "model/model.hpp"

namespace pab::model {

Model loadUrdf(const std::string& path, const ModelOptions& options = {});

// From URDF text; `sourceName` names it in errors (e.g. "<embedded:mercury>").
Model buildModel(const std::string& urdfXml, const std::string& sourceName,
                 const ModelOptions& options = {});

}  // namespace pab::model
