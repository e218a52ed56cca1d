#pragma once
// urdfdom's parse of a URDF, strict and quiet: urdfdom reports through
// console_bridge (stderr) and goes on past some errors (a mass "8.0x" is
// logged and the <inertial> dropped), so each caller would otherwise print
// its raw messages and use a model that is not the file's.

#include <string>

#include <urdf_world/types.h>

namespace pab::model {

// Throws pab::InputError at the line of the element urdfdom names, saying
// what it found wrong, when the text is malformed or urdfdom logged any error.
urdf::ModelInterfaceSharedPtr parseUrdfStrictly(const std::string& urdfXml, const std::string& sourceName);

}  // namespace pab::model
