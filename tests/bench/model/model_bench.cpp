// PAB's dynamics against MuJoCo's equivalent computation, same states, same
// binary. Each PAB call includes its own forward kinematics, so MuJoCo's side
// includes the stages its function needs (mj_kinematics, mj_comPos, ...).
//
//   model_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <random>

#include "model/dynamics.hpp"
#include "support/mujoco_reference.hpp"
#include "support/random_state.hpp"
#include "support/random_urdf.hpp"

namespace {

using namespace pab::model;

constexpr int kStates = 64;

struct Fixture {
  std::string urdf;
  Model model;
  std::unique_ptr<Data> data;
  std::unique_ptr<pab::test::MujocoReference> reference;
  std::vector<pab::test::RandomState> states;
  std::vector<std::vector<mjtNum>> qpos, qvel, qacc;
  std::vector<int> feet;            // PAB frames
  std::vector<int> footBodies;      // MuJoCo bodies of the same frames
  std::vector<int> footSites;

  Fixture(std::string text, Model m, std::vector<std::string> footNames)
      : urdf(std::move(text)), model(std::move(m)) {
    data = std::make_unique<Data>(model);
    reference = std::make_unique<pab::test::MujocoReference>(model, urdf);
    std::mt19937 rng(1);
    const mjModel* mm = reference->mujocoModel();
    for (int k = 0; k < kStates; ++k) {
      states.push_back(pab::test::randomState(model, rng));
      qpos.emplace_back(static_cast<std::size_t>(mm->nq));
      qvel.emplace_back(static_cast<std::size_t>(mm->nv));
      qacc.emplace_back(static_cast<std::size_t>(mm->nv));
      reference->toMujoco(states.back().q, states.back().v, qpos.back().data(), qvel.back().data());
      // Accelerations map like velocities (T is constant along dv/dt here).
      Eigen::Map<Eigen::VectorXd>(qacc.back().data(), mm->nv) =
          reference->velocityMap(states.back().q) * states.back().a;
    }
    for (const auto& name : footNames) {
      feet.push_back(model.frameIndex(name));
      const int site = mj_name2id(mm, mjOBJ_SITE, name.c_str());
      footSites.push_back(site);
      footBodies.push_back(mm->site_bodyid[site]);
    }
  }

  void loadMujocoState(int k) {
    mjData* d = reference->mujocoData();
    const mjModel* m = reference->mujocoModel();
    const auto s = static_cast<std::size_t>(k);
    std::memcpy(d->qpos, qpos[s].data(), sizeof(mjtNum) * static_cast<std::size_t>(m->nq));
    std::memcpy(d->qvel, qvel[s].data(), sizeof(mjtNum) * static_cast<std::size_t>(m->nv));
    std::memcpy(d->qacc, qacc[s].data(), sizeof(mjtNum) * static_cast<std::size_t>(m->nv));
  }
};

Fixture& mercury() {
  static Fixture f = [] {
    const std::string path = PAB_SOURCE_DIR "/robots/mercury/mercury.urdf";
    ModelOptions options;
    options.jointOrder = {"r_abduction", "r_hip", "r_knee", "l_abduction", "l_hip", "l_knee"};
    for (const auto& joint : options.jointOrder) options.rotorInertia[joint] = 0.05;  // kg m^2, any > 0
    return Fixture(pab::test::readFile(path), loadUrdf(path, options), {"r_foot", "l_foot"});
  }();
  return f;
}

Fixture& tree() {
  static Fixture f = [] {
    const std::string text = pab::test::randomTreeUrdf({30, 6, 7});
    Model model = buildModel(text, "<random_tree>");
    // Four "feet": the links of the deepest bodies.
    std::vector<std::pair<int, std::string>> depth;
    for (const Frame& frame : model.frames) {
      int d = 0;
      for (int b = frame.body; b > 0; b = model.bodies[static_cast<std::size_t>(b)].parent) ++d;
      depth.emplace_back(-d, frame.name);
    }
    std::sort(depth.begin(), depth.end());
    std::vector<std::string> feet;
    for (int i = 0; i < 4; ++i) feet.push_back(depth[static_cast<std::size_t>(i)].second);
    return Fixture(text, std::move(model), feet);
  }();
  return f;
}

using FixtureFn = Fixture& (*)();

// One benchmark iteration per call of `body(state)`, cycling through the
// fixture's states.
template <class Body>
void overStates(benchmark::State& st, Fixture& f, Body body) {
  int k = 0;
  for (auto _ : st) {
    body(f.states[static_cast<std::size_t>(k)]);
    k = (k + 1) % kStates;
  }
}

// The same on MuJoCo's side: state k loaded into mjData, then `body(m, d)`.
template <class Body>
void overMujocoStates(benchmark::State& st, Fixture& f, Body body) {
  const mjModel* m = f.reference->mujocoModel();
  mjData* d = f.reference->mujocoData();
  int k = 0;
  for (auto _ : st) {
    f.loadMujocoState(k);
    body(m, d);
    k = (k + 1) % kStates;
  }
}

// --- mass matrix -----------------------------------------------------------
void PabCrba(benchmark::State& st, FixtureFn fixture) {
  Fixture& f = fixture();
  overStates(st, f, [&](const auto& s) { benchmark::DoNotOptimize(crba(f.model, *f.data, s.q).data()); });
}
void MujocoCrb(benchmark::State& st, FixtureFn fixture) {
  overMujocoStates(st, fixture(), [](const mjModel* m, mjData* d) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    benchmark::DoNotOptimize(d->qM);
  });
}

// --- inverse dynamics and bias forces -----------------------------------------
void PabRnea(benchmark::State& st, FixtureFn fixture) {
  Fixture& f = fixture();
  overStates(st, f, [&](const auto& s) { benchmark::DoNotOptimize(rnea(f.model, *f.data, s.q, s.v, s.a).data()); });
}
void MujocoRne(benchmark::State& st, FixtureFn fixture) {
  Fixture& f = fixture();
  std::vector<mjtNum> tau(static_cast<std::size_t>(f.reference->mujocoModel()->nv));
  overMujocoStates(st, f, [&](const mjModel* m, mjData* d) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 1, tau.data());
    benchmark::DoNotOptimize(tau.data());
  });
}
void PabNonlinearEffects(benchmark::State& st, FixtureFn fixture) {
  Fixture& f = fixture();
  overStates(st, f, [&](const auto& s) { benchmark::DoNotOptimize(nonlinearEffects(f.model, *f.data, s.q, s.v).data()); });
}
void MujocoBias(benchmark::State& st, FixtureFn fixture) {
  overMujocoStates(st, fixture(), [](const mjModel* m, mjData* d) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 0, d->qfrc_bias);
    benchmark::DoNotOptimize(d->qfrc_bias);
  });
}

// --- foot Jacobians and Jdot v ------------------------------------------------
void PabFootJacobians(benchmark::State& st, FixtureFn fixture) {
  Fixture& f = fixture();
  Eigen::MatrixXd J(3, f.model.nv);
  Eigen::Vector3d jdotv = Eigen::Vector3d::Zero();
  overStates(st, f, [&](const auto& s) {
    forwardKinematics(f.model, *f.data, s.q, s.v);
    for (int foot : f.feet) {
      pointJacobian(f.model, *f.data, foot, Eigen::Vector3d::Zero(), J);
      jdotv += pointJdotV(f.model, *f.data, foot, Eigen::Vector3d::Zero());
      benchmark::DoNotOptimize(J.data());
    }
    benchmark::DoNotOptimize(jdotv.data());
  });
}
// MuJoCo 2.2 has no Jdot v function: its equivalent is the classical
// acceleration at qacc = 0 from cacc (mj_rnePostConstraint, which also
// computes the body forces) read by mj_objectAcceleration.
void MujocoFootJacobians(benchmark::State& st, FixtureFn fixture) {
  Fixture& f = fixture();
  mjModel* writable = const_cast<mjModel*>(f.reference->mujocoModel());
  mju_zero3(writable->opt.gravity);
  std::vector<mjtNum> jacp(static_cast<std::size_t>(3 * writable->nv));
  mjtNum acc[6];
  overMujocoStates(st, f, [&](const mjModel* m, mjData* d) {
    mju_zero(d->qacc, m->nv);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rnePostConstraint(m, d);
    for (std::size_t i = 0; i < f.footSites.size(); ++i) {
      mj_jac(m, d, jacp.data(), nullptr, d->site_xpos + 3 * f.footSites[i], f.footBodies[i]);
      mj_objectAcceleration(m, d, mjOBJ_SITE, f.footSites[i], acc, 0);
      benchmark::DoNotOptimize(jacp.data());
      benchmark::DoNotOptimize(acc);
    }
  });
  writable->opt.gravity[2] = f.model.gravity.z();
}
// Jacobians alone (no Jdot v) for the direct comparison with mj_jac.
void PabFootJacobiansOnly(benchmark::State& st, FixtureFn fixture) {
  Fixture& f = fixture();
  Eigen::MatrixXd J(3, f.model.nv);
  overStates(st, f, [&](const auto& s) {
    forwardKinematics(f.model, *f.data, s.q);
    for (int foot : f.feet) {
      pointJacobian(f.model, *f.data, foot, Eigen::Vector3d::Zero(), J);
      benchmark::DoNotOptimize(J.data());
    }
  });
}
void MujocoFootJacobiansOnly(benchmark::State& st, FixtureFn fixture) {
  Fixture& f = fixture();
  std::vector<mjtNum> jacp(static_cast<std::size_t>(3 * f.reference->mujocoModel()->nv));
  overMujocoStates(st, f, [&](const mjModel* m, mjData* d) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    for (std::size_t i = 0; i < f.footSites.size(); ++i) {
      mj_jac(m, d, jacp.data(), nullptr, d->site_xpos + 3 * f.footSites[i], f.footBodies[i]);
      benchmark::DoNotOptimize(jacp.data());
    }
  });
}

// --- centre of mass and its Jacobian -------------------------------------------
void PabCom(benchmark::State& st, FixtureFn fixture) {
  Fixture& f = fixture();
  overStates(st, f, [&](const auto& s) {
    benchmark::DoNotOptimize(comJacobian(f.model, *f.data, s.q).data());
    benchmark::DoNotOptimize(f.data->com.data());
  });
}
void MujocoCom(benchmark::State& st, FixtureFn fixture) {
  Fixture& f = fixture();
  std::vector<mjtNum> jacp(static_cast<std::size_t>(3 * f.reference->mujocoModel()->nv));
  overMujocoStates(st, f, [&](const mjModel* m, mjData* d) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_jacSubtreeCom(m, d, jacp.data(), 1);
    benchmark::DoNotOptimize(jacp.data());
    benchmark::DoNotOptimize(d->subtree_com);
  });
}

// --- angular momentum about the CoM (the ALIP planner state) -----------------
void PabCentroidalMomentum(benchmark::State& st, FixtureFn fixture) {
  Fixture& f = fixture();
  overStates(st, f, [&](const auto& s) {
    benchmark::DoNotOptimize(centroidalAngularMomentum(f.model, *f.data, s.q, s.v).data());
  });
}
void MujocoCentroidalMomentum(benchmark::State& st, FixtureFn fixture) {
  overMujocoStates(st, fixture(), [](const mjModel* m, mjData* d) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_subtreeVel(m, d);
    benchmark::DoNotOptimize(d->subtree_angmom);
  });
}

#define PAB_PAIR(pab, mujoco)                                   \
  BENCHMARK_CAPTURE(pab, Mercury, &mercury);                    \
  BENCHMARK_CAPTURE(mujoco, Mercury, &mercury);                 \
  BENCHMARK_CAPTURE(pab, Tree30, &tree);                        \
  BENCHMARK_CAPTURE(mujoco, Tree30, &tree)

PAB_PAIR(PabCrba, MujocoCrb);
PAB_PAIR(PabRnea, MujocoRne);
PAB_PAIR(PabNonlinearEffects, MujocoBias);
PAB_PAIR(PabFootJacobians, MujocoFootJacobians);
PAB_PAIR(PabFootJacobiansOnly, MujocoFootJacobiansOnly);
PAB_PAIR(PabCom, MujocoCom);
PAB_PAIR(PabCentroidalMomentum, MujocoCentroidalMomentum);

}  // namespace

BENCHMARK_MAIN();
