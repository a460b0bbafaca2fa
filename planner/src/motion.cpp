#include "stance/planner/motion.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>

#include "constrained_connect.hpp"
#include "job_queue.hpp"
#include "step_motion.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "stance/planner/posture_check.hpp"
#include "stance/planner/posture_generator.hpp"
#include "swept_clearance.hpp"
#include "transition_posture.hpp"

namespace stance::planner {

std::string MotionSettings::validate() const {
  if (!(clearance > 0.0) || !std::isfinite(clearance)) return "motion.clearance must be a finite number > 0 (m)";
  if (!(waypointStep > 0.0) || !std::isfinite(waypointStep)) return "motion.waypoint_step must be a finite number > 0 (m)";
  if (!(speedFraction > 0.0 && speedFraction <= 1.0)) return "motion.speed_fraction must lie in (0, 1]";
  if (!(maxPointSpeed > 0.0) || !std::isfinite(maxPointSpeed)) return "motion.max_point_speed must be a finite number > 0 (m/s)";
  if (!(maxComSpeed > 0.0) || !std::isfinite(maxComSpeed)) return "motion.max_com_speed must be a finite number > 0 (m/s)";
  if (maxSubdivisions < 0) return "motion.max_subdivisions must be >= 0";
  if (threads < 0) return "motion.threads must be >= 0 (0: every core)";
  return "";
}

namespace {

// Every contact of a node held where it is, carrying the robot.
ContactSet allHeld(const ContactSet& set) {
  ContactSet out = set;
  for (Contact& c : out) {
    c.fixed = true;
    c.loaded = true;
    c.clearance = 0.0;
  }
  return out;
}

// One phase: from `from` to `end.q` with the contacts `contactsAt(s)` (s in [0, 1])
// held; `end` is its last sample, a key posture (or the next node) already solved.
struct Phase {
  Eigen::VectorXd from;
  std::function<ContactSet(double)> contactsAt;
  MotionSample end;
  // A travel phase's moving robot surface (-1: none): its polygon rises to the clearance
  // above the higher of its two end heights in the first quarter and stays there until
  // the last quarter, so that a foot climbing a step goes up before it goes over.
  int movingSurface = -1;
  bool constantContacts = true;  // false: a lift or a descent (the hover height changes)
};

constexpr double kSwingShare = 0.25;

// How a moving contact hovers off its surface (Contact::clearance, Contact::onlyAbove).
struct Hover {
  double clearance = 0.0;
  bool onlyAbove = false;
};

MotionSample sampleOf(const Eigen::VectorXd& q, const ContactSet& contacts,
                      const std::vector<std::vector<Vector3>>& forces, const Eigen::VectorXd& torques) {
  MotionSample s;
  s.q = q;
  s.contacts = contacts;
  s.vertexForces = forces;
  s.torques = torques;
  return s;
}

// Makes the motion of one transition with one generator.
class TransitionMaker {
 public:
  TransitionMaker(const Scenario& scenario, const MotionSettings& settings, PostureGenerator& generator,
                  const detail::SweptClearance& swept)
      : scenario_(scenario), settings_(settings), generator_(generator), swept_(swept) {}

  Transition make(const PlanNode& from, const PlanNode& to, int index) {
    Transition t;
    t.fromNode = index;
    t.toNode = index + 1;
    t.provenClearance = std::numeric_limits<double>::infinity();
    t.samples.push_back(sampleOf(from.q, allHeld(from.contacts), from.vertexForces, from.torques));
    const MotionSample last = sampleOf(to.q, allHeld(to.contacts), to.vertexForces, to.torques);

    if (!differByOneContact(from.contacts, to.contacts)) {
      t.failure = "nodes " + std::to_string(index) + " and " + std::to_string(index + 1) +
                  " do not differ by exactly one contact (the others kept where they are)";
      return t;
    }
    // The transition posture's contacts: the smaller set loaded, the moving contact
    // (last) unloaded, touching at clearance 0; off it, lifted straight along the
    // normal, or held only above the surface in any pose (a body that cannot rise
    // straight tilts off instead).
    auto with = [&](const Hover& hover, double share) {
      ContactSet contacts =
          detail::transitionRequest(from.contacts, from.q, to.contacts, to.q, scenario_.tasks, hover.clearance * share)
              .contacts;
      contacts.back().fixed = !hover.onlyAbove;
      return contacts;
    };
    const Hover touching{0.0, false};
    ContactSet loaded = with(touching, 0.0);
    const int moving = loaded.back().robotSurface;
    loaded.pop_back();
    const bool adding = to.contacts.size() > from.contacts.size();
    // The key posture where the contact is made or broken (touching, the weight on the
    // others), then the hover above it: lifted straight off by the clearance, else by a
    // third of it (a limb in a tight space), else held only above the surface by those
    // heights. The first hover from which the whole motion can be made is kept.
    MotionSample key;
    if (adding ? !solveKey(with(touching, 0.0), to.q, from.q, t, "touching down", key)
               : !solveKey(with(touching, 0.0), from.q, to.q, t, "with the weight off the contact", key)) {
      return t;
    }
    const std::vector<MotionSample> first = t.samples;
    std::string failure;
    for (const bool onlyAbove : {false, true}) {
      for (const double share : {1.0, 1.0 / 3.0}) {
        const Hover hover{settings_.clearance * share, onlyAbove};
        insertionsLeft_ = kMaxInsertions;
        t.samples = first;
        t.failure.clear();
        t.provenClearance = std::numeric_limits<double>::infinity();
        t.contactDrift = 0.0;
        MotionSample hovering;
        std::vector<Phase> phases;
        if (adding) {
          // Added: travel above the new place, come down on the old contacts, take weight.
          if (!solveKey(with(hover, 1.0), key.q, from.q, t, "above the new contact", hovering)) {
            if (failure.empty()) failure = t.failure;
            continue;
          }
          phases.push_back({from.q, [loaded](double) { return loaded; }, hovering, moving});
          phases.push_back({hovering.q, [with, hover](double s) { return with(hover, 1.0 - s); }, key, -1, false});
          const ContactSet all = allHeld(to.contacts);
          phases.push_back({key.q, [all](double) { return all; }, last});
        } else {
          // Removed: give the weight up with every contact held, lift off, travel.
          if (!solveKey(with(hover, 1.0), key.q, to.q, t, "lifted off", hovering)) {
            if (failure.empty()) failure = t.failure;
            continue;
          }
          const ContactSet all = allHeld(from.contacts);
          phases.push_back({from.q, [all](double) { return all; }, key});
          phases.push_back({key.q, [with, hover](double s) { return with(hover, s); }, hovering, -1, false});
          phases.push_back({hovering.q, [loaded](double) { return loaded; }, last, moving});
        }
        // The phases in order; another hover is tried only where the lift or the
        // descent failed. A travel that failed has had its second way already (through
        // a posture with the free limbs drawn in), and trying every hover after it
        // multiplied the cost of the failing transitions for little gain.
        constexpr std::size_t hoverPhase = 1;  // the descent, or the lift
        std::size_t failed = phases.size();
        for (std::size_t p = 0; p < phases.size() && failed == phases.size(); ++p) {
          if (!followAndProve(phases[p], t)) failed = p;
        }
        if (failed == phases.size()) {
          t.ok = true;
          return t;
        }
        if (failure.empty()) failure = t.failure;
        if (failed != hoverPhase) return t;
      }
    }
    t.failure = failure;  // the straight lift's
    return t;
  }

 private:
  // Consecutive nodes of a plan: one contact more or less, the others in place (to the
  // planner's re-check tolerance).
  static bool differByOneContact(const ContactSet& a, const ContactSet& b) {
    const ContactSet& bigger = a.size() > b.size() ? a : b;
    const ContactSet& smaller = a.size() > b.size() ? b : a;
    if (bigger.size() != smaller.size() + 1) return false;
    for (const Contact& c : smaller) {
      const bool kept = std::any_of(bigger.begin(), bigger.end(), [&](const Contact& d) {
        return c.sameSurfaces(d) &&
               (c.worldFromRobotSurface.translation - d.worldFromRobotSurface.translation).norm() <= 1e-5;
      });
      if (!kept) return false;
    }
    return true;
  }

  const PostureResult* solve(const ContactSet& contacts, const Eigen::VectorXd& start,
                             const Eigen::VectorXd& reference, Transition& t,
                             const std::shared_ptr<const Task>& extra = nullptr) {
    PostureRequest request;
    request.contacts = contacts;
    request.tasks = scenario_.tasks;
    if (extra) request.tasks.push_back(extra);
    request.start = start;
    request.reference = reference;
    ++t.waypointSolves;
    const PostureResult& r = generator_.generate(request);
    // A stop: the transition ends here (StepMotion::make turns this into its failure).
    if (r.status == PostureStatus::Interrupted) throw std::runtime_error("interrupted");
    return r.status == PostureStatus::Solved ? &r : nullptr;
  }

  // A key posture of the transition near `near` (from there, else from `other`), as a
  // sample.
  bool solveKey(const ContactSet& contacts, const Eigen::VectorXd& near, const Eigen::VectorXd& other, Transition& t,
                const char* what, MotionSample& out) {
    const PostureResult* r = solve(contacts, near, near, t);
    if (!r) r = solve(contacts, other, near, t);
    if (!r) {
      t.failure = std::string("no posture ") + what + ": " + generator_.result().message;
      return false;
    }
    out = sampleOf(r->q, contacts, r->vertexForces, r->torques);
    return true;
  }

  // Waypoints along a phase, then its end.
  bool follow(const Phase& phase, Transition& t) {
    const kinematics::Model& model = scenario_.robot->model;
    const int steps = std::max(1, static_cast<int>(std::ceil(swept_.maxTravel(phase.from, phase.end.q) /
                                                             settings_.waypointStep)));
    Eigen::VectorXd reference(model.nq);
    // The swing's height floor (see Phase::movingSurface), 1 mm under the ends' heights.
    std::function<double(double)> floorAt = [](double) { return -std::numeric_limits<double>::infinity(); };
    if (phase.movingSurface >= 0) {
      const double from = lowestVertex(phase.from, phase.movingSurface);
      const double to = lowestVertex(phase.end.q, phase.movingSurface);
      const double top = std::max(from, to) + settings_.clearance;
      floorAt = [=](double s) {
        const double rise = from + (top - from) * std::min(1.0, s / kSwingShare);
        const double fall = to + (top - to) * std::min(1.0, (1.0 - s) / kSwingShare);
        return std::min(rise, fall) - 1e-3;
      };
    }
    double reached = 0.0;  // phase parameter of the last sample
    for (int k = 1; k < steps; ++k) {
      const double target = static_cast<double>(k) / steps;
      // A waypoint the solver cannot reach from the last one is approached in halves
      // (a limb pushed round an obstacle moves off the straight line).
      for (int halvings = 0;; ++halvings) {
        const double s = reached + (target - reached) / (1 << halvings);
        kinematics::interpolate(model, phase.from, phase.end.q, s, reference);
        const ContactSet contacts = phase.contactsAt(s);
        if (const PostureResult* r = solve(contacts, t.samples.back().q, reference, t,
                                           swingTask(phase.movingSurface, floorAt(s)))) {
          t.samples.push_back(sampleOf(r->q, contacts, r->vertexForces, r->torques));
          t.samples.back().swingSurface = phase.movingSurface;
          t.samples.back().swingFloor = floorAt(s);
          reached = s;
          if (s == target) break;
          halvings = -1;  // from the new sample, aim at the target again
          continue;
        }
        if (halvings == kMaxHalvings) {
          t.failure = "no waypoint at " + std::to_string(s) + " of a phase: " + generator_.result().message;
          return false;
        }
      }
    }
    t.samples.push_back(phase.end);
    return true;
  }

  std::shared_ptr<const Task> swingTask(int surface, double floor) const {
    if (surface < 0) return nullptr;
    return makeSurfaceAboveTask(*scenario_.robot, surface, floor);
  }

  // Height of the lowest vertex of a robot surface's polygon at q.
  double lowestVertex(const Eigen::VectorXd& q, int surface) const {
    const kinematics::Model& model = scenario_.robot->model;
    const RobotSurface& rs = scenario_.robot->surfaces[static_cast<std::size_t>(surface)];
    kinematics::Data data(model);
    kinematics::forwardKinematics(model, data, q);
    const Transform placed = kinematics::frameTransform(model, data, rs.frame);
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vector2& v : rs.polygon) lowest = std::min(lowest, placed.act(Vector3(v.x(), v.y(), 0.0)).z());
    return lowest;
  }

  static constexpr int kMaxHalvings = 3;
  static constexpr double kLeastInsertionTravel = 1e-3;  // m, of any point
  static constexpr int kMaxInsertions = 64;  // solved waypoints added, per attempt, where a segment is not proven clear

  // A solved waypoint between samples k and k + 1 (the midpoint's reference, the
  // contacts both hold), inserted after k; false when there is none.
  bool insertBetween(Transition& t, std::size_t k) {
    const kinematics::Model& model = scenario_.robot->model;
    const MotionSample& a = t.samples[k];
    const MotionSample& b = t.samples[k + 1];
    ContactSet contacts;
    for (const Contact& c : a.contacts) {
      for (const Contact& d : b.contacts) {
        if (!c.sameSurfaces(d)) continue;
        Contact between = c;
        between.loaded = c.loaded && d.loaded;
        between.fixed = between.loaded || (c.fixed && d.fixed);  // the weaker hold
        between.clearance = between.loaded ? 0.0 : 0.5 * (c.clearance + d.clearance);
        contacts.push_back(between);
      }
    }
    // Within a swing, the lower of the two floors; at a swing's end (a key posture or
    // the next node, which has no floor of its own), its moving surface's height there.
    const int swing = a.swingSurface >= 0 ? a.swingSurface : b.swingSurface;
    double floor = std::numeric_limits<double>::infinity();
    if (swing >= 0) {
      for (const MotionSample* s : {&a, &b}) {
        floor = std::min(floor, s->swingSurface >= 0 ? s->swingFloor : lowestVertex(s->q, swing) - 1e-3);
      }
    }
    Eigen::VectorXd reference(model.nq);
    kinematics::interpolate(model, a.q, b.q, 0.5, reference);
    const PostureResult* r = solve(contacts, a.q, reference, t, swingTask(swing, floor));
    // None, or one that does not get on (the solver slides to a wall of the feasible
    // set and further insertions would only creep towards it).
    if (!r || swept_.maxTravel(a.q, r->q) < kLeastInsertionTravel) return false;
    MotionSample sample = sampleOf(r->q, contacts, r->vertexForces, r->torques);
    sample.swingSurface = swing;
    sample.swingFloor = swing >= 0 ? floor : 0.0;
    t.samples.insert(t.samples.begin() + static_cast<std::ptrdiff_t>(k) + 1, std::move(sample));
    return true;
  }

  // A phase's waypoints, its segments proven clear. A travel that fails goes again
  // through a posture on the way with the free limbs drawn to the start posture's
  // joint angles (a hand that cannot slide round a table's edge is drawn in first).
  bool followAndProve(const Phase& phase, Transition& t) {
    const std::size_t start = t.samples.size() - 1;  // the phase's first sample
    if (follow(phase, t) && prove(t, start)) return true;
    if (phase.movingSurface < 0) return connect(phase, t, start, t.failure);
    const std::string failure = t.failure;
    t.samples.resize(start + 1);
    insertionsLeft_ = kMaxInsertions;  // the second way's own
    const kinematics::Model& model = scenario_.robot->model;
    Eigen::VectorXd reference(model.nq);
    kinematics::interpolate(model, phase.from, phase.end.q, 0.5, reference);
    const int firstJoint = model.hasFreeFlyer() ? 7 : 0;
    reference.tail(model.nq - firstJoint) = scenario_.startPosture.tail(model.nq - firstJoint);
    const ContactSet contacts = phase.contactsAt(0.5);
    const double floor = std::max(lowestVertex(phase.from, phase.movingSurface),
                                  lowestVertex(phase.end.q, phase.movingSurface)) +
                         settings_.clearance - 1e-3;
    const PostureResult* r = solve(contacts, phase.from, reference, t, swingTask(phase.movingSurface, floor));
    if (!r) return connect(phase, t, start, failure + " (and no posture on the way with the free limbs drawn in)");
    MotionSample via = sampleOf(r->q, contacts, r->vertexForces, r->torques);
    via.swingSurface = phase.movingSurface;
    via.swingFloor = floor;
    // Each half rises (or comes down) over its own length: the floor's ramps as a
    // whole swing's (Phase::movingSurface), the via posture at the top.
    Phase first = phase, second = phase;
    first.end = via;
    second.from = via.q;
    if (follow(first, t) && prove(t, start)) {
      const std::size_t middle = t.samples.size() - 1;
      if (follow(second, t) && prove(t, middle)) return true;
    }
    return connect(phase, t, start, failure + " (and through a posture with the free limbs drawn in: " + t.failure + ")");
  }

  // The body a contact rests on its environment object with: that pair is no collision.
  std::pair<Index, int> restingPair(const Contact& c) const {
    const kinematics::Model& model = scenario_.robot->model;
    return {model.frames[scenario_.robot->surfaces[c.robotSurface].frame].body,
            scenario_.scene.environment.surfaces()[c.environmentSurface].object};
  }

  // The last way of a phase with constant contacts: a path round the obstacles
  // (constrained_connect.hpp), every joint drawn at random. `failure` is kept when
  // there is none.
  bool connect(const Phase& phase, Transition& t, std::size_t start, std::string failure) {
    t.failure = failure;
    if (!phase.constantContacts) return false;
    const kinematics::Model& model = scenario_.robot->model;
    std::vector<int> sampled;
    for (int i = model.hasFreeFlyer() ? 7 : 0; i < model.nq; ++i) sampled.push_back(i);
    const ContactSet contacts = phase.contactsAt(0.5);
    std::vector<std::pair<Index, int>> resting;
    for (const Contact& c : contacts) resting.push_back(restingPair(c));
    detail::ConnectSettings settings;
    settings.maxTravel = settings_.waypointStep;
    settings.maxSubdivisions = settings_.maxSubdivisions;
    const Eigen::VectorXd from = t.samples[start].q;
    const std::optional<detail::ConnectResult> path =
        detail::connectPostures(scenario_, generator_, swept_, contacts, from, phase.end.q, sampled, resting, settings);
    if (!path) {
      t.failure = failure + " (nor round the obstacles)";
      return false;
    }
    t.waypointSolves += path->solves;
    t.samples.resize(start + 1);
    t.samples.insert(t.samples.end(), path->samples.begin(), path->samples.end());
    t.samples.push_back(phase.end);
    const int insertions = insertionsLeft_;
    insertionsLeft_ = 0;  // every segment is proven already; prove() measures the drift
    const bool proven = prove(t, start);
    insertionsLeft_ = insertions;
    if (proven) {
      t.failure.clear();
      return true;
    }
    t.failure = failure + " (round the obstacles: " + t.failure + ")";
    return false;
  }

  // Every segment from sample `first` on proven clear (solved waypoints inserted
  // where it is not); the contact drift between samples measured.
  bool prove(Transition& t, std::size_t first) {
    const kinematics::Model& model = scenario_.robot->model;
    const Robot& robot = *scenario_.robot;
    kinematics::Data data(model);
    Eigen::VectorXd mid(model.nq);
    for (std::size_t k = first; k + 1 < t.samples.size(); ++k) {
      std::vector<std::pair<Index, int>> resting;  // bodies on contacts both ends hold
      for (const Contact& c : t.samples[k].contacts) {
        for (const Contact& d : t.samples[k + 1].contacts) {
          if (c.sameSurfaces(d)) resting.push_back(restingPair(c));
        }
      }
      const detail::SweptClearance::Proof proof =
          swept_.provenClearance(t.samples[k].q, t.samples[k + 1].q, resting, settings_.maxSubdivisions);
      if (!proof.proven && insertionsLeft_ > 0 && insertBetween(t, k)) {
        --insertionsLeft_;
        --k;  // check the first half now (unsigned wrap-around, undone by ++k)
        continue;
      }
      t.provenClearance = std::min(t.provenClearance, proof.clearance);
      if (!proof.proven) {
        t.failure = "segment " + std::to_string(k) + " of " + std::to_string(t.samples.size() - 1) +
                    " could not be proven clear by half the collision margin: " + swept_.pairName(proof.worstPair) +
                    " (proven " + std::to_string(proof.clearance) + " m)";
        return false;
      }
      // How far a held contact drifts off its place midway along the segment.
      const MotionSample& a = t.samples[k];
      const MotionSample& b = t.samples[k + 1];
      kinematics::interpolate(model, a.q, b.q, 0.5, mid);
      kinematics::forwardKinematics(model, data, mid);
      for (const Contact& c : a.contacts) {
        for (const Contact& d : b.contacts) {
          if (!c.sameSurfaces(d) || c.onlyAbove() || d.onlyAbove()) continue;  // held in no pose
          const RobotSurface& rs = robot.surfaces[c.robotSurface];
          Contact between = c;
          between.clearance = 0.5 * (c.clearance + d.clearance);
          const Vector3 centre(rs.centre.x(), rs.centre.y(), 0.0);
          const double drift = (kinematics::frameTransform(model, data, rs.frame).act(centre) -
                                between.heldPlacement().act(centre)).norm();
          t.contactDrift = std::max(t.contactDrift, drift);
        }
      }
    }
    return true;
  }

  const Scenario& scenario_;
  const MotionSettings& settings_;
  PostureGenerator& generator_;
  const detail::SweptClearance& swept_;
  int insertionsLeft_ = 0;  // of the attempt under way
};

// How far the farthest-moving collision shape's centre moves from qa to qb (a point's
// actual travel, for timing; the swept bound is for proofs and several times larger).
double largestShapeMotion(const Scenario& scenario, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb) {
  const kinematics::Model& model = scenario.robot->model;
  kinematics::Data a(model), b(model);
  kinematics::forwardKinematics(model, a, qa);
  kinematics::forwardKinematics(model, b, qb);
  double largest = 0.0;
  for (const collision::RobotShape& s : scenario.scene.collision.robotShapes()) {
    const Vector3 centre = s.bodyFromShape.act(s.shape.centre());
    largest = std::max(largest, (a.worldFromBody[s.body].act(centre) - b.worldFromBody[s.body].act(centre)).norm());
  }
  return largest;
}

// Durations: every joint within its share of the velocity limit, every shape's centre
// below the speed limit, the centre of mass below its own (quasi-static) limit.
void time(const Scenario& scenario, const MotionSettings& settings, Motion& motion) {
  const kinematics::Model& model = scenario.robot->model;
  kinematics::Data data(model);
  Eigen::VectorXd dv(model.nv);
  double clock = 0.0;
  for (Transition& t : motion.transitions) {
    for (std::size_t k = 0; k < t.samples.size(); ++k) {
      MotionSample& s = t.samples[k];
      kinematics::forwardKinematics(model, data, s.q);
      s.centerOfMass = kinematics::centerOfMass(model, data);
      if (k > 0) {
        const MotionSample& before = t.samples[k - 1];
        kinematics::difference(model, before.q, s.q, dv);
        double seconds = std::max(largestShapeMotion(scenario, before.q, s.q) / settings.maxPointSpeed,
                                  (s.centerOfMass - before.centerOfMass).norm() / settings.maxComSpeed);
        for (Index b = 1; b < model.bodyCount(); ++b) {
          const double limit = model.velocityLimit[model.vIndex[b]];
          if (std::isfinite(limit) && limit > 0.0) {
            seconds = std::max(seconds, std::abs(dv[model.vIndex[b]]) / (settings.speedFraction * limit));
          }
        }
        clock += seconds;
      }
      s.time = clock;
    }
  }
  motion.duration = clock;
}

}  // namespace

namespace detail {

PostureSettings waypointPostureSettings(const Scenario& scenario) {
  // The scenario's posture model, with the general solver effort: a waypoint is a
  // local solve, but one that must push a limb round an obstacle may need more
  // iterations than the planner grants a son.
  PostureSettings posture = scenario.posture;
  posture.solver.maxIterations = PostureSettings{}.solver.maxIterations;
  posture.iterationBudget = PostureSettings{}.iterationBudget;
  return posture;
}

StepMotion::StepMotion(const Scenario& scenario, const MotionSettings& settings)
    : scenario_(scenario),
      settings_(settings),
      generator_(std::make_unique<PostureGenerator>(scenario.scene, waypointPostureSettings(scenario))),
      swept_(std::make_unique<SweptClearance>(scenario.scene, scenario.posture.environmentMargin,
                                              scenario.posture.selfMargin)) {
  if (const std::string wrong = settings.validate(); !wrong.empty()) throw std::invalid_argument(wrong);
}

StepMotion::~StepMotion() = default;

Transition StepMotion::make(const PlanNode& from, const PlanNode& to, int index) {
  TransitionMaker maker(scenario_, settings_, *generator_, *swept_);
  try {
    return maker.make(from, to, index);
  } catch (const std::exception& e) {
    Transition t;
    t.fromNode = index;
    t.toNode = index + 1;
    t.failure = e.what();
    return t;
  }
}

bool StepMotion::possible(const PlanNode& from, const PlanNode& to) { return make(from, to, 0).ok; }

void StepMotion::setStopToken(std::stop_token stop) { generator_->setStopToken(std::move(stop)); }

Motion motionOf(const Scenario& scenario, const MotionSettings& settings, std::vector<Transition> transitions) {
  Motion motion;
  motion.transitions = std::move(transitions);
  motion.complete = std::all_of(motion.transitions.begin(), motion.transitions.end(),
                                [](const Transition& t) { return t.ok; });
  time(scenario, settings, motion);
  return motion;
}

}  // namespace detail

Motion planMotion(const Scenario& scenario, const Plan& plan, const MotionSettings& settings, std::stop_token stop,
                  ThreadPool* pool) {
  if (const std::string wrong = settings.validate(); !wrong.empty()) throw std::invalid_argument(wrong);
  const auto begin = std::chrono::steady_clock::now();
  const int count = std::max(0, static_cast<int>(plan.nodes.size()) - 1);
  std::vector<Transition> transitions(static_cast<std::size_t>(count));
  if (count > 0) {
    const int workers = std::min(detail::threadCount(settings.threads), count);
    std::vector<std::unique_ptr<detail::StepMotion>> steps;
    for (int w = 0; w < workers; ++w) {
      steps.push_back(std::make_unique<detail::StepMotion>(scenario, settings));
      steps.back()->setStopToken(stop);
    }
    detail::JobQueue queue(workers, nullptr, pool);
    std::vector<int> tickets;
    for (int i = 0; i < count; ++i) {
      tickets.push_back(queue.submit(
          [&, i](int worker) {
            const auto at = static_cast<std::size_t>(i);
            transitions[at] = steps[static_cast<std::size_t>(worker)]->make(plan.nodes[at], plan.nodes[at + 1], i);
          },
          false));
    }
    queue.wait(tickets, nullptr);
  }
  Motion motion = detail::motionOf(scenario, settings, std::move(transitions));
  motion.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return motion;
}

}  // namespace stance::planner
