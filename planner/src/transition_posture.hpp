#pragma once
// The posture at which a contact is made or broken (Hauser et al. 2008; Bouyarmane &
// Kheddar 2012): every contact of the larger of two consecutive sets held where it
// is, the robot balanced on the smaller set alone. Adding a contact, it is the moment
// the body touches down before it takes weight; removing one, the moment the body
// has given its weight up and is about to lift off. With a clearance, the moving
// body hovers that far off its surface instead (just before landing, just after
// lifting off). A son whose transition posture does not exist cannot be reached
// quasi-statically from its father.
#include "stance/planner/posture_generator.hpp"

namespace stance::planner::detail {

// The request for the transition posture between a father (contacts, witness) and a
// son that differs by one contact; starts and is drawn to the witness of the larger
// set. `moving` receives the index of the unloaded contact in the request.
PostureRequest transitionRequest(const ContactSet& father, const Eigen::VectorXd& fatherWitness, const ContactSet& son,
                                 const Eigen::VectorXd& sonWitness, const std::vector<std::shared_ptr<const Task>>& tasks,
                                 double clearance);

}  // namespace stance::planner::detail
