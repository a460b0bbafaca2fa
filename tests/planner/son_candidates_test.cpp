// The sons of a node: removals then additions within reach, each with a key made of
// what it changes, so that it does not depend on which other sons are listed or left
// out (the seed's jitter is drawn from it, and a speculative batch, made with a
// smaller tree, leaves out fewer).
#include <gtest/gtest.h>

#include <algorithm>

#include "../../planner/src/son_candidates.hpp"
#include "stance/formats/scenario_file.hpp"
#include "stance/kinematics/kinematics.hpp"

namespace stance::planner::detail {
namespace {

Scenario scenario(const std::string& name) {
  return formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

TEST(SonCandidates, LeftOutRemovalsKeepTheOtherSonsKeys) {
  const Scenario s = scenario("default");
  ASSERT_EQ(s.startContacts.size(), 2u);  // both feet
  kinematics::Data data(s.robot->model);
  kinematics::forwardKinematics(s.robot->model, data, s.startPosture);

  int leftOut = -1;
  const std::vector<SonCandidate> all = sonCandidates(s, s.startContacts, data, nullptr, leftOut);
  EXPECT_EQ(leftOut, 0);
  // Two removals (one foot each) come first, then whatever may be added.
  ASSERT_GE(all.size(), 2u);
  EXPECT_EQ(all[0].contacts.size(), 1u);
  EXPECT_EQ(all[1].contacts.size(), 1u);
  // Removing foot 0 leaves foot 1: the key names the contact removed.
  EXPECT_EQ(all[0].key, sonKey(s.startContacts[0].robotSurface));
  EXPECT_EQ(all[1].key, sonKey(s.startContacts[1].robotSurface));
  for (std::size_t k = 0; k < all.size(); ++k)
    for (std::size_t j = 0; j < k; ++j) EXPECT_NE(all[k].key, all[j].key);

  // Leave out the first removal: every other son keeps its key.
  const int firstKept = all[1].contacts[0].robotSurface;
  const std::vector<SonCandidate> some = sonCandidates(
      s, s.startContacts, data, [&](const ContactSet& c) { return c[0].robotSurface != firstKept; }, leftOut);
  EXPECT_EQ(leftOut, 1);
  ASSERT_EQ(some.size(), all.size() - 1);
  for (std::size_t k = 0; k < some.size(); ++k) {
    EXPECT_EQ(some[k].key, all[k + 1].key);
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
    EXPECT_EQ(son.key, sonKey(son.contacts[1].robotSurface, son.contacts[1].environmentSurface));
  }
}

// A scenario that lists fewer candidate contacts lists fewer sons; the others keep
// their keys, so under a seed they start where they would have with the longer list.
TEST(SonCandidates, CandidatesLeftOutOfTheScenarioChangeNoOtherSonsKey) {
  Scenario s = scenario("under_table");
  kinematics::Data data(s.robot->model);
  kinematics::forwardKinematics(s.robot->model, data, s.startPosture);
  int leftOut = -1;
  const std::vector<SonCandidate> all = sonCandidates(s, s.startContacts, data, nullptr, leftOut);
  ASSERT_GE(all.size(), 4u);
  const Contact& firstAdded = all[2].contacts.back();  // after the two removals
  s.candidates.erase(std::remove_if(s.candidates.begin(), s.candidates.end(),
                                    [&](const CandidateContact& c) {
                                      return c.robotSurface == firstAdded.robotSurface &&
                                             c.environmentSurface == firstAdded.environmentSurface;
                                    }),
                     s.candidates.end());
  const std::vector<SonCandidate> some = sonCandidates(s, s.startContacts, data, nullptr, leftOut);
  ASSERT_EQ(some.size(), all.size() - 1);
  for (std::size_t k = 0; k < some.size(); ++k) EXPECT_EQ(some[k].key, all[k < 2 ? k : k + 1].key);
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
  // Lifting the second foot leaves the first alone: that son (the second) is gone.
  ASSERT_EQ(some.size(), all.size() - 1);
  EXPECT_EQ(some[0].key, all[0].key);
  ASSERT_EQ(some[0].contacts.size(), 1u);
  EXPECT_EQ(some[0].contacts[0].robotSurface, s.startContacts[1].robotSurface);
  for (std::size_t k = 1; k < some.size(); ++k) EXPECT_EQ(some[k].key, all[k + 1].key);
  // Both soles not alone: no removal son at all (the additions are not affected).
  s.notAlone = {s.startContacts[0].robotSurface, s.startContacts[1].robotSurface};
  const std::vector<SonCandidate> none = sonCandidates(s, s.startContacts, data, nullptr, leftOut);
  ASSERT_EQ(none.size(), all.size() - 2);
  for (const SonCandidate& son : none) EXPECT_EQ(son.contacts.size(), 3u);
}

}  // namespace
}  // namespace stance::planner::detail
