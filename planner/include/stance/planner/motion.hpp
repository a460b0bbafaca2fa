#pragma once
/// @file
/// The motion between stances: for each pair of consecutive plan nodes, a quasi-static
/// whole-body trajectory that a position-controlled robot can follow.
///
/// Contacts both nodes share stay where they are for the whole transition. A contact
/// that is added travels to a point `clearance` above its new place, comes down along
/// the surface normal with the robot balanced on the contacts it already had, and only
/// then takes weight (the robot shifts its CoM with every contact held). A contact
/// that is removed first gives its weight up (every contact held), then lifts off along
/// the normal by `clearance` and travels to where the next node has it. Where the body
/// cannot rise straight by `clearance`, it does by a third of it; where it cannot rise
/// straight at all (a knee pad whose shank is folded against the thigh, the foot's end
/// of the shank on the floor), it tilts off: every vertex of its polygon at least that
/// high above the surface, in any pose (Contact::onlyAbove). The first of these from
/// which the whole transition can be made is kept. A travel that cannot be made
/// straight (a hand that would have to slide round a table's edge) goes again through
/// a posture on the way with the free limbs drawn to the start posture's joint angles;
/// a phase with constant contacts (a travel, a weight shift) that neither makes goes
/// round the obstacles by a bidirectional RRT on the postures that hold its contacts
/// (constrained_connect.hpp). Each phase is
/// a string of waypoints, each a posture-generator solve warm-started from the last
/// and drawn to the phase's straight line in configuration space, so every waypoint
/// keeps the held contacts, robust balance (the scenario's margins) on the contacts
/// that carry the robot, the joint and torque limits and the collision margins.
///
/// Between consecutive waypoints the robot follows the straight line in configuration
/// space. No point of the robot moves farther along it than a bound from the joint
/// motions and link lengths (swept_clearance.hpp); every collision pair is proven at
/// least half its collision margin apart on every segment from its distances at the
/// ends and that bound, subdividing where needed, and where it cannot be a solved
/// waypoint is inserted: nothing passes through an obstacle between samples. Timing:
/// each segment lasts long enough for every joint to stay within `speedFraction` of its
/// URDF velocity limit, every collision shape's centre below `maxPointSpeed` and the
/// centre of mass below `maxComSpeed`. The last makes the motion quasi-static in fact:
/// a controller that rounds the corners of the sampled path over half a second (as a
/// trajectory generator does; stance simulate does so) accelerates the CoM by at most
/// 2 x 0.025 / 0.5 = 0.1 m/s^2, which moves the ZMP a h / g = 8 mm (at h = 0.75 m) off
/// the CoM's projection: less than half the default 2 cm balance margin.
///
/// A transition that cannot be made (no key posture, a waypoint without a solution, a
/// segment that cannot be proven clear) is reported with its reason; the plan's motion
/// is then incomplete and says which transition failed. By default the planner makes
/// this motion itself, for the paths it proposes, and repairs or refuses the steps it
/// cannot make (PlannerSettings::transitions), so its plans come with their whole
/// motion; planMotion is for the other settings and for plans read back.
#include <stop_token>
#include <string>
#include <vector>

#include "stance/planner/plan.hpp"
#include "stance/planner/scenario.hpp"
#include "stance/planner/thread_pool.hpp"

namespace stance::planner {

/// The motion's data (MotionSample, Transition, Motion) are in plan.hpp.
struct MotionSettings {
  double clearance = 0.03;      ///< lift-off and landing height along the normal (m)
  double waypointStep = 0.1;    ///< bound on any point's motion between solved waypoints (m); the
                                ///< clearance proof inserts more where it needs them
  double speedFraction = 0.5;   ///< of each joint's URDF velocity limit
  double maxPointSpeed = 0.2;   ///< m/s, any point of the robot (quasi-static)
  double maxComSpeed = 0.025;   ///< m/s, the centre of mass
  int maxSubdivisions = 12;     ///< bisections of a segment when proving it clear
  int threads = 0;              ///< transitions in parallel; 0: every core
  /// "" when usable, else what is wrong, naming the field.
  std::string validate() const;
};

/// Once `stop` is requested (from any thread), the transitions under way and the ones
/// left fail with "interrupted" within a solver iteration, and the motion returns
/// incomplete.
Motion planMotion(const Scenario& scenario, const Plan& plan, const MotionSettings& settings = {},
                  std::stop_token stop = {}, ThreadPool* pool = nullptr);

}  // namespace stance::planner
