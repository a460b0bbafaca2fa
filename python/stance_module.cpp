// Python bindings (pybind11): robots and their kinematics, collision distances,
// posture generation, planning with progress and cancellation, plans written as JSON
// and read back.
// Arrays are numpy arrays in and out (float64); a bad argument raises ValueError or
// RuntimeError with the library's message, never a crash. The GIL is released while
// a search or a posture generation runs, and taken again only to call back.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include "stance/formats/robot_file.hpp"
#include "stance/formats/scenario_file.hpp"
#include "stance/collision/distance.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/plan.hpp"
#include "stance/formats/plan_file.hpp"
#include "stance/planner/posture_generator.hpp"
#include "stance/planner/scenario.hpp"

namespace py = pybind11;
using namespace stance;
using planner::Plan;
using planner::Robot;
using planner::Scenario;

namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

// A configuration of the model, or ValueError naming what is wrong.
const Vector& checkedConfiguration(const kinematics::Model& model, const Vector& q, const char* name = "q") {
  if (q.size() != model.nq)
    throw py::value_error(std::string(name) + ": expected " + std::to_string(model.nq) + " values, got " +
                          std::to_string(q.size()));
  if (!q.allFinite()) throw py::value_error(std::string(name) + ": expected finite values");
  return q;
}

kinematics::Index frameOf(const kinematics::Model& model, const std::string& frame) {
  const kinematics::Index index = model.frameIndex(frame);
  if (index == kinematics::kNoIndex) throw py::value_error("no frame '" + frame + "' in the robot");
  return index;
}

// Forward kinematics at q in a workspace of the caller's.
struct Kinematics {
  const kinematics::Model& model;
  kinematics::Data data;
  Kinematics(const kinematics::Model& m, const Vector& q) : model(m), data(m) {
    kinematics::forwardKinematics(model, data, checkedConfiguration(model, q));
  }
};

planner::ContactSet contactsByName(const Scenario& s, const std::vector<std::pair<std::string, std::string>>& pairs) {
  planner::ContactSet contacts;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    planner::Contact c;
    c.robotSurface = s.robot->surfaceIndex(pairs[i].first);
    c.environmentSurface = s.scene.environment.surfaceIndex(pairs[i].second);
    if (c.robotSurface < 0)
      throw py::value_error("contacts[" + std::to_string(i) + "]: no robot surface '" + pairs[i].first + "'");
    if (c.environmentSurface < 0)
      throw py::value_error("contacts[" + std::to_string(i) + "]: no environment surface '" + pairs[i].second + "'");
    contacts.push_back(c);
  }
  return contacts;
}

std::vector<std::pair<std::string, std::string>> namesOf(const Scenario& s, const planner::ContactSet& contacts) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const planner::Contact& c : contacts)
    out.emplace_back(s.robot->surfaces[c.robotSurface].name, s.scene.environment.surfaces()[c.environmentSurface].name);
  return out;
}

// A plan with the scenario it was planned for (which writing it needs).
struct PyPlan {
  std::shared_ptr<const Scenario> scenario;
  Plan plan;
};

// The collision pairs' names and distances at q (every pair, no broadphase; a pair
// of a body and the environment object a contact rests it on included).
std::pair<std::vector<std::string>, Vector> distances(const Scenario& s, const Vector& q) {
  const kinematics::Model& model = s.robot->model;
  Kinematics k(model, q);
  const collision::CollisionModel& cm = s.scene.collision;
  std::vector<std::string> names;
  Vector out(static_cast<Eigen::Index>(cm.pairs().size()));
  for (std::size_t p = 0; p < cm.pairs().size(); ++p) {
    const collision::CollisionPair& pair = cm.pairs()[p];
    const collision::RobotShape& a = cm.robotShapes()[pair.shapeA];
    collision::DistanceResult r;
    if (pair.environment) {
      const collision::EnvironmentShape& b = cm.environmentShapes()[pair.shapeB];
      collision::computeDistance(a.shape, k.data.worldFromBody[a.body] * a.bodyFromShape, b.shape, b.worldFromShape, r);
      names.push_back(a.link + " / " + b.name);
    } else {
      const collision::RobotShape& b = cm.robotShapes()[pair.shapeB];
      collision::computeDistance(a.shape, k.data.worldFromBody[a.body] * a.bodyFromShape, b.shape,
                                 k.data.worldFromBody[b.body] * b.bodyFromShape, r);
      names.push_back(a.link + " / " + b.link);
    }
    out[static_cast<Eigen::Index>(p)] = r.distance;
  }
  return {names, out};
}

}  // namespace

PYBIND11_MODULE(_stance, m) {
  m.doc() = "stance: acyclic multi-contact motion planning for humanoid robots";
  m.attr("__version__") = STANCE_VERSION;

  py::class_<Robot, std::shared_ptr<Robot>>(m, "Robot", "A robot: its URDF, collision shapes and contact surfaces.")
      .def(py::init([](const std::string& sidecar) { return std::make_shared<Robot>(stance::formats::loadRobot(sidecar)); }),
           py::arg("sidecar"), "Loads a robot sidecar (<name>.stance.yaml) and the URDF it names.")
      .def_readonly("name", &Robot::name)
      .def_property_readonly("nq", [](const Robot& r) { return r.model.nq; }, "configuration size")
      .def_property_readonly("nv", [](const Robot& r) { return r.model.nv; }, "tangent (velocity) size")
      .def_property_readonly("mass", [](const Robot& r) { return r.model.totalMass; }, "kg")
      .def_property_readonly("joint_names", [](const Robot& r) {
        return std::vector<std::string>(r.model.jointNames.begin() + 1, r.model.jointNames.end());
      })
      .def_property_readonly("surface_names", [](const Robot& r) {
        std::vector<std::string> names;
        for (const planner::RobotSurface& s : r.surfaces) names.push_back(s.name);
        return names;
      })
      .def_property_readonly("posture_names", [](const Robot& r) {
        std::vector<std::string> names;
        for (const auto& [name, q] : r.postures) names.push_back(name);
        return names;
      })
      .def("posture", [](const Robot& r, const std::string& name) -> Vector {
        const auto it = r.postures.find(name);
        if (it == r.postures.end()) throw py::value_error("robot '" + r.name + "' has no posture '" + name + "'");
        return it->second;
      }, py::arg("name"), "A named posture (q).")
      .def("neutral", [](const Robot& r) -> Vector { return kinematics::neutralConfiguration(r.model); })
      .def("frame_placement", [](const Robot& r, const Vector& q, const std::string& frame) {
        Kinematics k(r.model, q);
        const kinematics::Transform t = kinematics::frameTransform(r.model, k.data, frameOf(r.model, frame));
        return std::make_pair(Matrix(t.rotation), Vector(t.translation));
      }, py::arg("q"), py::arg("frame"), "(rotation 3x3, position 3) of a frame in the world at q.")
      .def("frame_jacobian", [](const Robot& r, const Vector& q, const std::string& frame) -> Matrix {
        Kinematics k(r.model, q);
        kinematics::Matrix6X j(6, r.model.nv);
        kinematics::frameJacobian(r.model, k.data, frameOf(r.model, frame), j);
        return j;
      }, py::arg("q"), py::arg("frame"), "6 x nv Jacobian of the frame's origin, world-aligned [linear; angular].")
      .def("center_of_mass", [](const Robot& r, const Vector& q) -> Vector {
        Kinematics k(r.model, q);
        return kinematics::centerOfMass(r.model, k.data);
      }, py::arg("q"))
      .def("center_of_mass_jacobian", [](const Robot& r, const Vector& q) -> Matrix {
        Kinematics k(r.model, q);
        kinematics::centerOfMass(r.model, k.data);
        kinematics::Matrix3X j(3, r.model.nv);
        kinematics::centerOfMassJacobian(r.model, k.data, j);
        return j;
      }, py::arg("q"), "3 x nv.");

  py::class_<std::stop_source>(m, "StopSource", "Stops a search or a posture generation from any thread.")
      .def(py::init<>())
      .def("request_stop", [](std::stop_source& s) { return s.request_stop(); })
      .def_property_readonly("stop_requested", [](const std::stop_source& s) { return s.stop_requested(); });

  py::class_<planner::PlannerProgress>(m, "Progress")
      .def_readonly("nodes_generated", &planner::PlannerProgress::nodesGenerated)
      .def_readonly("tree_size", &planner::PlannerProgress::treeSize)
      .def_readonly("posture_generations", &planner::PlannerProgress::postureGenerations)
      .def_readonly("best_potential", &planner::PlannerProgress::bestPotential)
      .def_readonly("seconds", &planner::PlannerProgress::seconds);

  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario", "A planning problem (scenarios/README.md).")
      .def_readonly("name", &Scenario::name)
      .def_property_readonly("robot", [](const Scenario& s) -> const Robot& { return *s.robot; },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("start_posture", [](const Scenario& s) -> Vector { return s.startPosture; })
      .def_property_readonly("start_contacts", [](const Scenario& s) { return namesOf(s, s.startContacts); })
      .def_property("threads", [](const Scenario& s) { return s.planner.threads; },
                    [](Scenario& s, int v) { s.planner.threads = v; }, "0: every core")
      .def_property("max_seconds", [](const Scenario& s) { return s.planner.maxSeconds; },
                    [](Scenario& s, double v) { s.planner.maxSeconds = v; })
      .def_property("max_nodes", [](const Scenario& s) { return s.planner.maxNodes; },
                    [](Scenario& s, int v) { s.planner.maxNodes = v; })
      .def_property("seed", [](const Scenario& s) { return s.planner.seed; },
                    [](Scenario& s, unsigned v) { s.planner.seed = v; })
      .def("distances", [](const Scenario& s, const Vector& q) { return distances(s, q); }, py::arg("q"),
           "(names, distances): every collision pair's distance at q (m; negative: penetration depth).")
      .def("generate_posture",
           [](const Scenario& s, const std::vector<std::pair<std::string, std::string>>& contacts, const Vector& start) {
             planner::PostureRequest request;
             request.contacts = contactsByName(s, contacts);
             request.tasks = s.tasks;
             request.start = checkedConfiguration(s.robot->model, start, "start");
             planner::PostureResult result;
             {
               py::gil_scoped_release release;
               planner::PostureGenerator generator(s.scene, s.posture);
               result = generator.generate(request);
             }
             py::dict out;
             out["status"] = std::string(planner::toString(result.status));
             out["q"] = Vector(result.q);
             out["message"] = result.message;
             return out;
           },
           py::arg("contacts"), py::arg("start"),
           "A posture holding these (robot surface, environment surface) contacts, free where on the surfaces, "
           "from `start`: {'status': 'solved' | ..., 'q': array, 'message': str}.");

  m.def("load_scenario", [](const std::string& path) { return std::make_shared<Scenario>(stance::formats::loadScenario(path)); },
        py::arg("path"), "Loads a scenario file; errors name the file, line and field.");

  py::class_<PyPlan>(m, "Plan", "A contact plan and its motion.")
      .def_property_readonly("success", [](const PyPlan& p) { return p.plan.statistics.success; })
      .def_property_readonly("stop_reason", [](const PyPlan& p) { return std::string(toString(p.plan.statistics.stopReason)); })
      .def_property_readonly("partial", [](const PyPlan& p) { return p.plan.statistics.partial; },
                             "the nodes end short of the goal (plan(..., partial=True))")
      .def_property_readonly("nodes_generated", [](const PyPlan& p) { return p.plan.statistics.nodesGenerated; })
      .def_property_readonly("seconds", [](const PyPlan& p) { return p.plan.statistics.seconds; })
      .def_property_readonly("configurations", [](const PyPlan& p) {
        std::vector<Vector> qs;
        for (const planner::PlanNode& n : p.plan.nodes) qs.push_back(n.q);
        return qs;
      }, "the witness posture of each node")
      .def_property_readonly("contacts", [](const PyPlan& p) {
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        for (const planner::PlanNode& n : p.plan.nodes) out.push_back(namesOf(*p.scenario, n.contacts));
        return out;
      }, "each node's contacts, (robot surface, environment surface)")
      .def_property_readonly("motion_complete", [](const PyPlan& p) { return p.plan.motion.complete; })
      .def_property_readonly("motion", [](const PyPlan& p) {
        std::vector<double> times;
        std::vector<Vector> qs;
        for (const planner::Transition& t : p.plan.motion.transitions)
          for (const planner::MotionSample& s : t.samples) {
            times.push_back(s.time);
            qs.push_back(s.q);
          }
        return std::make_pair(times, qs);
      }, "(times, configurations) of the motion's samples")
      .def("__len__", [](const PyPlan& p) { return p.plan.nodes.size(); })
      .def("write", [](const PyPlan& p, const std::string& path) { stance::formats::writePlanJson(p.plan, *p.scenario, path); },
           py::arg("path"), "Writes the plan as JSON (docs/plan-schema.md), whole or not at all.");

  py::class_<stance::formats::PlanFile>(m, "PlanFile", "A plan file read back (docs/plan-schema.md).")
      .def_readonly("path", &stance::formats::PlanFile::path)
      .def_readonly("scenario", &stance::formats::PlanFile::scenario)
      .def_readonly("robot", &stance::formats::PlanFile::robot)
      .def_readonly("q_names", &stance::formats::PlanFile::qNames, "the name of each entry of a configuration")
      .def_property_readonly("configurations", [](const stance::formats::PlanFile& p) {
        std::vector<Vector> qs;
        for (const stance::formats::PlanFileNode& n : p.nodes) qs.push_back(n.q);
        return qs;
      }, "the witness posture of each node")
      .def_property_readonly("contacts", [](const stance::formats::PlanFile& p) {
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        for (const stance::formats::PlanFileNode& n : p.nodes) {
          out.emplace_back();
          for (const stance::formats::PlanContact& c : n.contacts) out.back().emplace_back(c.robotSurface, c.environmentSurface);
        }
        return out;
      }, "each node's contacts, (robot surface, environment surface)")
      .def_readonly("partial", &stance::formats::PlanFile::partial)
      .def_readonly("motion_complete", &stance::formats::PlanFile::motionComplete)
      .def_property_readonly("motion", [](const stance::formats::PlanFile& p) {
        std::vector<double> times;
        std::vector<Vector> qs;
        for (const stance::formats::PlanMotionSample& s : p.motion) {
          times.push_back(s.time);
          qs.push_back(s.q);
        }
        return std::make_pair(times, qs);
      }, "(times, configurations) of the motion's samples, each time once")
      .def("__len__", [](const stance::formats::PlanFile& p) { return p.nodes.size(); });
  m.def("read_plan", &stance::formats::readPlanFile, py::arg("path"),
        "Reads a plan file; every field is checked, and an error names the file and the field.");

  m.def("plan",
        [](std::shared_ptr<Scenario> scenario, std::function<void(const planner::PlannerProgress&)> progress,
           std::stop_source* stop, bool partial) {
          planner::PlanControl control;
          if (stop) control.stop = stop->get_token();
          control.partialOnStop = partial;
          if (progress) {
            control.progress = [progress](const planner::PlannerProgress& p) {
              py::gil_scoped_acquire acquire;
              progress(p);
            };
          }
          PyPlan out{scenario, {}};
          {
            py::gil_scoped_release release;
            out.plan = planner::planContacts(*scenario, control);
          }
          return out;
        },
        py::arg("scenario"), py::arg("progress") = nullptr, py::arg("stop") = nullptr, py::arg("partial") = false,
        "Plans the scenario. `progress(p)` is called after every expansion; `stop.request_stop()` from any thread "
        "ends the search within milliseconds (stop_reason 'cancelled'). With `partial`, a search that ends short "
        "of the goal gives the path to its best node (plan.partial, no motion).");
}
