// The recommender on hand-made scenes: frontiers point at the openings (a corridor's open end, a
// door) and never into a wall; the occupancy surface is reconstructed at the training points.
#include "perception/recommender.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <thread>

#include "sim/lidar.hpp"

namespace gpmppi::perception {
namespace {

std::vector<SensorPoint> scan(const sim::World& w, double x, double y, double yaw) {
  const sim::Scene scene(w);
  sim::Lidar lidar(sim::LidarParams{}, 3);
  std::vector<sim::LidarPoint> cloud;
  lidar.scan(scene, x, y, yaw, 0, cloud);
  std::vector<SensorPoint> out;
  for (const auto& p : cloud) out.push_back({p.x, p.y, p.z});
  return out;
}

// Distance to the first obstacle from (x, y) along a world heading, at the sensor's height.
double free_distance(const sim::World& w, double x, double y, double heading) {
  const sim::Scene scene(w);
  return scene.cast({{x, y, 0.5}, {std::cos(heading), std::sin(heading), 0}}, 100);
}

sim::World corridor() {
  // Walls at y = +-1 from x = -1.5 to 12, closed behind the robot: open ahead only.
  sim::World w;
  w.boxes.push_back({"left", 5.25, 1.1, 1, 0, 13.5, 0.2, 2});
  w.boxes.push_back({"right", 5.25, -1.1, 1, 0, 13.5, 0.2, 2});
  w.boxes.push_back({"back", -1.6, 0, 1, 0, 0.2, 2.4, 2});
  return w;
}

sim::World room_with_a_door() {
  // A 6 x 6 m room around the robot, a 1.4 m door in its +y wall.
  sim::World w;
  w.boxes.push_back({"south", 0, -3, 1, 0, 6.2, 0.2, 2});
  w.boxes.push_back({"east", 3, 0, 1, 0, 0.2, 6.2, 2});
  w.boxes.push_back({"west", -3, 0, 1, 0, 0.2, 6.2, 2});
  w.boxes.push_back({"north_a", -1.95, 3, 1, 0, 2.3, 0.2, 2});  // x in [-3.1, -0.8]
  w.boxes.push_back({"north_b", 1.95, 3, 1, 0, 2.3, 0.2, 2});   // x in [0.8, 3.1]
  return w;
}

void expect_frontiers_in_free_directions(const sim::World& w, const Recommendation& r, double x,
                                         double y, double yaw) {
  for (const Frontier& f : r.frontiers) {
    EXPECT_GT(free_distance(w, x, y, yaw + f.azimuth), 4.0) << "frontier at " << f.azimuth;
  }
}

TEST(Recommender, CorridorFrontierPointsAtTheOpenEnd) {
  const sim::World w = corridor();
  Recommender rec(RecommenderParams{});
  const auto& r = rec.update(scan(w, 0, 0, 0), 0, 0, 0, 20, 0);
  ASSERT_FALSE(r.frontiers.empty());
  ASSERT_EQ(r.status, Status::kFrontier);
  EXPECT_LT(std::abs(r.candidates[r.selected].azimuth), 0.2);
  EXPECT_GT(r.x, 4.0);
  EXPECT_LT(std::abs(r.y), 0.8);
  expect_frontiers_in_free_directions(w, r, 0, 0, 0);
}

TEST(Recommender, DoorFrontierPointsThroughTheDoor) {
  const sim::World w = room_with_a_door();
  Recommender rec(RecommenderParams{});
  const auto& r = rec.update(scan(w, 0, 0, 0.3), 0, 0, 0.3, 0, 20);
  ASSERT_FALSE(r.frontiers.empty());
  ASSERT_EQ(r.status, Status::kFrontier);
  const double heading = 0.3 + r.candidates[r.selected].azimuth;
  EXPECT_NEAR(std::remainder(heading - M_PI / 2, 2 * M_PI), 0.0, 0.15);
  expect_frontiers_in_free_directions(w, r, 0, 0, 0.3);
}

TEST(Recommender, GoalInFreeSightIsSentItself) {
  const sim::World w = corridor();
  Recommender rec(RecommenderParams{});
  const auto& r = rec.update(scan(w, 0, 0, 0), 0, 0, 0, 2.5, 0);
  EXPECT_EQ(r.status, Status::kGoalVisible);
  EXPECT_EQ(r.x, 2.5);
}

TEST(Recommender, NoReturnsAtAllMeanNoSubgoalForTooFewPoints) {
  Recommender rec(RecommenderParams{});
  const auto& r = rec.update({}, 0, 0, 0, 9, 9);
  EXPECT_EQ(r.status, Status::kTooFewPoints);
  EXPECT_EQ(rec.update({}, 0, 0, 0, 3, 0).status, Status::kGoalVisible);  // free all round
}

// Every number a recommendation carries is finite.
void expect_finite(const Recommendation& r) {
  for (double v : r.mean) ASSERT_TRUE(std::isfinite(v));
  for (double v : r.variance) ASSERT_TRUE(std::isfinite(v));
  for (const Candidate& c : r.candidates) {
    ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.cost));
  }
  EXPECT_TRUE(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.threshold));
}

TEST(Recommender, FewerPointsThanInducingPointsStillFit) {
  sim::World w;
  w.cylinders.push_back({"post", 2, 0, 1, 0.1, 2});
  std::vector<SensorPoint> points;  // the post alone, without the ground
  for (const SensorPoint& q : scan(w, 0, 0, 0)) {
    if (q.z > -0.2f) points.push_back(q);
  }
  for (FitMode mode : {FitMode::kFixed, FitMode::kFull}) {
    RecommenderParams p;
    p.mode = mode;
    Recommender rec(p);
    const auto& r = rec.update(points, 0, 0, 0, 9, 0);
    ASSERT_GT(r.points, 2);
    ASSERT_LT(r.points, p.inducing);
    EXPECT_EQ(r.inducing, r.points);
    EXPECT_TRUE(r.status == Status::kFrontier || r.status == Status::kNoFrontier);
    expect_finite(r);
  }
}

TEST(Recommender, PointsAllAtOneAzimuthGiveFiniteOutput) {
  std::vector<SensorPoint> points;
  for (int i = 0; i < 300; ++i) {
    const double r = 1 + 0.01 * i, e = -0.2 + 0.4 * (i % 16) / 15.0;
    points.push_back({static_cast<float>(r * std::cos(e) * std::cos(0.3)),
                      static_cast<float>(r * std::cos(e) * std::sin(0.3)),
                      static_cast<float>(r * std::sin(e))});
  }
  for (FitMode mode : {FitMode::kFixed, FitMode::kHyper}) {
    RecommenderParams p;
    p.mode = mode;
    Recommender rec(p);
    const auto& r = rec.update(points, 0, 0, 0, 9, 0);
    EXPECT_NE(r.status, Status::kBadInput);
    expect_finite(r);
  }
}

// Bit for bit: a playback of recorded clouds must give the recorded subgoals.
TEST(Recommender, NonFinitePointsAreDroppedAndChangeNothing) {
  const auto clean = scan(corridor(), 0, 0, 0);
  auto dirty = clean;
  const float inf = std::numeric_limits<float>::infinity();
  dirty.insert(dirty.begin() + 100, {NAN, 1, 0});
  dirty.insert(dirty.begin() + 2000, {1, inf, 0});
  dirty.push_back({1, 1, -inf});
  Recommender a(RecommenderParams{}), b(RecommenderParams{});
  const Recommendation ra = a.update(clean, 0, 0, 0, 20, 0);
  const Recommendation& rb = b.update(dirty, 0, 0, 0, 20, 0);
  EXPECT_EQ(ra.points, rb.points);
  EXPECT_EQ(ra.mean, rb.mean);
  EXPECT_EQ(ra.variance, rb.variance);
  EXPECT_EQ(ra.x, rb.x);
  EXPECT_EQ(ra.y, rb.y);
}

TEST(Recommender, NonFiniteGoalOrPoseIsBadInput) {
  const auto points = scan(corridor(), 0, 0, 0);
  Recommender rec(RecommenderParams{});
  for (auto [x, gx] : {std::pair{0.0, double(NAN)}, {0.0, INFINITY}, {double(NAN), 20.0}}) {
    const auto& r = rec.update(points, x, 0, 0, gx, 0);
    EXPECT_EQ(r.status, Status::kBadInput);
    EXPECT_TRUE(r.candidates.empty());
    expect_finite(r);
  }
  EXPECT_EQ(rec.update(points, 0, 0, 0, 20, 0).status, Status::kFrontier);  // and it goes on
}

TEST(Recommender, ReconstructsTheSurfaceAtTheTrainingPoints) {
  const sim::World w = room_with_a_door();
  for (FitMode mode : {FitMode::kFixed, FitMode::kHyper}) {
    RecommenderParams p;
    p.mode = mode;
    p.max_iterations = 3;
    p.refresh_scans = 1;  // the second scan takes up what the optimiser made of the first
    Recommender rec(p);
    const auto points = scan(w, 0.4, -0.3, 0.0);
    rec.update(points, 0.4, -0.3, 0.0, 0, 20);
    rec.update(points, 0.4, -0.3, 0.0, 0, 20);
    Eigen::MatrixXd X;
    Eigen::VectorXd y;
    occupancy_surface(points, p.surface, X, y);
    sgp::Sgpr model;
    // Fit the final hyper-parameters again on inducing points as the recommender picks them.
    sort_by_azimuth(X, y);
    const Eigen::MatrixXd Z = pick_inducing(X, p.inducing);
    const int m = static_cast<int>(Z.rows());
    ASSERT_TRUE(model.fit(X, y, Z, rec.hyper()));
    Eigen::VectorXd mean, var;
    model.predict(X, mean, var);
    const double rmse = std::sqrt((mean - y).squaredNorm() / y.size());
    std::printf("mode %d: n = %ld, m = %d, reconstruction RMSE %.3f m\n", static_cast<int>(mode),
                static_cast<long>(X.rows()), m, rmse);
    EXPECT_LT(rmse, mode == FitMode::kFixed ? 0.3 : 0.1);
  }
}

RecommenderParams optimising(FitMode mode, int refresh_scans) {
  RecommenderParams p;
  p.mode = mode;
  p.max_iterations = 2;
  p.refresh_scans = refresh_scans;
  return p;
}

// reset() forgets the warm start: the scan after it is fitted as a new recommender's first.
TEST(Recommender, ResetFitsTheNextScanFromTheInitialValues) {
  const sim::World w = room_with_a_door();
  const RecommenderParams p = optimising(FitMode::kHyper, 1);
  const auto points = scan(w, 0.4, -0.3, 0.0);
  Recommender fresh(p), reused(p);
  const std::vector<double> first = fresh.update(points, 0.4, -0.3, 0.0, 0, 20).variance;
  reused.update(points, 0.4, -0.3, 0.0, 0, 20);
  EXPECT_NE(reused.update(points, 0.4, -0.3, 0.0, 0, 20).variance, first);  // warm-started
  reused.reset();
  EXPECT_EQ(reused.hyper().alpha, p.hyper.alpha);
  EXPECT_EQ(reused.update(points, 0.4, -0.3, 0.0, 0, 20).variance, first);
}

// The optimiser's result is taken up at every refresh_scans-th scan and at no other: the scans
// between are fitted with what the last hand-over gave.
TEST(Recommender, TheOptimiserHandsOverAtFixedScanCounts) {
  const sim::World w = room_with_a_door();
  const RecommenderParams p = optimising(FitMode::kFull, 3);
  Recommender rec(p);
  const auto points = scan(w, 0.4, -0.3, 0.0);
  std::vector<sgp::Hyper> used;
  for (int k = 0; k < 7; ++k) {
    const Recommendation& r = rec.update(points, 0.4, -0.3, 0.0, 0, 20);
    EXPECT_EQ(r.handover.taken, k == 3 || k == 6) << "scan " << k;
    if (r.handover.taken) {
      EXPECT_GT(r.handover.gradients, 0);
    }
    used.push_back(rec.hyper());
  }
  for (int k : {0, 1, 2}) EXPECT_EQ(used[k].alpha, p.hyper.alpha) << "scan " << k;
  EXPECT_NE(used[3].alpha, p.hyper.alpha);
  EXPECT_EQ(used[4].alpha, used[3].alpha);
  EXPECT_EQ(used[5].alpha, used[3].alpha);
}

// What a scan is fitted with depends on the scan count alone: scans that come slowly (the
// optimiser always done) and back to back (it always late, waited for) give the same bits.
TEST(Recommender, TheOptimisersPaceDoesNotChangeAnyScansResult) {
  const sim::World w = room_with_a_door();
  const RecommenderParams p = optimising(FitMode::kFull, 2);
  Recommender fast(p), slow(p);
  for (int k = 0; k < 6; ++k) {
    const double x = 0.4 + 0.1 * k;
    const auto points = scan(w, x, -0.3, 0.0);
    const std::vector<double> back_to_back = fast.update(points, x, -0.3, 0.0, 0, 20).variance;
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    EXPECT_EQ(slow.update(points, x, -0.3, 0.0, 0, 20).variance, back_to_back) << "scan " << k;
  }
}

TEST(Recommender, AnOptimisationRaisesTheBound) {
  const sim::World w = room_with_a_door();
  const RecommenderParams p;
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
  occupancy_surface(scan(w, 0.4, -0.3, 0.0), p.surface, X, y);
  sort_by_azimuth(X, y);
  const Eigen::MatrixXd Z = pick_inducing(X, p.inducing);
  sgp::Sgpr model;
  ASSERT_TRUE(model.fit(X, y, Z, p.hyper));
  const double before = model.elbo();
  for (bool full : {false, true}) {
    const Optimised o = optimise(X, y, Z, p.hyper, full, 3);
    ASSERT_TRUE(o.ok);
    EXPECT_EQ(o.iterations, 3);
    EXPECT_EQ(o.inducing.rows(), Z.rows());
    EXPECT_EQ(full, o.inducing != Z);
    ASSERT_TRUE(model.fit(X, y, o.inducing, o.hyper));
    EXPECT_GT(model.elbo(), before) << (full ? "full" : "hyper");
  }
}

}  // namespace
}  // namespace gpmppi::perception
