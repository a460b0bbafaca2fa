#include "transition_posture.hpp"

#include <algorithm>
#include <stdexcept>

namespace stance::planner::detail {

PostureRequest transitionRequest(const ContactSet& father, const Eigen::VectorXd& fatherWitness, const ContactSet& son,
                                 const Eigen::VectorXd& sonWitness, const std::vector<std::shared_ptr<const Task>>& tasks,
                                 double clearance) {
  const bool adding = son.size() > father.size();
  const ContactSet& larger = adding ? son : father;
  const ContactSet& smaller = adding ? father : son;
  PostureRequest request;
  request.tasks = tasks;
  request.start = adding ? sonWitness : fatherWitness;
  request.reference = request.start;
  for (const Contact& c : smaller) {
    // Held where the father holds it (the son's placement is within the re-check's
    // tolerance of it).
    const auto inFather = std::find_if(father.begin(), father.end(), [&](const Contact& d) { return c.sameSurfaces(d); });
    Contact held = inFather != father.end() ? *inFather : c;
    held.fixed = true;
    held.loaded = true;
    held.clearance = 0.0;
    request.contacts.push_back(held);
  }
  for (const Contact& c : larger) {
    if (std::any_of(smaller.begin(), smaller.end(), [&](const Contact& d) { return c.sameSurfaces(d); })) continue;
    Contact moving = c;
    moving.fixed = true;
    moving.loaded = false;
    moving.clearance = clearance;
    request.contacts.push_back(moving);
  }
  if (request.contacts.size() != larger.size()) {
    throw std::invalid_argument("transition: the two contact sets do not differ by exactly one contact");
  }
  return request;
}

}  // namespace stance::planner::detail
