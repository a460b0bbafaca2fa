#include "nodes_by_surfaces.hpp"

#include <algorithm>

namespace stance::planner::detail {

void surfaceSetKey(const ContactSet& contacts, std::vector<std::uint64_t>& key) {
  key.clear();
  for (const Contact& c : contacts) {
    key.push_back((static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.robotSurface)) << 32) |
                   static_cast<std::uint32_t>(c.environmentSurface));
  }
  std::sort(key.begin(), key.end());
}

void NodesBySurfaces::add(const ContactSet& contacts, int id) {
  surfaceSetKey(contacts, key_);
  groups_[key_].push_back(id);
}

const std::vector<int>& NodesBySurfaces::find(const ContactSet& contacts) {
  surfaceSetKey(contacts, key_);
  const auto it = groups_.find(key_);
  return it == groups_.end() ? none_ : it->second;
}

}  // namespace stance::planner::detail
