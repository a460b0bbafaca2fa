#pragma once
// The collision part of a robot sidecar, read from its parsed document: shared by
// loadRobot (which parses the file once) and loadCollisionModel.
#include "stance/collision/collision_model.hpp"
#include "yaml_reader.hpp"

namespace stance::formats {

collision::CollisionModel readCollisionModel(const kinematics::Model& model, const YAML::Node& root,
                                             const detail::YamlReader& in);

}  // namespace stance::formats
