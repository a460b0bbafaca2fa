#pragma once
/// @file
/// A plan played in MuJoCo: does the robot follow it, and does every node hold when
/// pushed?
///
/// Control is what a position-controlled humanoid runs: per joint, the plan's static
/// torque as feed-forward plus a PD servo on the planned joint position and velocity,
/// clamped to the effort limit. Kp = effort / servoErrorAtEffort (the servo reaches its
/// limit at that error, 1 degree by default, the stiffness of a harmonic-drive joint),
/// Kd = Kp x servoDampingTime. The servos follow the plan's sampled path averaged over a
/// centred window of referenceSmoothing, the corners rounded as a robot's trajectory
/// generator rounds them (the plan's timing is made for it: planner/motion.hpp). The
/// root is free: balance comes from the contacts alone.
///
/// Two kinds of run, both measured against the plan:
///  - the motion: the start held for startHold, then the samples in time (q and torques
///    linear between samples);
///  - every node: its witness held for settleTime, then a horizontal push of pushForce
///    (default 5 % of the robot's weight) on the waist for pushDuration in +x, -x, +y,
///    -y (four runs from the settled state), then recoverTime more.
/// A run falls when the waist drifts fallDrift from the plan or tilts fallTilt; it stops
/// there. Contact slip: the drift of a loaded contact's reference point from where it
/// was when the contact became loaded. An unplanned contact: a scene or self contact
/// pressing harder than unplannedForce x weight between a robot body and an object
/// that no contact held by the neighbouring samples joins.
#include <array>
#include <string>
#include <vector>

#include "stance/physics/mujoco_model.hpp"
#include "stance/physics/plan_reference.hpp"

namespace stance::physics {

struct SimulationSettings {
  ModelSettings model;
  double servoErrorAtEffort = 0.0175;  ///< rad (1 degree)
  double servoDampingTime = 0.02;      ///< s
  double startHold = 0.5;              ///< s
  double referenceSmoothing = 0.5;     ///< s, the window the servo reference is averaged over
  double pushForce = -1.0;             ///< N; negative: pushWeightFraction x weight
  double pushWeightFraction = 0.05;
  double pushDuration = 0.2;           ///< s
  double settleTime = 1.0;             ///< s
  double recoverTime = 1.5;            ///< s
  double waistTolerance = 0.03;        ///< m, followed / held within this of the plan
  double slipTolerance = 0.01;         ///< m
  double unplannedForce = 0.02;        ///< fraction of the weight
  double fallDrift = 0.25;             ///< m
  double fallTilt = 0.5;               ///< rad
  bool motion = true;                  ///< play the motion
  bool nodes = true;                   ///< hold and push every node
  int threads = 0;                     ///< 0: all cores

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// What one run measured.
struct RunReport {
  double duration = 0.0;        ///< simulated s (up to the fall, if any)
  bool fell = false;
  bool unstable = false;        ///< MuJoCo diverged (a bad model or contact): counted as a fall
  double fallTime = 0.0;
  double maxWaistError = 0.0;   ///< m, waist position against the plan's
  double maxTilt = 0.0;         ///< rad, waist orientation against the plan's
  double finalWaistError = 0.0; ///< m, at the end
  double maxSlip = 0.0;         ///< m
  std::string slipContact;      ///< the contact that slipped most
  int unplannedContacts = 0;    ///< (body, object) pairs that touched unplanned
  std::string firstUnplanned;   ///< "LARM_LINK5 on table at 3.2 s"
  double maxUnplannedForce = 0.0;  ///< N
};

struct NodeReport {
  int node = 0;
  RunReport settle;
  std::array<RunReport, 4> pushes;  ///< +x, -x, +y, -y
  bool heldUnpushed = false;
  bool holds = false;               ///< held unpushed and after every push
};

struct SimulationReport {
  double weight = 0.0;       ///< N
  double pushForce = 0.0;    ///< N
  bool motionPlayed = false;
  bool motionComplete = false;  ///< the plan's motion reaches the last node
  RunReport motion;
  bool motionFollowed = false;  ///< no fall, waist within tolerance, no slip, no unplanned contact
  std::vector<NodeReport> nodes;
  int nodesHolding = 0;
  double seconds = 0.0;      ///< wall time

  /// Everything checked passed: the motion (when played) followed in full, every node
  /// (when pushed) held.
  bool passed() const;
};

SimulationReport simulatePlan(const MujocoModel& model, const PlanReference& reference,
                              const SimulationSettings& settings = {});

/// The report as a user reads it: a verdict line, the motion's figures, the nodes that
/// do not hold and why (at most `nodeLines` of them).
std::string briefReport(const SimulationReport& report, const SimulationSettings& settings, int nodeLines = 20);

/// The report as JSON ("format": "stance-simulation"): the verdict, the tolerances,
/// the motion's run and every node's settle and push runs (SI units, radians).
std::string reportJson(const SimulationReport& report, const SimulationSettings& settings);

/// True when the run meets the settings' tolerances (no fall, waist, slip, unplanned).
bool withinTolerances(const RunReport& run, const SimulationSettings& settings);

}  // namespace stance::physics
