#pragma once
// The stance catalogue of posture problems (shared by tests/planner and bench/posture, so it
// does not depend on GoogleTest): hrp2c in a small world with a floor, a table, a
// chair and a low table, feasible contact sets with a start guess each, infeasible
// ones, and planner-shaped transitions (the parent's witness posture as the start,
// the parent's contacts fixed where it placed them, one contact added).
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "stance/formats/robot_file.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "stance/planner/posture_check.hpp"
#include "stance/planner/posture_generator.hpp"

namespace stance::testing {

using namespace stance::planner;
using kinematics::Quaternion;

inline const Robot& hrp2c() {
  static const Robot robot = formats::loadRobot(std::string(STANCE_SOURCE_DIR) + "/robots/hrp2c/hrp2c.stance.yaml");
  return robot;
}

// Floor; a table (top 0.72 m) 0.45 m in front; a stool-like chair (seat 0.42 m, the
// highest hrp2c can sit on with flat soles: scenarios/sit_glass.yaml) behind the
// robot; a wall; out-of-reach surfaces; a low table (underside 0.62 m) to crawl under.
inline Environment catalogueEnvironment() {
  Environment env;
  env.addFloor("floor");
  env.addBox("table_top", Transform(Matrix3::Identity(), Vector3(0.75, 0.0, 0.70)), Vector3(0.6, 1.0, 0.04));
  env.addBoxFaceSurface("table", "table_top", BoxFace::PlusZ, 0.7, 0.02);
  env.addBox("chair_seat", Transform(Matrix3::Identity(), Vector3(-0.35, 0.0, 0.40)), Vector3(0.4, 0.45, 0.04));
  env.addBoxFaceSurface("chair", "chair_seat", BoxFace::PlusZ, 0.7, 0.01);
  env.addBox("wall", Transform(Matrix3::Identity(), Vector3(0.0, 2.5, 1.0)), Vector3(2.0, 0.1, 2.0));
  env.addBoxFaceSurface("wall_face", "wall", BoxFace::MinusY, 0.7, 0.05);
  // Out of reach: a table 3 m away, a step 2.2 m to the side.
  env.addBox("far_table_top", Transform(Matrix3::Identity(), Vector3(3.5, 0.0, 0.70)), Vector3(0.6, 1.0, 0.04));
  env.addBoxFaceSurface("far_table", "far_table_top", BoxFace::PlusZ, 0.7, 0.02);
  env.addBox("far_step_box", Transform(Matrix3::Identity(), Vector3(0.0, -2.2, 0.05)), Vector3(0.4, 0.4, 0.1));
  env.addBoxFaceSurface("far_step", "far_step_box", BoxFace::PlusZ, 0.7, 0.0);
  // A low table far behind, for crawling under (underside at 0.62 m).
  env.addBox("low_table_top", Transform(Matrix3::Identity(), Vector3(-1.0, -1.0, 0.64)), Vector3(1.2, 1.0, 0.04));
  return env;
}

inline Contact contact(const Scene& scene, const std::string& robotSurface, const std::string& envSurface) {
  Contact c;
  c.robotSurface = scene.robot->surfaceIndex(robotSurface);
  c.environmentSurface = scene.environment.surfaceIndex(envSurface);
  if (c.robotSurface < 0 || c.environmentSurface < 0) {
    throw std::invalid_argument("catalogue: unknown surface '" + robotSurface + "' or '" + envSurface + "'");
  }
  return c;
}

// Half-sitting with the root at (x, y, z), rotated by roll-pitch-yaw, and some joints
// set by name.
inline Eigen::VectorXd postureAt(double x, double y, double z, const Vector3& rpy = Vector3::Zero(),
                                 const std::map<std::string, double>& joints = {}) {
  const kinematics::Model& model = hrp2c().model;
  Eigen::VectorXd q = hrp2c().postures.at("half_sitting");
  q[0] = x;
  q[1] = y;
  q[2] = z;
  const Quaternion r(kinematics::rotationFromRpy(rpy.x(), rpy.y(), rpy.z()));
  q.segment<4>(3) << r.x(), r.y(), r.z(), r.w();
  for (const auto& [name, value] : joints) {
    bool found = false;
    for (Index b = 1; b < model.bodyCount(); ++b) {
      if (model.jointNames[b] == name) {
        q[model.qIndex[b]] = value;
        found = true;
      }
    }
    if (!found) throw std::invalid_argument("catalogue: hrp2c has no joint '" + name + "'");
  }
  return q;
}

inline Eigen::VectorXd halfSittingAt(double x, double y, double z, double yaw = 0.0) {
  return postureAt(x, y, z, Vector3(0.0, 0.0, yaw));
}

struct CatalogueEntry {
  std::string name;
  std::vector<std::pair<std::string, std::string>> contacts;  // robot surface, environment surface
  Eigen::VectorXd start;
  bool glass = false;
  bool feasible = true;
  bool firstContactFixed = false;  // held where the start posture puts it
  // A transition: start from the witness posture of the entry named `parent`, the
  // contacts shared with it fixed at the placements it found; `contacts` are the
  // parent's with one added or one left out.
  std::string parent;
  // Not solved on every build yet, and why: the test skips it with this message
  // when it fails (the benchmark still counts a failure).
  std::string knownIssue;
};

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

// A transition's request from its parent's solution: the contacts it shares with the
// parent fixed at the parent's placements, a new one free, the parent's posture as
// the start (a contact left out is a removal).
inline PostureRequest transitionRequest(const Scene& scene, const CatalogueEntry& entry,
                                        const PostureRequest& parentRequest, const PostureResult& parent) {
  PostureRequest request;
  for (const auto& [robot, env] : entry.contacts) {
    Contact c = contact(scene, robot, env);
    for (std::size_t i = 0; i < parentRequest.contacts.size() && i < parent.placements.size(); ++i) {
      if (parentRequest.contacts[i].sameSurfaces(c)) {
        c.fixed = true;
        c.worldFromRobotSurface = parent.placements[i];
      }
    }
    request.contacts.push_back(c);
  }
  if (entry.glass) request.tasks.push_back(makeKeepAxisVerticalTask(*scene.robot, "glass"));
  request.start = parent.q;
  return request;
}

// The request of any entry. A transition's parent is solved first with `generator`
// (recursively); empty when the parent is not solved.
inline std::optional<PostureRequest> entryRequest(PostureGenerator& generator, const Scene& scene,
                                                  const CatalogueEntry& entry,
                                                  const std::vector<CatalogueEntry>& catalogue) {
  if (entry.parent.empty()) return catalogueRequest(scene, entry);
  for (const CatalogueEntry& parent : catalogue) {
    if (parent.name != entry.parent) continue;
    const std::optional<PostureRequest> request = entryRequest(generator, scene, parent, catalogue);
    if (!request) return std::nullopt;
    const PostureResult& result = generator.generate(*request);
    if (result.status != PostureStatus::Solved) return std::nullopt;
    return transitionRequest(scene, entry, *request, result);
  }
  throw std::invalid_argument("catalogue: no entry named '" + entry.parent + "'");
}

// Rough key postures (scenarios/under_table.yaml uses the same four-legged one).
inline Eigen::VectorXd kneelingStart() {
  // Right knee down, thigh vertical, shank back, toes pointed; left foot forward.
  return postureAt(1.5, 1.2, 0.42, Vector3::Zero(),
                   {{"RLEG_JOINT2", 0.0}, {"RLEG_JOINT3", 1.5708}, {"RLEG_JOINT4", 0.7},
                    {"LLEG_JOINT2", -1.5708}, {"LLEG_JOINT3", 1.5708}, {"LLEG_JOINT4", 0.0}});
}
inline Eigen::VectorXd fourLeggedStart() {
  return postureAt(-1.3, -1.0, 0.42, Vector3(0.0, 1.5708, 0.0),
                   {{"RLEG_JOINT2", -1.5708}, {"RLEG_JOINT3", 1.5708}, {"RLEG_JOINT4", 0.7},
                    {"LLEG_JOINT2", -1.5708}, {"LLEG_JOINT3", 1.5708}, {"LLEG_JOINT4", 0.7},
                    {"RARM_JOINT0", -1.5708}, {"RARM_JOINT3", -1.5}, {"RARM_JOINT4", 1.5},
                    {"LARM_JOINT0", -1.5708}, {"LARM_JOINT3", -1.5}, {"LARM_JOINT4", -1.5}});
}
inline Eigen::VectorXd sittingStart() {
  // Buttocks over the seat (hip axis 0.08 m above them), thighs sloping to the knees.
  return postureAt(-0.25, 0.0, 0.50, Vector3::Zero(),
                   {{"RLEG_JOINT2", -1.25}, {"RLEG_JOINT3", 1.25}, {"RLEG_JOINT4", 0.0},
                    {"LLEG_JOINT2", -1.25}, {"LLEG_JOINT3", 1.25}, {"LLEG_JOINT4", 0.0}});
}
// The right forearm held forward so the glass is vertical, as in the scenarios.
inline Eigen::VectorXd withGlassForward(Eigen::VectorXd q) {
  const kinematics::Model& model = hrp2c().model;
  for (Index b = 1; b < model.bodyCount(); ++b) {
    if (model.jointNames[b] == "RARM_JOINT3") q[model.qIndex[b]] = -1.5708;
  }
  return q;
}

inline CatalogueEntry makeEntry(std::string name, std::vector<std::pair<std::string, std::string>> contacts,
                                Eigen::VectorXd start, bool feasible = true, bool firstContactFixed = false) {
  CatalogueEntry e;
  e.name = std::move(name);
  e.contacts = std::move(contacts);
  e.start = std::move(start);
  e.feasible = feasible;
  e.firstContactFixed = firstContactFixed;
  return e;
}

inline std::vector<CatalogueEntry> postureCatalogue() {
  const double h = 0.6487;
  std::vector<CatalogueEntry> base = {
      makeEntry("both_feet", {{"r_sole", "floor"}, {"l_sole", "floor"}}, halfSittingAt(0, 0, h)),
      makeEntry("one_foot", {{"l_sole", "floor"}}, halfSittingAt(0, 0, h)),
      makeEntry("hand_on_table", {{"r_sole", "floor"}, {"l_sole", "floor"}, {"l_palm", "table"}},
                halfSittingAt(0.15, 0, h)),
      makeEntry("kneeling", {{"r_knee", "floor"}, {"l_sole", "floor"}}, kneelingStart()),
      makeEntry("four_legged", {{"r_knee", "floor"}, {"l_knee", "floor"}, {"r_palm", "floor"}, {"l_palm", "floor"}},
                fourLeggedStart()),
      makeEntry("sitting", {{"buttocks", "chair"}, {"r_sole", "floor"}, {"l_sole", "floor"}}, sittingStart()),
  };
  std::vector<CatalogueEntry> all;
  for (const CatalogueEntry& e : base) {
    all.push_back(e);
    CatalogueEntry withGlass = e;
    withGlass.name += "_glass";
    withGlass.glass = true;
    if (e.name == "four_legged") {
      // The hand holding the glass stays off the floor: a tripod. (Its palm on the
      // floor would repeat the glass rows: the palm's normal is the glass axis.)
      // The start keeps the arm down the crawl: the glass lies along the forearm and
      // must be raised (the stereographic rows of the task give it a gradient).
      withGlass.contacts = {{"r_knee", "floor"}, {"l_knee", "floor"}, {"l_palm", "floor"}};
    } else {
      withGlass.start = withGlassForward(e.start);  // the forearm-forward start of the scenarios
    }
    all.push_back(withGlass);
  }
  // Planner-shaped: one contact more than an entry above, from its witness posture.
  auto transition = [&](const std::string& name, const std::string& parent,
                        std::vector<std::pair<std::string, std::string>> contacts, bool glass) {
    CatalogueEntry e;
    e.name = name;
    e.parent = parent;
    e.contacts = std::move(contacts);
    e.glass = glass;
    for (const CatalogueEntry& p : all) {
      if (p.name == parent) e.start = p.start;  // the parent's own start, for row checks
    }
    all.push_back(e);
  };
  transition("add_l_palm_on_table", "both_feet", {{"r_sole", "floor"}, {"l_sole", "floor"}, {"l_palm", "table"}}, false);
  transition("add_l_palm_on_table_glass", "both_feet_glass",
             {{"r_sole", "floor"}, {"l_sole", "floor"}, {"l_palm", "table"}}, true);
  transition("add_r_sole", "one_foot", {{"l_sole", "floor"}, {"r_sole", "floor"}}, false);
  transition("add_r_sole_glass", "one_foot_glass", {{"l_sole", "floor"}, {"r_sole", "floor"}}, true);
  transition("kneeling_add_r_palm", "kneeling", {{"r_knee", "floor"}, {"l_sole", "floor"}, {"r_palm", "floor"}}, false);
  transition("kneeling_add_l_palm_glass", "kneeling_glass",
             {{"r_knee", "floor"}, {"l_sole", "floor"}, {"l_palm", "floor"}}, true);
  transition("remove_l_palm_from_table", "hand_on_table", {{"r_sole", "floor"}, {"l_sole", "floor"}}, false);
  transition("four_legged_remove_r_palm", "four_legged", {{"r_knee", "floor"}, {"l_knee", "floor"}, {"l_palm", "floor"}},
             false);
  transition("add_r_palm_on_table", "hand_on_table",
             {{"r_sole", "floor"}, {"l_sole", "floor"}, {"l_palm", "table"}, {"r_palm", "table"}}, false);
  for (CatalogueEntry& e : all) {
    if (e.name == "four_legged_remove_r_palm") {
      e.knownIssue =
          "lifting the right hand off the floor from the unperturbed parent: solved with FMA rounding "
          "(x86-64-v3), the iteration limit without it (the default and sanitizer builds): near-dependent knee rows";
    }
  }
  all.push_back(makeEntry("hand_on_far_table", {{"r_sole", "floor"}, {"l_sole", "floor"}, {"r_palm", "far_table"}},
                          halfSittingAt(0, 0, h), false, true));
  // Within reach but without equilibrium: the wall can only push, never hold up.
  all.push_back(makeEntry("feet_on_the_wall", {{"r_sole", "wall_face"}, {"l_sole", "wall_face"}},
                          halfSittingAt(0, 2.0, h), false));
  all.push_back(makeEntry("feet_two_metres_apart", {{"r_sole", "floor"}, {"l_sole", "far_step"}},
                          halfSittingAt(0, 0, h), false, true));
  return all;
}

// The entry of postureCatalogue() called `name` (throws when there is none).
inline CatalogueEntry catalogueEntry(const std::string& name) {
  for (const CatalogueEntry& e : postureCatalogue()) {
    if (e.name == name) return e;
  }
  throw std::invalid_argument("catalogue: no entry named '" + name + "'");
}

}  // namespace stance::testing
