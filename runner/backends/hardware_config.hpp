#pragma once
// Experiment section `hardware:` of backend `hardware`: the closed loop of
// backend `sim` (estimator, planner, kinematics controller, WBDC) driving a
// robot over the UDP link of hardware/ (wire_format.hpp). The robot is a real
// one's bridge process, or `pab bridge`, the ODE simulator standing in for it.
// Light header: experiment.hpp includes it.

#include <map>
#include <string>

#include "backends/sim_backend_config.hpp"
#include "config/describe.hpp"

namespace pab::runner {

struct HardwareRunConfig {
  // Same meaning as in `sim:`; a robot has no ground truth, so no oracle.
  SimEstimator estimator = SimEstimator::mocap;  // the paper's case 2
  bool swing_adjustment = true;                  // paper Eq. 31
  int skip_steps = 10;                           // start transient left out of the statistics
  std::string host = "127.0.0.1";  // the robot's bridge
  // 7700: unassigned by IANA in the dynamic-free registered range; chosen.
  int port = 7700;
  int local_port = 0;  // ours; 0: any free port
  // Watchdog: a robot that sends no sensor packet for this long has stopped
  // answering, and the run ends (link lost). 0.1 s is 150 ticks at 1500 Hz,
  // far beyond a healthy round trip (tens of us on loopback), well below the
  // ~0.3 s a passive-ankled biped needs to fall. Chosen.
  double timeout = 0.1;  // s
  // The first sensor packet: the controller says hello every hello_period
  // until the robot answers or connect_timeout passes. Chosen: a bridge
  // started a moment after `pab run` is still found.
  double connect_timeout = 5.0;  // s
  double hello_period = 0.1;     // s
  // A lost datagram (a command or its answer): after this many control
  // periods without a sensor packet the last command is sent again, with its
  // sequence, and the robot answers it without applying it twice. 3: a
  // healthy robot answers within one period (after its next servo tick), so
  // 3 is past any late answer; at 1500 Hz that is 2 ms of a held command,
  // nothing to a biped that needs ~0.3 s to fall, and `timeout` leaves room
  // for ~50 resends. Chosen.
  int resend_periods = 3;  // control periods

  template <class V>
  void describe(V& v) {
    v.field("estimator", estimator, {.unit = "-", .doc = "state estimator: kinematics (case 1) or mocap (case 2); oracle needs a simulator"});
    v.field("swing_adjustment", swing_adjustment, {.unit = "-", .doc = "swing-leg trajectory adjustment of paper Eq. 31"});
    v.field("skip_steps", skip_steps, {.unit = "", .doc = "first steps left out of the landing and velocity statistics", .min = 0.0, .max = 1e6});
    v.field("host", host, {.unit = "-", .doc = "the robot's bridge: IPv4 address or host name"});
    v.field("port", port, {.unit = "", .doc = "the bridge's UDP port", .min = 1.0, .max = 65535.0});
    v.field("local_port", local_port, {.unit = "", .doc = "our UDP port; 0: any free one", .min = 0.0, .max = 65535.0});
    v.field("timeout", timeout, {.unit = "s", .doc = "watchdog: no sensor packet for this long ends the run (link lost); longer than one control period", .min = 0.0, .max = 60.0, .min_exclusive = true});
    v.field("connect_timeout", connect_timeout, {.unit = "s", .doc = "how long to wait for the robot's first answer before giving up (nothing is written)", .min = 0.0, .max = 600.0, .min_exclusive = true});
    v.field("hello_period", hello_period, {.unit = "s", .doc = "hello resent this often until the robot answers", .min = 0.001, .max = 10.0});
    v.field("resend_periods", resend_periods, {.unit = "ticks", .doc = "control periods without a sensor packet before the last command is sent again (same sequence: a lost datagram)", .min = 1.0, .max = 1e6});
  }
};

struct Experiment;
struct LoadedRobot;

// Everything backend `hardware` needs of an experiment, checked when it is
// resolved, before anything connects: the robot file's controller section
// (as for backend sim), an estimator that needs no ground truth, one seed,
// only the expectations a robot's own estimate can check, a timeout longer
// than one control period, and the estimator's frames
// in the URDF. Throws InputError at the key at fault.
// Defined in hardware_validation.cpp.
void validateHardwareExperiment(const LoadedRobot& robot, const Experiment& experiment,
                                const std::map<std::string, SourceLocation>& origins);

// Before `pab run` connects (not in validateHardwareExperiment, which every
// command reading the experiment calls: a hardware run directory is read
// offline, where the robot's name may not resolve): a host that names
// nothing is bad input at hardware.host, not a failed connection.
void requireResolvableHost(const Experiment& experiment, const std::map<std::string, SourceLocation>& origins);

// The robot file's controller section drives its actuated joints and stands
// on its feet (sim_backend_validation.cpp; backend sim checks it too).
void checkRobotController(const LoadedRobot& robot);

}  // namespace pab::runner
