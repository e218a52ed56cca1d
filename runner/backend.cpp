#include "backend.hpp"

#include "backends/hardware_backend.hpp"
#include "backends/lip_backend.hpp"
#include "backends/sim_backend.hpp"

namespace pab::runner {

void Metrics::set(std::string name, double value) {
  for (auto& [key, v] : values)
    if (key == name) {
      v = value;
      return;
    }
  values.emplace_back(std::move(name), value);
}

const double* Metrics::find(std::string_view name) const {
  for (const auto& [key, v] : values)
    if (key == name) return &v;
  return nullptr;
}

// Explicit list rather than self-registration: pab_runner is a static
// library, whose unreferenced registration objects the linker would drop.
std::span<const BackendInfo> backends() {
  static const std::vector<BackendInfo> list{
      {"lip", "footstep-level linear inverted pendulum with the planner and bounded errors (Sec. IV)",
       [](const Experiment& e) -> std::unique_ptr<StepBackend> { return std::make_unique<LipBackend>(e); }},
      {"sim", "closed loop on the ODE simulator: estimator, planner, kinematics controller, WBDC, SEAs (Sec. III, VI)",
       [](const Experiment& e) -> std::unique_ptr<StepBackend> { return std::make_unique<SimStepBackend>(e); },
       true},
      {"hardware", "closed loop on a robot over UDP (hardware/ protocol; `pab bridge` emulates the robot)",
       [](const Experiment& e) -> std::unique_ptr<StepBackend> { return std::make_unique<HardwareStepBackend>(e); }},
  };
  return list;
}

const BackendInfo* findBackend(std::string_view name) {
  for (const auto& b : backends())
    if (b.name == name) return &b;
  return nullptr;
}

}  // namespace pab::runner
