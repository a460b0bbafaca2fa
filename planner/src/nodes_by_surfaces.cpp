#include "nodes_by_surfaces.hpp"

#include <algorithm>

namespace stance::planner::detail {

void NodesBySurfaces::makeKey(const ContactSet& contacts) {
  key_.clear();
  for (const Contact& c : contacts) {
    key_.push_back((static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.robotSurface)) << 32) |
                   static_cast<std::uint32_t>(c.environmentSurface));
  }
  std::sort(key_.begin(), key_.end());
}

void NodesBySurfaces::add(const ContactSet& contacts, int id) {
  makeKey(contacts);
  groups_[key_].push_back(id);
}

const std::vector<int>& NodesBySurfaces::find(const ContactSet& contacts) {
  makeKey(contacts);
  const auto it = groups_.find(key_);
  return it == groups_.end() ? none_ : it->second;
}

}  // namespace stance::planner::detail
