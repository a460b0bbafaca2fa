// The duplicate test's index: nodes grouped by their contact surfaces, whatever the
// contacts' order and placements.
#include <gtest/gtest.h>

#include "../../planner/src/nodes_by_surfaces.hpp"

namespace stance::planner::detail {
namespace {

Contact contact(int robotSurface, int environmentSurface, double x) {
  Contact c;
  c.robotSurface = robotSurface;
  c.environmentSurface = environmentSurface;
  c.fixed = true;
  c.worldFromRobotSurface.translation = kinematics::Vector3(x, 0.0, 0.0);
  return c;
}

TEST(NodesBySurfaces, GroupsBySurfaceSetInAnyOrderAndPlacement) {
  NodesBySurfaces index;
  EXPECT_TRUE(index.find({contact(0, 0, 0.0)}).empty());
  index.add({contact(0, 0, 0.0), contact(1, 0, 0.2)}, 0);
  index.add({contact(0, 0, 0.0)}, 1);
  index.add({contact(1, 0, 0.5), contact(0, 0, 0.3)}, 2);  // node 0's surfaces, other order
  index.add({contact(0, 1, 0.0), contact(1, 0, 0.2)}, 3);  // robot surface 0 on another surface
  index.add({contact(1, 0, 0.0), contact(0, 0, 0.0), contact(2, 2, 0.0)}, 4);

  EXPECT_EQ(index.find({contact(0, 0, 9.0), contact(1, 0, 9.0)}), (std::vector<int>{0, 2}));
  EXPECT_EQ(index.find({contact(1, 0, 9.0), contact(0, 0, 9.0)}), (std::vector<int>{0, 2}));
  EXPECT_EQ(index.find({contact(0, 0, 1.0)}), (std::vector<int>{1}));
  EXPECT_EQ(index.find({contact(1, 0, 0.2), contact(0, 1, 0.0)}), (std::vector<int>{3}));
  EXPECT_EQ(index.find({contact(2, 2, 0.0), contact(0, 0, 0.0), contact(1, 0, 0.0)}), (std::vector<int>{4}));
  // Robot surface 1 on environment surface 0 is not robot surface 0 on 1.
  EXPECT_TRUE(index.find({contact(1, 0, 0.0)}).empty());
  EXPECT_TRUE(index.find({contact(0, 1, 0.0), contact(1, 1, 0.0)}).empty());
  EXPECT_TRUE(index.find({}).empty());
}

}  // namespace
}  // namespace stance::planner::detail
