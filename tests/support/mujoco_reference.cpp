#include "support/mujoco_reference.hpp"

#include <cstring>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <urdf_parser/urdf_parser.h>

namespace pab::test {

namespace {

void writePose(std::ostream& out, const urdf::Pose& pose) {
  out << " pos=\"" << pose.position.x << ' ' << pose.position.y << ' ' << pose.position.z
      << "\" quat=\"" << pose.rotation.w << ' ' << pose.rotation.x << ' ' << pose.rotation.y << ' '
      << pose.rotation.z << '"';
}

void writeBody(std::ostream& out, const urdf::ModelInterface& urdf, const urdf::Link& link,
               const urdf::Joint* joint, const std::map<std::string, double>& armature) {
  out << "<body name=\"" << link.name << '"';
  if (joint) writePose(out, joint->parent_to_joint_origin_transform);
  out << ">\n";
  if (!joint) {
    out << "<freejoint name=\"floating_base\"/>\n";
  } else if (joint->type != urdf::Joint::FIXED) {
    const char* type = joint->type == urdf::Joint::PRISMATIC ? "slide" : "hinge";
    const auto rotor = armature.find(joint->name);
    out << "<joint name=\"" << joint->name << "\" type=\"" << type << "\" axis=\"" << joint->axis.x
        << ' ' << joint->axis.y << ' ' << joint->axis.z << "\" limited=\"false\" armature=\""
        << (rotor == armature.end() ? 0.0 : rotor->second) << "\"/>\n";
  }
  if (link.inertial && link.inertial->mass > 0.0) {
    // Principal axes computed here (to double precision) rather than by
    // MuJoCo's own eigen-solver on fullinertia, whose ~1e-10 relative error
    // would dominate the comparison of bias forces.
    const urdf::Inertial& in = *link.inertial;
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(I);
    Eigen::Matrix3d axes = eigen.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    const Eigen::Quaterniond inertialFrame(in.origin.rotation.w, in.origin.rotation.x,
                                           in.origin.rotation.y, in.origin.rotation.z);
    const Eigen::Quaterniond principal = (inertialFrame.normalized() * Eigen::Quaterniond(axes)).normalized();
    const Eigen::Vector3d moments = eigen.eigenvalues();
    out << "<inertial pos=\"" << in.origin.position.x << ' ' << in.origin.position.y << ' '
        << in.origin.position.z << "\" quat=\"" << principal.w() << ' ' << principal.x() << ' '
        << principal.y() << ' ' << principal.z() << "\" mass=\"" << in.mass << "\" diaginertia=\""
        << moments.x() << ' ' << moments.y() << ' ' << moments.z() << "\"/>\n";
  }
  out << "<site name=\"" << link.name << "\"/>\n";
  for (const auto& child : link.child_joints) {
    writeBody(out, urdf, *urdf.getLink(child->child_link_name), child.get(), armature);
  }
  out << "</body>\n";
}

}  // namespace

std::string readFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot open " + path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::string mjcfFromUrdf(const std::string& urdfXml, const std::map<std::string, double>& armature,
                         const Eigen::Vector3d& gravity) {
  const auto urdf = urdf::parseURDF(urdfXml);
  if (!urdf) throw std::runtime_error("urdfdom rejected the URDF");
  std::ostringstream out;
  out << std::setprecision(17);
  out << "<mujoco model=\"" << urdf->getName() << "\">\n"
      << "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "<option gravity=\"" << gravity.x() << ' ' << gravity.y() << ' ' << gravity.z() << "\"/>\n"
      << "<worldbody>\n";
  writeBody(out, *urdf, *urdf->getRoot(), nullptr, armature);
  out << "</worldbody>\n</mujoco>\n";
  return out.str();
}

MujocoReference::MujocoReference(const pab::model::Model& model, const std::string& urdfXml)
    : nv_(model.nv), q_(Eigen::VectorXd::Zero(model.nq)), v_(Eigen::VectorXd::Zero(model.nv)) {
  std::map<std::string, double> armature;
  for (const auto& joint : model.joints) armature[joint.name] = joint.rotorInertia;
  const std::string xml = mjcfFromUrdf(urdfXml, armature, model.gravity);

  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "reference.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo VFS full");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  m_ = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m_) throw std::runtime_error(std::string("MuJoCo rejected the MJCF: ") + error + "\n" + xml);
  d_ = mj_makeData(m_);
  if (m_->nv != model.nv) throw std::runtime_error("MuJoCo and PAB disagree on nv");

  dofOfV_.resize(static_cast<std::size_t>(model.nv));
  qposOfQ_.resize(static_cast<std::size_t>(model.nq));
  for (int i = 0; i < 6; ++i) dofOfV_[static_cast<std::size_t>(i)] = i;
  for (int i = 0; i < 7; ++i) qposOfQ_[static_cast<std::size_t>(i)] = i;
  for (const auto& joint : model.joints) {
    const int id = mj_name2id(m_, mjOBJ_JOINT, joint.name.c_str());
    if (id < 0) throw std::runtime_error("MuJoCo has no joint " + joint.name);
    dofOfV_[static_cast<std::size_t>(joint.vIndex)] = m_->jnt_dofadr[id];
    qposOfQ_[static_cast<std::size_t>(joint.qIndex)] = m_->jnt_qposadr[id];
  }
}

MujocoReference::~MujocoReference() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

Eigen::MatrixXd MujocoReference::velocityMap(const Eigen::VectorXd& q) const {
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(nv_, nv_);
  T.block<3, 3>(0, 0).setIdentity();
  T.block<3, 3>(3, 3) = R.transpose();
  for (int i = 6; i < nv_; ++i) T(mujocoDof(i), i) = 1.0;
  return T;
}

void MujocoReference::toMujoco(const Eigen::VectorXd& q, const Eigen::VectorXd& v, mjtNum* qpos,
                               mjtNum* qvel) const {
  for (std::size_t i = 0; i < qposOfQ_.size(); ++i) qpos[qposOfQ_[i]] = q[static_cast<long>(i)];
  Eigen::Map<Eigen::VectorXd>(qvel, nv_) = velocityMap(q) * v;
}

void MujocoReference::fromMujoco(const mjtNum* qpos, const mjtNum* qvel, Eigen::VectorXd& q,
                                 Eigen::VectorXd& v) const {
  q.resize(static_cast<long>(qposOfQ_.size()));
  for (std::size_t i = 0; i < qposOfQ_.size(); ++i) q[static_cast<long>(i)] = qpos[qposOfQ_[i]];
  // T is orthogonal (a rotation block and a permutation).
  v = velocityMap(q).transpose() * Eigen::Map<const Eigen::VectorXd>(qvel, nv_);
}

void MujocoReference::setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  q_ = q;
  v_ = v;
  toMujoco(q, v, d_->qpos, d_->qvel);
  mju_zero(d_->qacc, m_->nv);
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  mj_comVel(m_, d_);
}

Eigen::MatrixXd MujocoReference::massMatrix() {
  mj_crb(m_, d_);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(nv_, nv_);
  mj_fullM(m_, M.data(), d_->qM);
  const Eigen::MatrixXd T = velocityMap(q_);
  return T.transpose() * M * T;
}

Eigen::VectorXd MujocoReference::biasForces() {
  Eigen::VectorXd tau(nv_);
  mj_rne(m_, d_, 0, tau.data());
  return velocityMap(q_).transpose() * tau;
}

Eigen::VectorXd MujocoReference::gravityForces() {
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv_);
  toMujoco(q_, zero, d_->qpos, d_->qvel);
  mj_comVel(m_, d_);
  Eigen::VectorXd tau(nv_);
  mj_rne(m_, d_, 0, tau.data());
  setState(q_, v_);
  return velocityMap(q_).transpose() * tau;
}

int MujocoReference::site(const std::string& link) const {
  const int id = mj_name2id(m_, mjOBJ_SITE, link.c_str());
  if (id < 0) throw std::runtime_error("MuJoCo has no site " + link);
  return id;
}

Eigen::Vector3d MujocoReference::framePosition(const std::string& link) const {
  return Eigen::Map<const Eigen::Vector3d>(d_->site_xpos + 3 * site(link));
}

Eigen::MatrixXd MujocoReference::pointJacobian(const std::string& link,
                                               const Eigen::Vector3d& pointInLink) {
  const int id = site(link);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d_->site_xmat + 9 * id);
  const Eigen::Vector3d point = framePosition(link) + R * pointInLink;
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, nv_);
  mj_jac(m_, d_, jacp.data(), nullptr, point.data(), m_->site_bodyid[id]);
  return jacp * velocityMap(q_);
}

Eigen::MatrixXd MujocoReference::frameJacobian(const std::string& link) {
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, nv_), jacr(3, nv_);
  mj_jacSite(m_, d_, jacp.data(), jacr.data(), site(link));
  Eigen::MatrixXd J(6, nv_);
  J << jacp, jacr;
  return J * velocityMap(q_);
}

Eigen::Matrix<double, 6, 1> MujocoReference::frameJdotV(const std::string& link) {
  // Classical acceleration at qacc = 0 without gravity: cacc from
  // mj_rnePostConstraint, read by mj_objectAcceleration ([rot; lin]). With
  // dv/dt = 0 in PAB's coordinates, d(qvel)/dt = dT/dt v = 0 as well
  // (d(R^T)/dt omega_world = -omega_body x omega_body = 0), so qacc = 0 matches.
  const mjtNum savedGravity[3] = {m_->opt.gravity[0], m_->opt.gravity[1], m_->opt.gravity[2]};
  mju_zero3(m_->opt.gravity);
  mju_zero(d_->qacc, m_->nv);
  mj_rnePostConstraint(m_, d_);
  mjtNum acc[6];
  mj_objectAcceleration(m_, d_, mjOBJ_SITE, site(link), acc, 0);
  mju_copy3(m_->opt.gravity, savedGravity);
  Eigen::Matrix<double, 6, 1> out;
  out << acc[3], acc[4], acc[5], acc[0], acc[1], acc[2];
  return out;
}

Eigen::Vector3d MujocoReference::com() const {
  return Eigen::Map<const Eigen::Vector3d>(d_->subtree_com + 3);  // body 1: the root link's subtree
}

Eigen::Vector3d MujocoReference::centroidalAngularMomentum() {
  mj_subtreeVel(m_, d_);
  return Eigen::Map<const Eigen::Vector3d>(d_->subtree_angmom + 3);  // body 1, about its subtree's CoM
}

Eigen::MatrixXd MujocoReference::comJacobian() {
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, nv_);
  mj_jacSubtreeCom(m_, d_, jacp.data(), 1);
  return jacp * velocityMap(q_);
}

}  // namespace pab::test
