#include <gtest/gtest.h>

#include <stdexcept>

#include "posture_fixture.hpp"
#include "stance/formats/robot_file.hpp"
#include "stance/planner/posture_batch.hpp"

namespace stance::testing {
namespace {

// The catalogue's requests (its transitions from their parents' witnesses), a mix of
// solved and refused sets.
std::vector<PostureRequest> catalogueRequests(const Scene& scene) {
  const std::vector<CatalogueEntry> catalogue = postureCatalogue();
  PostureGenerator parents(scene);
  std::vector<PostureRequest> requests;
  for (const CatalogueEntry& entry : catalogue) {
    if (std::optional<PostureRequest> request = entryRequest(parents, scene, entry, catalogue))
      requests.push_back(std::move(*request));
  }
  return requests;
}

void expectSameResult(const PostureResult& a, const PostureResult& b, std::size_t k) {
  EXPECT_EQ(a.status, b.status) << "request " << k;
  EXPECT_EQ(a.q, b.q) << "request " << k;  // bit for bit
  EXPECT_EQ(a.criterion, b.criterion) << "request " << k;
  EXPECT_EQ(a.message, b.message) << "request " << k;
  EXPECT_EQ(a.solve.iterations, b.solve.iterations) << "request " << k;
  ASSERT_EQ(a.placements.size(), b.placements.size()) << "request " << k;
  for (std::size_t c = 0; c < a.placements.size(); ++c) {
    EXPECT_EQ(a.placements[c].translation, b.placements[c].translation) << "request " << k;
    EXPECT_EQ(a.placements[c].rotation, b.placements[c].rotation) << "request " << k;
  }
}

TEST(GeneratePostures, AnswersEachRequestAsOneGeneratorWouldOnAnyThreadCount) {
  const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  const std::vector<PostureRequest> requests = catalogueRequests(scene);
  ASSERT_GE(requests.size(), 10u);
  PostureGenerator alone(scene);
  std::vector<PostureResult> expected;
  int solved = 0, refused = 0;
  for (const PostureRequest& r : requests) {
    expected.push_back(alone.generate(r));
    (expected.back().status == PostureStatus::Solved ? solved : refused) += 1;
  }
  ASSERT_GT(solved, 0);
  ASSERT_GT(refused, 0);  // both outcomes compared
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(::testing::Message() << threads << " threads");
    const std::vector<PostureResult> results = generatePostures(scene, PostureSettings{}, requests, threads);
    ASSERT_EQ(results.size(), requests.size());
    for (std::size_t k = 0; k < requests.size(); ++k) expectSameResult(results[k], expected[k], k);
  }
}

// A criterion that throws on one request: that result fails with the message, the
// others are untouched.
class ThrowingCriterion : public PostureCriterion {
 public:
  double evaluate(const kinematics::Model&, const kinematics::Data&, const Eigen::Ref<const Eigen::VectorXd>&,
                  Eigen::Ref<Eigen::RowVectorXd>) const override {
    throw std::runtime_error("criterion out of order");
  }
};

TEST(GeneratePostures, AnExceptionFailsItsOwnRequestOnly) {
  const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  PostureRequest feet;
  feet.contacts = {contact(scene, "r_sole", "floor"), contact(scene, "l_sole", "floor")};
  feet.start = hrp2c().postures.at("half_sitting");
  const ThrowingCriterion throwing;
  PostureRequest broken = feet;
  broken.criterion = &throwing;
  const std::vector<PostureResult> results = generatePostures(scene, PostureSettings{}, {feet, broken, feet}, 2);
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].status, PostureStatus::Solved) << results[0].message;
  EXPECT_EQ(results[1].status, PostureStatus::Failed);
  EXPECT_EQ(results[1].message, "criterion out of order");
  EXPECT_EQ(results[2].status, PostureStatus::Solved) << results[2].message;
  EXPECT_EQ(results[2].q, results[0].q);
}

TEST(GeneratePostures, NoRequestsNoResultsAndNegativeThreadCountsRefused) {
  const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  EXPECT_TRUE(generatePostures(scene, PostureSettings{}, {}, 2).empty());
  try {
    generatePostures(scene, PostureSettings{}, {}, -1);
    FAIL() << "a negative thread count was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-1 threads"), std::string::npos) << e.what();
  }
}

// The example of docs/cpp-api.md ("Many postures at once"), as written there.
TEST(GeneratePostures, TheReadmeExampleStandsThreeTimes) {
  const Robot robot = formats::loadRobot(std::string(STANCE_SOURCE_DIR) + "/robots/hrp2c/hrp2c.stance.yaml");
  Environment environment;
  environment.addFloor("floor");
  const Scene scene = makeScene(robot, environment);
  std::vector<PostureRequest> requests;
  for (double x : {0.0, 0.1, 0.2}) {
    PostureRequest r;
    for (const char* sole : {"r_sole", "l_sole"}) {
      Contact c;  // not fixed: the generator chooses where on the floor
      c.robotSurface = robot.surfaceIndex(sole);
      c.environmentSurface = scene.environment.surfaceIndex("floor");
      r.contacts.push_back(c);
    }
    r.start = robot.postures.at("half_sitting");
    r.start[0] = x;
    requests.push_back(r);
  }
  const std::vector<PostureResult> results = generatePostures(scene, PostureSettings{}, requests, 0);
  ASSERT_EQ(results.size(), 3u);
  for (std::size_t k = 0; k < results.size(); ++k) {
    ASSERT_EQ(results[k].status, PostureStatus::Solved) << results[k].message;
    EXPECT_LE(results[k].violations.maximum(), 1e-6) << results[k].violations.worst;
    for (const Transform& sole : results[k].placements) EXPECT_NEAR(sole.translation.z(), 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace stance::testing
