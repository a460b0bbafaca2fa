#include "stance/physics/plan_simulation.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <mutex>
#include <thread>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

namespace stance::physics {
namespace {

using RowMajor3 = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;
constexpr int kMeasureEvery = 10;  // steps between measurements

Eigen::Quaterniond rootOrientation(const Eigen::VectorXd& q) { return {q[6], q[3], q[4], q[5]}; }

// The joints' reference and feed-forward torques along the plan's path, with its time
// law smoothed: the progress along the samples (k at sample k's time, linear between)
// is averaged over a centred window of `width` s (held before the first sample and
// after the last), and the reference is the point of the piecewise-linear path at that
// progress. The path stays the plan's own, whose segments are proven collision-free;
// only the speed along it changes smoothly: each speed jump at a sample becomes a ramp
// of `width`, with no lag (the average is exact, from the running integral).
class SmoothedReference {
 public:
  SmoothedReference(const kinematics::Model& model, const std::vector<ReferenceSample>& samples, double width)
      : width_(width) {
    for (Index b = 1; b < model.bodyCount(); ++b) {
      qIndex_.push_back(model.qIndex[b]);
      vIndex_.push_back(model.vIndex[b]);
    }
    const int n = static_cast<int>(qIndex_.size());
    for (const ReferenceSample& s : samples) {
      Eigen::VectorXd x(2 * n);
      for (int j = 0; j < n; ++j) x[j] = s.q[qIndex_[j]], x[n + j] = s.torques[vIndex_[j]];
      times_.push_back(s.time);
      values_.push_back(std::move(x));
    }
    integrals_.assign(times_.size(), 0.0);
    for (std::size_t k = 1; k < times_.size(); ++k)
      integrals_[k] = integrals_[k - 1] + (times_[k] - times_[k - 1]) * (static_cast<double>(k) - 0.5);
  }
  int joints() const { return static_cast<int>(qIndex_.size()); }

  // Writes the joint positions and torques (value) and the joint rates (rate, first
  // joints() entries) at reference time t.
  void evaluate(double t, Eigen::VectorXd& value, Eigen::VectorXd& rate) const {
    double progress = this->progress(t), speed = 0.0;
    if (width_ > 0.0) {
      progress = (integral(t + 0.5 * width_) - integral(t - 0.5 * width_)) / width_;
      speed = (this->progress(t + 0.5 * width_) - this->progress(t - 0.5 * width_)) / width_;
    }
    const std::size_t last = values_.size() - 1;
    const std::size_t k = std::min(static_cast<std::size_t>(std::max(progress, 0.0)), last > 0 ? last - 1 : 0);
    if (last == 0) {
      value = values_.front();
      rate.setZero(value.size());
      return;
    }
    const double u = std::clamp(progress - static_cast<double>(k), 0.0, 1.0);
    value = values_[k] + u * (values_[k + 1] - values_[k]);
    rate = speed * (values_[k + 1] - values_[k]);
  }

 private:
  // Progress along the samples at time t, and its running integral.
  double progress(double t) const {
    if (t <= times_.front()) return 0.0;
    if (t >= times_.back()) return static_cast<double>(times_.size() - 1);
    const std::size_t k = segment(t);
    const double span = times_[k + 1] - times_[k];
    return static_cast<double>(k) + (span > 0.0 ? (t - times_[k]) / span : 1.0);
  }
  double integral(double t) const {
    if (t <= times_.front()) return 0.0;
    if (t >= times_.back()) return integrals_.back() + (t - times_.back()) * static_cast<double>(times_.size() - 1);
    const std::size_t k = segment(t);
    return integrals_[k] + 0.5 * (t - times_[k]) * (static_cast<double>(k) + progress(t));
  }
  std::size_t segment(double t) const {
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    return it == times_.begin() ? 0 : static_cast<std::size_t>(it - times_.begin()) - 1;
  }

  double width_;
  std::vector<Index> qIndex_, vIndex_;
  std::vector<double> times_;
  std::vector<Eigen::VectorXd> values_;
  std::vector<double> integrals_;
};

// One simulated run following a reference, measured as it goes. Copyable, so that the
// four pushes of a node start from one settled state.
class Run {
 public:
  // Follows `samples` (reference time 0 at simulated time referenceStart), starting
  // at rest in the first sample.
  Run(const MujocoModel& model, const PlanReference& reference, const std::vector<ReferenceSample>& samples,
      const SmoothedReference& smoothed, double referenceStart, const SimulationSettings& settings, double weight)
      : model_(&model), reference_(&reference), samples_(&samples), smoothed_(&smoothed), start_(referenceStart),
        settings_(&settings), weight_(weight), data_(mj_makeData(model.get())) {
    if (!data_) throw std::runtime_error("MuJoCo: cannot allocate the simulation data");
    model.setConfiguration(data_, samples.front().q);
    anchor_.assign(reference.contactNames.size(), Vector3::Zero());
  }
  Run(const Run& other)
      : model_(other.model_), reference_(other.reference_), samples_(other.samples_), smoothed_(other.smoothed_),
        start_(other.start_),
        settings_(other.settings_), weight_(other.weight_), data_(mj_makeData(model_->get())), report_(other.report_),
        cursor_(other.cursor_), steps_(other.steps_), anchor_(other.anchor_), active_(other.active_),
        unplanned_(other.unplanned_) {
    if (!data_) throw std::runtime_error("MuJoCo: cannot allocate the simulation data");
    mj_copyData(data_, model_->get(), other.data_);
  }
  Run& operator=(const Run&) = delete;
  ~Run() { mj_deleteData(data_); }

  // Simulates until `until` (s of simulated time), pushing the waist with `push` (N).
  void advance(double until, const Vector3& push) {
    const mjModel* m = model_->get();
    const int root = model_->mujocoBody(0);
    while (!report_.fell && data_->time < until - 0.5 * m->opt.timestep) {
      control();
      for (int i = 0; i < 3; ++i) data_->xfrc_applied[6 * root + i] = push[i];
      mj_step(m, data_);
      ++steps_;
      if (data_->warning[mjWARN_BADQACC].number > 0 || !std::isfinite(data_->qpos[0]) ||
          !std::isfinite(data_->qpos[2])) {
        report_.unstable = report_.fell = true;
        report_.fallTime = data_->time;
        break;
      }
      if (steps_ % kMeasureEvery == 0) measure();
    }
    for (int i = 0; i < 3; ++i) data_->xfrc_applied[6 * root + i] = 0.0;
    report_.duration = data_->time;
  }

  double time() const { return data_->time; }
  const RunReport& report() const { return report_; }

 private:
  // The segment [cursor_, cursor_ + 1] of the reference at the current time and the
  // fraction along it; before the start or after the end, the end sample held.
  double locate() {
    const std::vector<ReferenceSample>& s = *samples_;
    const double t = data_->time - start_;
    while (cursor_ + 1 < s.size() && s[cursor_ + 1].time <= t) ++cursor_;
    if (cursor_ + 1 >= s.size() || t <= s[cursor_].time) return 0.0;
    const double span = s[cursor_ + 1].time - s[cursor_].time;
    return span > 0.0 ? std::clamp((t - s[cursor_].time) / span, 0.0, 1.0) : 1.0;
  }
  const ReferenceSample& next() const { return (*samples_)[std::min(cursor_ + 1, samples_->size() - 1)]; }

  void control() {
    const kinematics::Model& model = model_->kinematics();
    smoothed_->evaluate(data_->time - start_, value_, rate_);
    const int n = smoothed_->joints();
    for (Index body = 1; body < model.bodyCount(); ++body) {
      const int j = body - 1;
      const double effort = model_->effort(body);
      const double kp = effort / settings_->servoErrorAtEffort, kd = kp * settings_->servoDampingTime;
      const double error = value_[j] - model_->jointPosition(data_, body);
      const double tau = value_[n + j] + kp * error + kd * (rate_[j] - model_->jointVelocity(data_, body));
      model_->control(data_, body) = std::clamp(tau, -effort, effort);
    }
  }

  void measure() {
    const kinematics::Model& model = model_->kinematics();
    const mjModel* m = model_->get();
    const double alpha = locate();
    const ReferenceSample& a = (*samples_)[cursor_];
    const ReferenceSample& b = next();

    // Waist against the plan.
    if (model.hasFreeFlyer()) {
      const Vector3 planned = a.q.head<3>() + alpha * (b.q.head<3>() - a.q.head<3>());
      const Eigen::Quaterniond plannedRotation = rootOrientation(a.q).slerp(alpha, rootOrientation(b.q));
      const Vector3 actual(data_->qpos[0], data_->qpos[1], data_->qpos[2]);
      const Eigen::Quaterniond actualRotation(data_->qpos[3], data_->qpos[4], data_->qpos[5], data_->qpos[6]);
      const double error = (actual - planned).norm();
      const double tilt = plannedRotation.angularDistance(actualRotation.normalized());
      report_.finalWaistError = error;
      report_.maxWaistError = std::max(report_.maxWaistError, error);
      report_.maxTilt = std::max(report_.maxTilt, tilt);
      if (error > settings_->fallDrift || tilt > settings_->fallTilt) {
        report_.fell = true;
        report_.fallTime = data_->time;
        return;
      }
    }

    // Slip of the contacts loaded over the whole segment.
    std::vector<char> nowActive(anchor_.size(), 0);
    for (const HeldContact& c : a.contacts) {
      if (!c.loaded || c.id >= static_cast<int>(anchor_.size())) continue;
      const bool stays = std::any_of(b.contacts.begin(), b.contacts.end(),
                                     [&](const HeldContact& d) { return d.id == c.id && d.loaded; });
      if (!stays) continue;
      const kinematics::Frame& frame = model.frames[c.frame];
      const int mb = model_->mujocoBody(frame.body);
      const Vector3 inBody = frame.bodyFromFrame.act(c.pointInFrame);
      const Vector3 world = Eigen::Map<const Vector3>(data_->xpos + 3 * mb) + RowMajor3(data_->xmat + 9 * mb) * inBody;
      nowActive[c.id] = 1;
      if (!std::count(active_.begin(), active_.end(), c.id)) {
        anchor_[c.id] = world;
        continue;
      }
      const double slip = (world - anchor_[c.id]).norm();
      if (slip > report_.maxSlip) {
        report_.maxSlip = slip;
        report_.slipContact = reference_->contactNames[c.id];
      }
    }
    active_.clear();
    for (std::size_t id = 0; id < nowActive.size(); ++id)
      if (nowActive[id]) active_.push_back(static_cast<int>(id));

    // Contacts no neighbouring sample plans.
    const std::vector<ReferenceSample>& s = *samples_;
    const std::size_t from = cursor_ > 0 ? cursor_ - 1 : 0, to = std::min(cursor_ + 2, s.size() - 1);
    for (int i = 0; i < data_->ncon; ++i) {
      const mjContact& contact = data_->contact[i];
      mjtNum force[6];
      mj_contactForce(m, data_, i, force);
      if (force[0] < settings_->unplannedForce * weight_) continue;
      const int bodyA = model_->robotBodyOfGeom(contact.geom1), bodyB = model_->robotBodyOfGeom(contact.geom2);
      const int objectA = model_->obstacleOfGeom(contact.geom1), objectB = model_->obstacleOfGeom(contact.geom2);
      const int body = bodyA >= 0 ? bodyA : bodyB;
      const int object = objectA >= 0 ? objectA : objectB;
      bool planned = false;
      if (body >= 0 && object >= 0) {
        for (std::size_t k = from; k <= to && !planned; ++k)
          for (const HeldContact& c : s[k].contacts)
            planned = planned || (c.obstacle == object && model.frames[c.frame].body == body);
      }
      if (planned) continue;
      report_.maxUnplannedForce = std::max(report_.maxUnplannedForce, static_cast<double>(force[0]));
      const int other = object >= 0 ? -1 - object : std::max(bodyA, bodyB);
      const std::pair<int, int> key(std::min(bodyA, bodyB) >= 0 ? std::min(bodyA, bodyB) : body, other);
      if (unplanned_.insert(key).second) {
        ++report_.unplannedContacts;
        if (report_.firstUnplanned.empty()) {
          char at[32];
          std::snprintf(at, sizeof at, " at %.2f s", data_->time);
          report_.firstUnplanned = model.bodyNames[key.first] + " on " +
                                   (object >= 0 ? reference_->obstacles[object].name : model.bodyNames[other]) + at;
        }
      }
    }
  }

  const MujocoModel* model_;
  const PlanReference* reference_;
  const std::vector<ReferenceSample>* samples_;
  const SmoothedReference* smoothed_;
  double start_;
  const SimulationSettings* settings_;
  double weight_;
  mjData* data_;
  RunReport report_;
  std::size_t cursor_ = 0;
  long steps_ = 0;
  std::vector<Vector3> anchor_;
  std::vector<int> active_;
  std::set<std::pair<int, int>> unplanned_;
  Eigen::VectorXd value_, rate_;
};

// The motion: the start held, then the samples.
RunReport playMotion(const MujocoModel& model, const PlanReference& reference, const SimulationSettings& settings,
                     double weight) {
  const SmoothedReference smoothed(model.kinematics(), reference.motion, settings.referenceSmoothing);
  Run run(model, reference, reference.motion, smoothed, settings.startHold, settings, weight);
  run.advance(settings.startHold + reference.motion.back().time - reference.motion.front().time + 0.5, Vector3::Zero());
  return run.report();
}

NodeReport holdNode(const MujocoModel& model, const PlanReference& reference, int node,
                    const SimulationSettings& settings, double weight, double pushForce) {
  const std::vector<ReferenceSample> held(1, reference.nodes[node]);
  NodeReport out;
  out.node = node;
  const SmoothedReference smoothed(model.kinematics(), held, 0.0);
  Run settled(model, reference, held, smoothed, 0.0, settings, weight);
  settled.advance(settings.settleTime, Vector3::Zero());
  out.settle = settled.report();
  out.heldUnpushed = withinTolerances(out.settle, settings);
  const Vector3 directions[4] = {Vector3::UnitX(), -Vector3::UnitX(), Vector3::UnitY(), -Vector3::UnitY()};
  out.holds = out.heldUnpushed;
  for (int d = 0; d < 4; ++d) {
    Run pushed(settled);
    pushed.advance(settings.settleTime + settings.pushDuration, pushForce * directions[d]);
    pushed.advance(settings.settleTime + settings.pushDuration + settings.recoverTime, Vector3::Zero());
    out.pushes[d] = pushed.report();
    out.holds = out.holds && withinTolerances(out.pushes[d], settings);
  }
  return out;
}

}  // namespace

void SimulationSettings::validate() const {
  model.validate();
  auto require = [](bool ok, const char* field, const char* expected) {
    if (!ok) throw std::invalid_argument(std::string("simulation settings: ") + field + ": expected " + expected);
  };
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  auto nonNegative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  require(positive(servoErrorAtEffort), "servo_error_at_effort", "an angle > 0");
  require(nonNegative(servoDampingTime), "servo_damping_time", "a time >= 0");
  require(nonNegative(startHold), "start_hold", "a time >= 0");
  require(nonNegative(referenceSmoothing), "reference_smoothing", "a time >= 0");
  require(std::isfinite(pushForce), "push", "a finite force (negative: the weight fraction)");
  require(nonNegative(pushWeightFraction), "push_weight_fraction", "a fraction >= 0");
  require(nonNegative(pushDuration) && nonNegative(settleTime) && nonNegative(recoverTime), "push_duration",
          "times >= 0");
  require(positive(waistTolerance) && positive(slipTolerance), "waist_tolerance", "distances > 0");
  require(nonNegative(unplannedForce), "unplanned_force", "a fraction >= 0");
  require(positive(fallDrift) && positive(fallTilt), "fall_drift", "a distance and an angle > 0");
  require(threads >= 0 && threads <= 1024, "threads", "0 (all cores) to 1024");
}

bool withinTolerances(const RunReport& run, const SimulationSettings& settings) {
  return !run.fell && run.finalWaistError <= settings.waistTolerance && run.maxSlip <= settings.slipTolerance &&
         run.unplannedContacts == 0;
}

bool SimulationReport::passed() const {
  const bool motionPasses = !motionPlayed || (motionComplete && motionFollowed);
  return (motionPlayed || !nodes.empty()) && motionPasses && nodesHolding == static_cast<int>(nodes.size());
}

namespace {

std::string describe(const RunReport& run, const SimulationSettings& settings) {
  char text[256];
  std::string out;
  if (run.fell) {
    std::snprintf(text, sizeof text, "%s at %.2f s; ", run.unstable ? "simulation diverged" : "FELL", run.fallTime);
    out += text;
  }
  std::snprintf(text, sizeof text, "waist error max %.1f mm (end %.1f mm), tilt max %.2f deg, slip max %.1f mm%s%s",
                1e3 * run.maxWaistError, 1e3 * run.finalWaistError, run.maxTilt * 180.0 / M_PI, 1e3 * run.maxSlip,
                run.slipContact.empty() ? "" : " (", run.slipContact.empty() ? "" : (run.slipContact + ")").c_str());
  out += text;
  if (run.unplannedContacts > 0) {
    std::snprintf(text, sizeof text, ", %d unplanned contact%s (first: %s, max %.0f N)", run.unplannedContacts,
                  run.unplannedContacts == 1 ? "" : "s", run.firstUnplanned.c_str(), run.maxUnplannedForce);
    out += text;
  }
  (void)settings;
  return out;
}

}  // namespace

std::string briefReport(const SimulationReport& report, const SimulationSettings& settings, int nodeLines) {
  char text[256];
  std::string out;
  char nodes[160] = "nodes not checked";
  if (!report.nodes.empty()) {
    std::snprintf(nodes, sizeof nodes, "%d of %zu nodes hold under a %.1f N push (%.0f %% of the weight) in four directions",
                  report.nodesHolding, report.nodes.size(), report.pushForce, 100.0 * report.pushForce / report.weight);
  }
  std::snprintf(text, sizeof text, "%s: motion %s, %s; %.1f s of wall time\n", report.passed() ? "PASSED" : "NOT PASSED",
                !report.motionPlayed ? "not played"
                : report.motionFollowed ? (report.motionComplete ? "followed" : "followed as far as the plan goes")
                                        : "not followed",
                nodes, report.seconds);
  out += text;
  if (report.motionPlayed) {
    std::snprintf(text, sizeof text, "  motion (%.1f s%s): ", report.motion.duration,
                  report.motionComplete ? "" : ", the plan's motion is incomplete");
    out += text + describe(report.motion, settings) + "\n";
  }
  int lines = 0;
  static const char* directions[4] = {"+x", "-x", "+y", "-y"};
  for (const NodeReport& node : report.nodes) {
    if (node.holds) continue;
    if (lines++ >= nodeLines) {
      out += "  ...\n";
      break;
    }
    std::snprintf(text, sizeof text, "  node %d: ", node.node);
    out += text;
    if (!node.heldUnpushed) {
      out += "does not hold unpushed: " + describe(node.settle, settings) + "\n";
      continue;
    }
    for (int d = 0; d < 4; ++d) {
      if (withinTolerances(node.pushes[d], settings)) continue;
      out += std::string("pushed ") + directions[d] + ": " + describe(node.pushes[d], settings) + "\n";
      break;
    }
  }
  return out;
}

SimulationReport simulatePlan(const MujocoModel& model, const PlanReference& reference,
                              const SimulationSettings& settings) {
  settings.validate();
  const auto started = std::chrono::steady_clock::now();
  const mjModel* m = model.get();
  SimulationReport report;
  report.weight = model.kinematics().totalMass * -m->opt.gravity[2];
  report.pushForce = settings.pushForce >= 0.0 ? settings.pushForce : settings.pushWeightFraction * report.weight;
  report.motionComplete = reference.motionComplete;
  if (settings.nodes) report.nodes.resize(reference.nodes.size());

  // Tasks: the motion (task 0, when asked) and one per node, spread over the threads.
  const int motionTasks = settings.motion ? 1 : 0;
  const int tasks = motionTasks + static_cast<int>(report.nodes.size());
  std::atomic<int> nextTask{0};
  std::vector<std::exception_ptr> errors;
  std::mutex errorsMutex;
  auto work = [&] {
    for (int task = nextTask++; task < tasks; task = nextTask++) {
      try {
        if (task < motionTasks) {
          report.motion = playMotion(model, reference, settings, report.weight);
        } else {
          report.nodes[task - motionTasks] =
              holdNode(model, reference, task - motionTasks, settings, report.weight, report.pushForce);
        }
      } catch (...) {
        const std::lock_guard lock(errorsMutex);
        errors.push_back(std::current_exception());
      }
    }
  };
  const int threads = std::max(1, std::min(settings.threads > 0 ? settings.threads
                                                                 : static_cast<int>(std::thread::hardware_concurrency()),
                                           tasks));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (!errors.empty()) std::rethrow_exception(errors.front());

  if (settings.motion) {
    report.motionPlayed = true;
    const RunReport& run = report.motion;
    report.motionFollowed = !run.fell && run.maxWaistError <= settings.waistTolerance &&
                            run.maxSlip <= settings.slipTolerance && run.unplannedContacts == 0;
  }
  for (const NodeReport& node : report.nodes) report.nodesHolding += node.holds;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

}  // namespace stance::physics
