#pragma once
// The tree's nodes grouped by their set of contact surfaces (which robot surface on
// which environment surface, placements aside). Only nodes with a son's set can be
// too close to it, so the duplicate test looks at that group instead of the whole
// tree: with 20 000 nodes a scan of all of them per son cost more than the son.
#include <cstdint>
#include <map>
#include <vector>

#include "stance/planner/contact.hpp"

namespace stance::planner::detail {

// A contact set's surfaces, placements aside: its (robot surface, environment
// surface) codes, sorted, in `key`.
void surfaceSetKey(const ContactSet& contacts, std::vector<std::uint64_t>& key);

class NodesBySurfaces {
 public:
  void add(const ContactSet& contacts, int id);
  // The ids of the nodes whose surface set is that of `contacts`, in the order added
  // (empty if none). Valid until the next add().
  const std::vector<int>& find(const ContactSet& contacts);

 private:
  std::map<std::vector<std::uint64_t>, std::vector<int>> groups_;
  std::vector<std::uint64_t> key_;
  const std::vector<int> none_;
};

}  // namespace stance::planner::detail
