#pragma once
/// @file
/// Builds a kinematics::Model from a URDF file through urdfdom.
///
/// The URDF's root link becomes body 0 (free-flyer by default). Fixed joints are
/// merged: the child link's inertia moves into its parent body and the link stays
/// reachable as a frame of the same name. Joint order in q is depth-first from the
/// root, siblings in urdfdom's order (sorted by joint name, as Pinocchio does).
/// Revolute, continuous and prismatic joints are supported; floating and planar
/// joints inside the tree and mimic joints are rejected.
#include <stdexcept>
#include <string>

#include "stance/kinematics/model.hpp"

namespace stance::kinematics {

/// Thrown for any malformed or unsupported robot description. what() names the
/// file, the element and what was expected.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct UrdfOptions {
  RootJoint root = RootJoint::FreeFlyer;
  /// A joint axis whose norm differs from 1 by more than this is an error rather
  /// than silently normalised (URDF requires unit axes; small rounding is accepted).
  double axisNormTolerance = 1e-3;
};

Model loadUrdfFile(const std::string& path, const UrdfOptions& options = {});
/// sourceName is used in error messages in place of a file name.
Model loadUrdfString(const std::string& xml, const std::string& sourceName,
                     const UrdfOptions& options = {});

}  // namespace stance::kinematics
