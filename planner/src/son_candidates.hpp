#pragma once
// The sons a node of the contact-set tree may have: each of its contacts removed
// (when it has more than one), then each candidate robot surface not in contact added
// on each candidate environment surface within reach, except sets made of the
// scenario's not-alone surfaces only. Each son has an index among all
// of them that does not depend on which are left out, so that what is drawn from it
// (the seed's jitter) is the same whenever the list is made.
#include <cstddef>
#include <functional>
#include <vector>

#include "stance/kinematics/model.hpp"
#include "stance/planner/scenario.hpp"

namespace stance::planner::detail {

struct SonCandidate {
  ContactSet contacts;
  std::size_t index = 0;  // among all the father's sons, left-out ones included
};

// `data` holds the father's forward kinematics. A removal son for which `leaveOut`
// is true is not listed (and counted in `leftOut`); the others keep their index.
std::vector<SonCandidate> sonCandidates(const Scenario& scenario, const ContactSet& father,
                                        const kinematics::Data& data,
                                        const std::function<bool(const ContactSet&)>& leaveOut, int& leftOut);

}  // namespace stance::planner::detail
