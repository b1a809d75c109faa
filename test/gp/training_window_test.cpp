#include "pe_rrtstar/gp/training_window.h"

#include "gp_test_utils.h"
#include "pe_rrtstar/common/error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pe_rrtstar {
namespace {

TEST(MvgprTrainingWindow, KeepsPosesByPathLengthTravelled) {
  TrainingWindowOptions o;
  o.capacity = 100;
  o.spacing = 0.1;
  TrainingWindow w(2, 1, o);
  int kept = 0;
  for (int i = 0; i <= 40; ++i) {  // 3 cm steps along x
    kept += w.add(Eigen::Vector2d(0.03 * i, 0.0), Eigen::VectorXd::Constant(1, i));
  }
  // Kept: the first, then every 4th step (12 cm ≥ 10 cm; 9 cm is not enough).
  EXPECT_EQ(kept, 11);
  const Eigen::MatrixXd y = w.outputs();
  for (Eigen::Index k = 0; k < y.rows(); ++k) EXPECT_EQ(y(k, 0), 4.0 * static_cast<double>(k));
  EXPECT_NEAR(w.inputs()(1, 0), 0.12, 1e-12);
}

TEST(MvgprTrainingWindow, PathLengthNotDisplacementCounts) {
  TrainingWindow w(2, 1, TrainingWindowOptions{});
  EXPECT_TRUE(w.add(Eigen::Vector2d(0, 0), Eigen::VectorXd::Zero(1)));
  EXPECT_FALSE(w.add(Eigen::Vector2d(0.06, 0), Eigen::VectorXd::Zero(1)));
  // Back to the start: displacement 0, path 0.12 m.
  EXPECT_TRUE(w.add(Eigen::Vector2d(0, 0), Eigen::VectorXd::Zero(1)));
  // Standing still is never kept.
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(w.add(Eigen::Vector2d(0, 0), Eigen::VectorXd::Zero(1)));
  EXPECT_EQ(w.size(), 2u);
}

TEST(MvgprTrainingWindow, DropsTheOldestBeyondCapacity) {
  TrainingWindowOptions o;
  o.capacity = 5;
  o.spacing = 0.0;  // keep every pose
  TrainingWindow w(2, 3, o);
  for (int i = 0; i < 12; ++i) w.add(Eigen::Vector2d(i, -i), Eigen::Vector3d(i, 2 * i, 3 * i));
  EXPECT_EQ(w.size(), 5u);
  EXPECT_EQ(w.keptCount(), 12u);
  const Eigen::MatrixXd x = w.inputs(), y = w.outputs();
  ASSERT_EQ(x.rows(), 5);
  ASSERT_EQ(y.cols(), 3);
  for (Eigen::Index k = 0; k < 5; ++k) {
    EXPECT_EQ(x(k, 0), 7.0 + static_cast<double>(k));  // oldest first
    EXPECT_EQ(y(k, 2), 3.0 * (7.0 + static_cast<double>(k)));
  }
}

TEST(MvgprTrainingWindow, RejectsInvalidOptionsAndPoses) {
  TrainingWindowOptions o;
  o.capacity = 0;
  EXPECT_THROW(TrainingWindow(2, 1, o), InputError);
  o = TrainingWindowOptions{};
  o.spacing = -0.1;
  EXPECT_THROW(TrainingWindow(2, 1, o), InputError);
  EXPECT_THROW(TrainingWindow(0, 1), InputError);
  TrainingWindow w(2, 3);
  EXPECT_THROW(w.add(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::Zero()), InputError);
  EXPECT_THROW(w.add(Eigen::Vector2d(0, 0), Eigen::Vector2d::Zero()), InputError);
  EXPECT_THROW(w.add(Eigen::Vector2d(0, NAN), Eigen::Vector3d::Zero()), InputError);
  EXPECT_TRUE(w.empty());
}

TEST(MvgprOnline, RefitsWarmAsPosesArrive) {
  OnlineMvGpr gp(2, 3);
  EXPECT_EQ(gp.model(), nullptr);
  EXPECT_THROW(gp.refit(), InputError);
  // A curved drive at 2 cm steps; outputs from a smooth field.
  const auto pose = [](int i) { return Eigen::Vector2d(0.02 * i, std::sin(0.004 * i)); };
  const auto field = [](const Eigen::Vector2d& p) {
    return Eigen::Vector3d(0.3 * std::sin(p.x()) + 0.1 * p.y(), 0.05 * std::cos(p.x()), 0.02 * p.y());
  };
  for (int i = 0; i < 1000; ++i) gp.add(pose(i), field(pose(i)));
  ASSERT_TRUE(gp.refit());
  EXPECT_FALSE(gp.lastFit()->warm_started);
  EXPECT_FALSE(gp.refit());  // nothing new
  const double l0 = gp.model()->hyperparameters().length_scale;
  for (int i = 1000; i < 1100; ++i) gp.add(pose(i), field(pose(i)));
  ASSERT_TRUE(gp.refit());
  EXPECT_TRUE(gp.lastFit()->warm_started);
  EXPECT_EQ(gp.model()->size(), gp.window().size());
  EXPECT_NEAR(gp.model()->hyperparameters().length_scale / l0, 1.0, 0.5);
  const Eigen::Vector2d q = pose(1090);
  const GpPrediction p = gp.model()->predict(q);
  EXPECT_LT((p.mean - field(q)).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_TRUE(p.variance.allFinite());
}

}  // namespace
}  // namespace pe_rrtstar
