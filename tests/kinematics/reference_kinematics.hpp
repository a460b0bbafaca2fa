#pragma once
// An independent reference for the kinematics tests: link poses and centre of mass
// composed directly from urdfdom's tree, without stance's merging or specialisations.
#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <map>
#include <string>

#include "stance/kinematics/model.hpp"

namespace stance::testing {

inline Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

inline std::map<std::string, Eigen::Isometry3d> referenceLinkPoses(const std::string& path,
    const kinematics::Model& model, const Eigen::VectorXd& q) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(path);
  std::map<std::string, Eigen::Isometry3d> poses;
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  root.translation() = q.head<3>();
  root.linear() = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).toRotationMatrix();
  std::function<void(const urdf::Link&, const Eigen::Isometry3d&)> walk =
      [&](const urdf::Link& link, const Eigen::Isometry3d& world) {
        poses[link.name] = world;
        for (const auto& joint : link.child_joints) {
          Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
          const Eigen::Vector3d axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
          if (joint->type != urdf::Joint::FIXED) {
            const double value = q[model.qIndex[model.jointIndexOrThrow(joint->name)]];
            if (joint->type == urdf::Joint::PRISMATIC) {
              motion.translation() = axis * value;
            } else {
              motion.linear() = Eigen::AngleAxisd(value, axis).toRotationMatrix();
            }
          }
          walk(*urdf->getLink(joint->child_link_name),
               world * toIsometry(joint->parent_to_joint_origin_transform) * motion);
        }
      };
  walk(*urdf->getRoot(), root);
  return poses;
}

// Centre of mass as the mass-weighted mean of every URDF link's inertial origin.
inline Eigen::Vector3d referenceCenterOfMass(const std::string& path, const kinematics::Model& model,
                                             const Eigen::VectorXd& q) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(path);
  const auto poses = referenceLinkPoses(path, model, q);
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (const auto& [name, pose] : poses) {
    const auto link = urdf->getLink(name);
    if (!link->inertial) continue;
    moment += link->inertial->mass * (pose * toIsometry(link->inertial->origin)).translation();
    mass += link->inertial->mass;
  }
  return moment / mass;
}

}  // namespace stance::testing
