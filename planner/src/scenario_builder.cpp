#include "stance/planner/scenario_builder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "stance/kinematics/kinematics.hpp"
#include "stance/planner/detail/polygon.hpp"
#include "stance/planner/detail/start_contact.hpp"

namespace stance::planner {
namespace {

// How well the start posture must hold its contacts: a posture written by hand or
// rounded to a few digits still counts; one a centimetre off does not.
constexpr double kStartContactDistance = 5e-3;  // m
constexpr double kStartContactAngle = 0.05;     // rad between the normals

template <typename Names>
std::string listed(const Names& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

namespace detail {

std::string placeStartContact(const Robot& robot, const Environment& environment, const kinematics::Data& data,
                              Contact& c) {
  const RobotSurface& rs = robot.surfaces[c.robotSurface];
  const EnvironmentSurface& es = environment.surfaces()[c.environmentSurface];
  c.fixed = true;
  c.worldFromRobotSurface = kinematics::frameTransform(robot.model, data, rs.frame);
  const double cosine = -c.worldFromRobotSurface.rotation.col(2).dot(es.normal());
  double offPlane = 0.0, outside = -kinematics::kInfinity;
  for (const Vector2& vertex : rs.polygon) {
    const Vector3 local = es.worldFromSurface.actInverse(c.worldFromRobotSurface.act(Vector3(vertex.x(), vertex.y(), 0)));
    offPlane = std::max(offPlane, std::abs(local.z()));
    outside = std::max(outside, signedDistanceToConvexPolygon(es.polygon, local.head<2>()));
  }
  if (cosine >= std::cos(kStartContactAngle) && offPlane <= kStartContactDistance && outside <= kStartContactDistance)
    return "";
  std::ostringstream what;
  what << "robot surface '" << rs.name << "' lying on '" << es.name << "' in the start posture, but it is " << offPlane
       << " m off the plane, " << std::max(0.0, outside) << " m outside the polygon and its normal "
       << std::acos(std::clamp(cosine, -1.0, 1.0)) << " rad from the opposed normal";
  return what.str();
}

}  // namespace detail

ScenarioBuilder::ScenarioBuilder(Robot robot, Environment environment, std::string name) {
  scenario_.name = std::move(name);
  scenario_.robot = std::make_unique<Robot>(std::move(robot));
  scenario_.scene = makeScene(*scenario_.robot, std::move(environment));
}

int ScenarioBuilder::robotSurface(const std::string& name, const std::string& field) const {
  const int index = scenario_.robot->surfaceIndex(name);
  if (index < 0) {
    std::vector<std::string> names;
    for (const RobotSurface& s : scenario_.robot->surfaces) names.push_back(s.name);
    throw std::invalid_argument(scenario_.name + ": " + field + ": expected a contact surface of robot '" +
                                scenario_.robot->name + "' (" + listed(names) + "), got '" + name + "'");
  }
  return index;
}

int ScenarioBuilder::environmentSurface(const std::string& name, const std::string& field) const {
  const int index = scenario_.scene.environment.surfaceIndex(name);
  if (index < 0) {
    std::vector<std::string> names;
    for (const EnvironmentSurface& s : scenario_.scene.environment.surfaces()) names.push_back(s.name);
    throw std::invalid_argument(scenario_.name + ": " + field + ": expected an environment surface (" + listed(names) +
                                "), got '" + name + "'");
  }
  return index;
}

Index ScenarioBuilder::frame(const std::string& name, const std::string& field) const {
  const Index index = scenario_.robot->model.frameIndex(name);
  if (index == kinematics::kNoIndex)
    throw std::invalid_argument(scenario_.name + ": " + field + ": expected a frame of robot '" +
                                scenario_.robot->name + "', got '" + name + "'");
  return index;
}

ScenarioBuilder& ScenarioBuilder::start(const Eigen::VectorXd& q, const std::vector<SurfacePair>& contacts) {
  const kinematics::Model& model = scenario_.robot->model;
  if (q.size() != model.nq || !q.allFinite())
    throw std::invalid_argument(scenario_.name + ": start.posture: expected " + std::to_string(model.nq) +
                                " finite values (the robot's configuration), got " + std::to_string(q.size()));
  if (contacts.empty()) throw std::invalid_argument(scenario_.name + ": start_contacts: expected at least one contact");
  kinematics::Data data(model);
  kinematics::forwardKinematics(model, data, q);
  ContactSet placed;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string field = "start_contacts[" + std::to_string(i) + "]";
    Contact c;
    c.robotSurface = robotSurface(contacts[i].first, field);
    c.environmentSurface = environmentSurface(contacts[i].second, field);
    if (const std::string wrong = detail::placeStartContact(*scenario_.robot, scenario_.scene.environment, data, c);
        !wrong.empty())
      throw std::invalid_argument(scenario_.name + ": " + field + ": expected " + wrong);
    placed.push_back(c);
  }
  scenario_.startPosture = q;
  scenario_.startContacts = std::move(placed);
  started_ = true;
  return *this;
}

ScenarioBuilder& ScenarioBuilder::guide(std::vector<Eigen::VectorXd> keyPostures) {
  scenario_.guide = std::move(keyPostures);
  guideGiven_ = true;
  return *this;
}

ScenarioBuilder& ScenarioBuilder::goalContacts(const std::vector<SurfacePair>& contacts) {
  scenario_.end.goalContacts.clear();
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string field = "goal.contacts[" + std::to_string(i) + "]";
    Contact c;
    c.robotSurface = robotSurface(contacts[i].first, field);
    c.environmentSurface = environmentSurface(contacts[i].second, field);
    scenario_.end.goalContacts.push_back(c);
  }
  return *this;
}

ScenarioBuilder& ScenarioBuilder::goalRegion(const std::string& frameName, const Vector3& min, const Vector3& max) {
  scenario_.end.frameIndex = frame(frameName, "goal.frame");
  scenario_.end.frame = frameName;
  scenario_.end.regionMin = min;
  scenario_.end.regionMax = max;
  return *this;
}

ScenarioBuilder& ScenarioBuilder::candidates(const std::vector<std::string>& robotSurfaces,
                                             const std::vector<std::string>& environmentSurfaces) {
  std::vector<int> rs, es;
  for (std::size_t i = 0; i < robotSurfaces.size(); ++i)
    rs.push_back(robotSurface(robotSurfaces[i], "candidates.robot_surfaces[" + std::to_string(i) + "]"));
  for (std::size_t i = 0; i < environmentSurfaces.size(); ++i)
    es.push_back(environmentSurface(environmentSurfaces[i], "candidates.environment_surfaces[" + std::to_string(i) + "]"));
  if (rs.empty())
    for (int i = 0; i < static_cast<int>(scenario_.robot->surfaces.size()); ++i) rs.push_back(i);
  if (es.empty())
    for (int i = 0; i < static_cast<int>(scenario_.scene.environment.surfaces().size()); ++i) es.push_back(i);
  scenario_.candidates.clear();
  for (int r : rs)
    for (int e : es) scenario_.candidates.push_back({r, e});
  candidatesGiven_ = true;
  return *this;
}

ScenarioBuilder& ScenarioBuilder::candidatePairs(const std::vector<SurfacePair>& pairs) {
  scenario_.candidates.clear();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::string field = "candidates.pairs[" + std::to_string(i) + "]";
    scenario_.candidates.push_back({robotSurface(pairs[i].first, field), environmentSurface(pairs[i].second, field)});
  }
  candidatesGiven_ = true;
  return *this;
}

ScenarioBuilder& ScenarioBuilder::notAlone(const std::vector<std::string>& robotSurfaces) {
  scenario_.notAlone.clear();
  for (std::size_t i = 0; i < robotSurfaces.size(); ++i)
    scenario_.notAlone.push_back(robotSurface(robotSurfaces[i], "candidates.not_alone[" + std::to_string(i) + "]"));
  return *this;
}

ScenarioBuilder& ScenarioBuilder::task(std::shared_ptr<const Task> task) {
  if (!task) throw std::invalid_argument(scenario_.name + ": tasks: expected a task, got none");
  scenario_.tasks.push_back(std::move(task));
  return *this;
}

ScenarioBuilder& ScenarioBuilder::bodyField(const std::string& frameName, double lambda, double progressGain) {
  BodyField field;
  field.frame = frameName;
  field.frameIndex = frame(frameName, "potential.body_fields[" + std::to_string(scenario_.potential.bodyFields.size()) + "].frame");
  field.lambda = lambda;
  field.progressGain = progressGain;
  scenario_.potential.bodyFields.push_back(field);
  return *this;
}

Scenario ScenarioBuilder::build() {
  if (!scenario_.robot) throw std::logic_error("ScenarioBuilder::build: the builder is spent");
  if (!started_) throw std::invalid_argument(scenario_.name + ": start: expected a start posture and its contacts");
  if (scenario_.end.goalContacts.empty() && scenario_.end.frame.empty())
    throw std::invalid_argument(scenario_.name + ": goal: expected goal contacts, or a frame and a region, or both");
  if (!guideGiven_) scenario_.guide = {scenario_.startPosture};
  if (!candidatesGiven_) candidates({}, {});
  if (const std::string wrong = scenario_.validate(); !wrong.empty())
    throw std::invalid_argument(scenario_.name + ": " + wrong);
  return std::move(scenario_);
}

}  // namespace stance::planner
