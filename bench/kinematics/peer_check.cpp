#include "peer_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "kdl_peer.hpp"
#include "mujoco_peer.hpp"
#include "stance/kinematics/kinematics.hpp"

namespace stance::bench {
namespace {

namespace kin = stance::kinematics;

// Collects the largest difference per quantity and peer.
class Comparison {
 public:
  void add(const std::string& what, double difference) {
    for (auto& [name, worst] : worst_)
      if (name == what) {
        worst = std::max(worst, difference);
        return;
      }
    worst_.push_back({what, difference});
  }
  PeerCheck result(double tolerance) const {
    PeerCheck check{true, {}};
    std::ostringstream out;
    for (const auto& [name, worst] : worst_) {
      const bool agrees = worst <= tolerance;  // false for NaN too
      check.agree = check.agree && agrees;
      out << "  " << name << ": " << worst << (agrees ? "" : "  > tolerance") << "\n";
    }
    check.report = out.str();
    return check;
  }

 private:
  std::vector<std::pair<std::string, double>> worst_;
};

}  // namespace

PeerCheck checkPeersAgree(double tolerance) {
  const BenchSetup& s = benchSetup();
  const kin::Model& model = s.model;
  kin::Data data(model);
  MujocoPeer mujoco(s);
  KdlPeer kdl(s);
  const kin::Index foot = model.frameIndexOrThrow(kFootFrame);
  const int kdlFootSegment = kdl.segmentIndexOf(kFootFrame);
  kin::Matrix6X footJacobian(6, model.nv);
  kin::Matrix3X comJacobian(3, model.nv);
  std::vector<mjtNum> mujocoJacp(3 * model.nv), mujocoCom(3 * model.nv);
  KDL::Jacobian kdlFootJacobian(kdl.jointCount());
  Eigen::Matrix3Xd kdlCom(3, kdl.jointCount());
  Comparison c;

  for (int k = 0; k < kConfigurationCount; ++k) {
    kin::forwardKinematics(model, data, s.configurations[k]);
    const kin::Vector3 footPosition = kin::frameTransform(model, data, foot).translation;
    kin::frameJacobian(model, data, foot, footJacobian);
    const kin::Vector3 com = kin::centerOfMass(model, data);
    kin::centerOfMassJacobian(model, data, comJacobian);

    mujoco.setConfiguration(k);
    mj_kinematics(mujoco.model(), mujoco.data());
    mj_comPos(mujoco.model(), mujoco.data());
    mjtNum mujocoFoot[3];
    mujoco.footPosition(mujocoFoot);
    mj_jac(mujoco.model(), mujoco.data(), mujocoJacp.data(), nullptr, mujocoFoot, mujoco.footBody());
    mj_jacSubtreeCom(mujoco.model(), mujoco.data(), mujocoCom.data(), 0);
    const mjtNum* mujocoTotalCom = mujoco.data()->subtree_com;  // world body: the whole robot

    kdl.forwardKinematics(kdl.configuration(k));
    kdl.segmentJacobian(kdl.configuration(k), kFootFrame, kdlFootJacobian);
    const KDL::Vector kdlCenter = kdl.centerOfMass();
    kdl.centerOfMassJacobian(kdlCom);
    const KDL::Vector kdlFoot = kdl.worldFromSegment(kdlFootSegment).p;

    for (int i = 0; i < 3; ++i) {
      c.add("foot position, MuJoCo", std::abs(footPosition[i] - mujocoFoot[i]));
      c.add("foot position, KDL", std::abs(footPosition[i] - kdlFoot(i)));
      c.add("CoM, MuJoCo", std::abs(com[i] - mujocoTotalCom[i]));
      c.add("CoM, KDL", std::abs(com[i] - kdlCenter(i)));
    }
    // Joint columns only: the free-flyer's columns use another basis in each library.
    for (kin::Index b = 1; b < model.bodyCount(); ++b) {
      const int v = model.vIndex[b];
      const int mv = mujoco.dofOf(model.jointNames[b]);
      const int kv = kdl.jointIndexOf(model.jointNames[b]);
      for (int i = 0; i < 3; ++i) {
        c.add("foot Jacobian, MuJoCo", std::abs(footJacobian(i, v) - mujocoJacp[i * model.nv + mv]));
        c.add("foot Jacobian, KDL", std::abs(footJacobian(i, v) - kdlFootJacobian(i, kv)));
        c.add("foot angular Jacobian, KDL", std::abs(footJacobian(3 + i, v) - kdlFootJacobian(3 + i, kv)));
        c.add("CoM Jacobian, MuJoCo", std::abs(comJacobian(i, v) - mujocoCom[i * model.nv + mv]));
        c.add("CoM Jacobian, KDL", std::abs(comJacobian(i, v) - kdlCom(i, kv)));
      }
    }
  }
  return c.result(tolerance);
}

}  // namespace stance::bench
