#pragma once
// The sons a node of the contact-set tree may have: each of its contacts removed
// (when it has more than one), then each candidate robot surface not in contact added
// on each candidate environment surface within reach, except sets made of the
// scenario's not-alone surfaces only. Each son has a key made of what it changes
// (the contact removed, or the surfaces of the one added), so that what is drawn from
// it (the seed's jitter) is the same whichever other sons are listed or left out: by
// the scenario's candidates, the reach filter, or the tree (known duplicates).
#include <cstddef>
#include <functional>
#include <vector>

#include "stance/kinematics/model.hpp"
#include "stance/planner/scenario.hpp"

namespace stance::planner::detail {

struct SonCandidate {
  ContactSet contacts;
  std::size_t key = 0;  // unique among the father's sons; see sonKey()
};

// A son's key: the robot surface of the contact it removes, or the robot and
// environment surfaces of the one it adds.
std::size_t sonKey(int robotSurface, int addedOnEnvironmentSurface = -1);

// `data` holds the father's forward kinematics. A removal son for which `leaveOut`
// is true is not listed (and counted in `leftOut`).
std::vector<SonCandidate> sonCandidates(const Scenario& scenario, const ContactSet& father,
                                        const kinematics::Data& data,
                                        const std::function<bool(const ContactSet&)>& leaveOut, int& leftOut);

}  // namespace stance::planner::detail
