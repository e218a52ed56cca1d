#pragma once
// Experiment section `sim:` of backend `sim` (the closed loop on the ODE
// simulator, runner/backends/sim_backend.hpp). Light header: experiment.hpp
// includes it.

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>

#include "common/input_error.hpp"
#include "config/describe.hpp"
#include "terrain/bump_terrain.hpp"

namespace pab::runner {

// Which estimator feeds the planner and the controller (paper Sec. V).
enum class SimEstimator { kinematics, mocap, oracle };
constexpr std::array<config::EnumEntry<SimEstimator>, 3> kSimEstimators{{
    {SimEstimator::kinematics, "kinematics"}, {SimEstimator::mocap, "mocap"}, {SimEstimator::oracle, "oracle"}}};
constexpr std::span<const config::EnumEntry<SimEstimator>> enumEntries(SimEstimator) { return kSimEstimators; }

// The ground under the robot (lib/terrain): the flat floor, tiles of random
// height generated as an OctoMap, or an OctoMap file.
enum class TerrainKind { flat, bumps, file };
constexpr std::array<config::EnumEntry<TerrainKind>, 3> kTerrainKinds{{
    {TerrainKind::flat, "flat"}, {TerrainKind::bumps, "bumps"}, {TerrainKind::file, "file"}}};
constexpr std::span<const config::EnumEntry<TerrainKind>> enumEntries(TerrainKind) { return kTerrainKinds; }

struct SimTerrainConfig {
  TerrainKind kind = TerrainKind::flat;
  std::string file;                 // kind file: an OctoMap binary (.bt); absolute once resolved
  terrain::BumpTerrainParams bumps;  // kind bumps, written flat in the section (defaults: terrain/bump_terrain.hpp)

  template <class V>
  void describe(V& v) {
    v.field("kind", kind, {.unit = "-", .doc = "flat (the floor z = 0), bumps (generated OctoMap) or file (an OctoMap .bt)"});
    v.field("file", file, {.unit = "-", .doc = "kind file: OctoMap binary map (.bt), relative to the experiment file naming it (to the working directory in --set)"});
    v.field("resolution", bumps.resolution, {.unit = "m", .doc = "kind bumps: voxel edge", .min = 0.001, .max = 1.0});
    v.field("tile", bumps.tile, {.unit = "m", .doc = "kind bumps: tile edge, whole voxels", .min = 0.001, .max = 10.0});
    v.field("max_height", bumps.max_height, {.unit = "m", .doc = "kind bumps: highest tile, whole voxels (levels 0, r, 2r, ... equally likely)", .min = 0.0, .max = 1.0});
    v.field("extent", bumps.extent, {.unit = "m", .doc = "kind bumps: tiles cover [-extent/2, extent/2]^2", .min = 0.01, .max = 100.0});
    v.field("clear_half_width", bumps.clear_half_width, {.unit = "m", .doc = "kind bumps: tiles within this of the origin stay flat (start-up)", .min = 0.0, .max = 100.0});
    v.field("seed", bumps.seed, {.unit = "", .doc = "kind bumps: tile heights", .min = 0.0});
  }
};

// The hand that lets the robot go (paper Sec. VI: "the experimenter lets go
// as it takes its first step") does not let go perfectly: each seed pushes the
// base once at the release with a horizontal impulse of random direction and
// a magnitude drawn uniformly in [0, impulse], spread over `duration`. The
// "initial perturbation seeds" of the closed-loop runs; off (0) by default.
struct SimReleasePush {
  double impulse = 0.0;   // N s, largest push (Mercury, 20.3 kg: 2 N s is 0.1 m/s)
  double duration = 0.1;  // s, a hand's push

  template <class V>
  void describe(V& v) {
    v.field("impulse", impulse, {.unit = "N s", .doc = "largest horizontal impulse on the base at the release; each seed draws its direction and a magnitude in [0, impulse] (0: no push)", .min = 0.0, .max = 1000.0});
    v.field("duration", duration, {.unit = "s", .doc = "the push is a constant force over this time from the release", .min = 0.001, .max = 10.0});
  }
};

struct SimRunConfig {
  SimEstimator estimator = SimEstimator::mocap;  // the paper's case 2
  bool swing_adjustment = true;                  // paper Eq. 31 (case 2 on, case 1 off)
  int skip_steps = 10;  // steps left out of the velocity and landing statistics (start transient)
  SimTerrainConfig terrain;
  bool terrain_aware = false;  // the controller gets the terrain map (perception); false: blind, as the paper
  SimReleasePush release_push;
  // A bring-up stage between the start-up and walking free: the start-up's
  // virtual spring (robot file sim.base_spring) keeps holding the base in x-y
  // after the release, so the robot steps with its balance taken care of, as
  // a robot held by its experimenter (the facts' start-up holds it this way
  // until 4.5 s). The fall bounds still apply.
  bool hold_base = false;

  template <class V>
  void describe(V& v) {
    v.field("estimator", estimator, {.unit = "-", .doc = "state estimator: kinematics (case 1), mocap (case 2), oracle (the true base state, tests only)"});
    v.field("swing_adjustment", swing_adjustment, {.unit = "-", .doc = "swing-leg trajectory adjustment of paper Eq. 31"});
    v.field("skip_steps", skip_steps, {.unit = "", .doc = "first steps left out of the landing and velocity statistics", .min = 0.0, .max = 1e6});
    v.field("terrain", terrain, {.doc = "the ground (lib/terrain): flat floor, generated OctoMap bumps or an OctoMap file"});
    v.field("release_push", release_push, {.doc = "a seeded random push on the base at the release (the initial perturbation of each seed)"});
    v.field("hold_base", hold_base, {.unit = "-", .doc = "the start-up's virtual spring keeps holding the base in x-y after the release: the robot steps held (a bring-up stage); false: released, as the paper"});
    v.field("terrain_aware", terrain_aware, {.unit = "-", .doc = "the controller knows the terrain map: each landing at the map's height (control/ground_map.hpp); false: blind, as the paper's robot"});
  }
};

struct Experiment;
struct LoadedRobot;

// Where an experiment sets `key` (its origins as the loader records them), or
// `otherwise` when it does not: the location an error about the key points at.
inline SourceLocation originOf(const std::map<std::string, SourceLocation>& origins, const std::string& key,
                               const SourceLocation& otherwise) {
  const auto it = origins.find(key);
  return it != origins.end() ? it->second : otherwise;
}

// Everything backend `sim` needs of an experiment and its robot, checked when
// the experiment is resolved, before a run directory exists: the robot file's
// controller legs drive its actuated joints and stand on its feet, per-joint
// vectors fit; its sim section and timing.control_rate (the simulator's rate)
// pass sim::SimParams::validate; the feet have <collision> boxes; every URDF name the
// simulator and the estimator use (IMU, LEDs, ankles, model mismatch) exists;
// sim.skip_steps leaves steps for the statistics an expectation checks.
// Throws InputError at the robot or experiment key at fault (`origins`: the
// experiment's key locations), or at the URDF for names it lacks.
// Defined in sim_backend_validation.cpp.
void validateSimExperiment(const LoadedRobot& robot, const Experiment& experiment,
                           const std::map<std::string, SourceLocation>& origins);

}  // namespace pab::runner
