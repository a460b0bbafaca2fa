#pragma once
// The stance catalogue of issue 5: feasible contact sets with a start guess each,
// and infeasible ones.
#include <string>
#include <vector>

#include "posture_fixture.hpp"

namespace stance::testing {

struct CatalogueEntry {
  std::string name;
  std::vector<std::pair<std::string, std::string>> contacts;  // robot surface, environment surface
  Eigen::VectorXd start;
  bool glass = false;
  bool feasible = true;
  bool firstContactFixed = false;  // held where the start posture puts it
};

// Half-sitting moved to (x, y, z) and turned by yaw.
inline Eigen::VectorXd halfSittingAt(double x, double y, double z, double yaw = 0.0) {
  Eigen::VectorXd q = hrp2c().postures.at("half_sitting");
  q[0] = x;
  q[1] = y;
  q[2] = z;
  const Quaternion r(Eigen::AngleAxisd(yaw, Vector3::UnitZ()));
  q.segment<4>(3) << r.x(), r.y(), r.z(), r.w();
  return q;
}

// The request of an entry: its contacts (the first one fixed when asked), the glass task.
inline PostureRequest catalogueRequest(const Scene& scene, const CatalogueEntry& entry) {
  PostureRequest request;
  for (const auto& [robot, env] : entry.contacts) request.contacts.push_back(contact(scene, robot, env));
  if (entry.glass) request.tasks.push_back(makeKeepAxisVerticalTask(*scene.robot, "glass"));
  if (entry.firstContactFixed) {
    kinematics::Data data(scene.robot->model);
    kinematics::forwardKinematics(scene.robot->model, data, entry.start);
    Contact& first = request.contacts.front();
    first.fixed = true;
    first.worldFromRobotSurface =
        kinematics::frameTransform(scene.robot->model, data, scene.robot->surfaces[first.robotSurface].frame);
  }
  request.start = entry.start;
  return request;
}

inline std::vector<CatalogueEntry> postureCatalogue() {
  const double h = 0.6487;
  std::vector<CatalogueEntry> base = {
      {"both_feet", {{"r_sole", "floor"}, {"l_sole", "floor"}}, halfSittingAt(0, 0, h), false, true},
      {"one_foot", {{"l_sole", "floor"}}, halfSittingAt(0, 0, h), false, true},
      {"hand_on_table", {{"r_sole", "floor"}, {"l_sole", "floor"}, {"l_palm", "table"}}, halfSittingAt(0.15, 0, h), false, true},
      {"kneeling", {{"r_knee", "floor"}, {"l_sole", "floor"}}, halfSittingAt(-1.0, 0, 0.45), false, true},
      {"four_legged", {{"r_knee", "floor"}, {"l_knee", "floor"}, {"r_palm", "floor"}, {"l_palm", "floor"}},
       halfSittingAt(-1.0, -1.0, 0.40), false, true},
      {"sitting", {{"r_thigh", "chair"}, {"l_thigh", "chair"}, {"r_sole", "floor"}, {"l_sole", "floor"}},
       halfSittingAt(-0.2, 0, 0.5), false, true},
  };
  std::vector<CatalogueEntry> all;
  for (const CatalogueEntry& e : base) {
    all.push_back(e);
    CatalogueEntry withGlass = e;
    withGlass.name += "_glass";
    withGlass.glass = true;
    all.push_back(withGlass);
  }
  all.push_back({"hand_on_far_table", {{"r_sole", "floor"}, {"l_sole", "floor"}, {"r_palm", "far_table"}},
                 halfSittingAt(0, 0, h), false, false, true});
  all.push_back({"feet_two_metres_apart", {{"r_sole", "floor"}, {"l_sole", "far_step"}}, halfSittingAt(0, 0, h), false,
                 false, true});
  return all;
}

}  // namespace stance::testing
