// The sons of a node: removals then additions within reach, each with an index that
// does not depend on which removal sons are left out (the seed's jitter is drawn from
// it, and a speculative batch, made with a smaller tree, leaves out fewer).
#include <gtest/gtest.h>

#include "../../planner/src/son_candidates.hpp"
#include "stance/kinematics/kinematics.hpp"

namespace stance::planner::detail {
namespace {

Scenario scenario(const std::string& name) {
  return loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

TEST(SonCandidates, LeftOutRemovalsKeepTheOtherSonsIndices) {
  const Scenario s = scenario("default");
  ASSERT_EQ(s.startContacts.size(), 2u);  // both feet
  kinematics::Data data(s.robot->model);
  kinematics::forwardKinematics(s.robot->model, data, s.startPosture);

  int leftOut = -1;
  const std::vector<SonCandidate> all = sonCandidates(s, s.startContacts, data, nullptr, leftOut);
  EXPECT_EQ(leftOut, 0);
  // Two removals (one foot each) come first, then whatever may be added.
  ASSERT_GE(all.size(), 2u);
  for (std::size_t k = 0; k < all.size(); ++k) EXPECT_EQ(all[k].index, k);
  EXPECT_EQ(all[0].contacts.size(), 1u);
  EXPECT_EQ(all[1].contacts.size(), 1u);

  // Leave out the first removal: the second keeps index 1, and so does every later son.
  const int firstKept = all[1].contacts[0].robotSurface;
  const std::vector<SonCandidate> some = sonCandidates(
      s, s.startContacts, data, [&](const ContactSet& c) { return c[0].robotSurface != firstKept; }, leftOut);
  EXPECT_EQ(leftOut, 1);
  ASSERT_EQ(some.size(), all.size() - 1);
  for (std::size_t k = 0; k < some.size(); ++k) {
    EXPECT_EQ(some[k].index, all[k + 1].index);
    EXPECT_EQ(some[k].contacts.size(), all[k + 1].contacts.size());
  }
}

TEST(SonCandidates, AFootInTheAirMayBeAddedWhereItReaches) {
  const Scenario s = scenario("default");
  kinematics::Data data(s.robot->model);
  kinematics::forwardKinematics(s.robot->model, data, s.startPosture);
  const ContactSet oneFoot(s.startContacts.begin(), s.startContacts.begin() + 1);
  int leftOut = -1;
  const std::vector<SonCandidate> sons = sonCandidates(s, oneFoot, data, nullptr, leftOut);
  // One contact: no removal son; the other foot on the floor is one addition.
  ASSERT_FALSE(sons.empty());
  for (const SonCandidate& son : sons) {
    ASSERT_EQ(son.contacts.size(), 2u);
    EXPECT_EQ(son.contacts[0].robotSurface, oneFoot[0].robotSurface);
    EXPECT_NE(son.contacts[1].robotSurface, oneFoot[0].robotSurface);
    EXPECT_FALSE(son.contacts[1].fixed);  // placed by the posture generator
  }
  EXPECT_EQ(sons[0].index, 0u);
}

// With the soles as not-alone surfaces, the set left when one foot is lifted (the
// other sole alone) is not a son; the sons after it keep their indices.
TEST(SonCandidates, SetsOfNotAloneSurfacesOnlyAreNotSons) {
  Scenario s = scenario("default");
  kinematics::Data data(s.robot->model);
  kinematics::forwardKinematics(s.robot->model, data, s.startPosture);
  int leftOut = -1;
  const std::vector<SonCandidate> all = sonCandidates(s, s.startContacts, data, nullptr, leftOut);
  s.notAlone = {s.startContacts[0].robotSurface};
  const std::vector<SonCandidate> some = sonCandidates(s, s.startContacts, data, nullptr, leftOut);
  // Lifting the second foot leaves the first alone: that son (index 1) is gone.
  ASSERT_EQ(some.size(), all.size() - 1);
  EXPECT_EQ(some[0].index, 0u);
  ASSERT_EQ(some[0].contacts.size(), 1u);
  EXPECT_EQ(some[0].contacts[0].robotSurface, s.startContacts[1].robotSurface);
  for (std::size_t k = 1; k < some.size(); ++k) EXPECT_EQ(some[k].index, all[k + 1].index);
  // Both soles not alone: no removal son at all (the additions are not affected).
  s.notAlone = {s.startContacts[0].robotSurface, s.startContacts[1].robotSurface};
  const std::vector<SonCandidate> none = sonCandidates(s, s.startContacts, data, nullptr, leftOut);
  ASSERT_EQ(none.size(), all.size() - 2);
  for (const SonCandidate& son : none) EXPECT_EQ(son.contacts.size(), 3u);
}

}  // namespace
}  // namespace stance::planner::detail
