// The recommender on hand-made scenes: frontiers point at the openings (a corridor's open end, a
// door) and never into a wall; the occupancy surface is reconstructed at the training points.
#include "perception/recommender.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numeric>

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

TEST(Recommender, NoReturnsAtAllMeansNoFrontier) {
  Recommender rec(RecommenderParams{});
  const auto& r = rec.update({}, 0, 0, 0, 9, 9);
  // Everywhere the prior variance: nothing stands out above the mean.
  EXPECT_EQ(r.status, Status::kNoFrontier);
}

TEST(Recommender, ReconstructsTheSurfaceAtTheTrainingPoints) {
  const sim::World w = room_with_a_door();
  for (FitMode mode : {FitMode::kFixed, FitMode::kHyper}) {
    RecommenderParams p;
    p.mode = mode;
    p.max_iterations = 3;
    Recommender rec(p);
    const auto points = scan(w, 0.4, -0.3, 0.0);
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

}  // namespace
}  // namespace gpmppi::perception
