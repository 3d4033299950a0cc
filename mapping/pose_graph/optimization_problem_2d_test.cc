#include "mapping/pose_graph/optimization_problem_2d.h"

#include <cmath>
#include <random>
#include <vector>

#include "common/math.h"
#include "gtest/gtest.h"
#include "mapping/pose_graph/spa_cost_function_2d.h"

namespace thermal_slam {
namespace mapping {
namespace {

using common::Rigid2d;

proto::OptimizationOptions TestOptions() {
  proto::OptimizationOptions options;
  options.set_translation_weight(5.);
  options.set_rotation_weight(400.);
  options.set_huber_scale(0.75);
  options.set_rotation_huber_scale(22.);
  options.set_max_num_iterations(100);
  options.set_num_threads(1);
  options.set_function_tolerance(1e-10);
  return options;
}

// A robot driving a 10 m x 10 m square, one node per metre, 40 nodes; a
// submap starts every 5 nodes and each node is inserted into the two newest
// submaps (as local SLAM does). Local poses integrate odometry with noise and a
// heading bias, so the loop does not close by itself.
struct SquareLoop {
  explicit SquareLoop(unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> translation_noise(0., 0.02);
    std::normal_distribution<double> rotation_noise(0., 0.003);
    Rigid2d truth = Rigid2d::Identity();
    Rigid2d local = Rigid2d::Identity();
    for (int i = 0; i < kNumNodes; ++i) {
      true_poses.push_back(truth);
      local_poses.push_back(local);
      const Rigid2d step({1., 0.}, (i % 10 == 9) ? common::kPi / 2. : 0.);
      truth = truth * step;
      const Rigid2d noisy_step(
          step.translation() +
              Eigen::Vector2d(translation_noise(rng), translation_noise(rng)),
          step.rotation().angle() + rotation_noise(rng) + kHeadingBias);
      local = local * noisy_step;
    }
  }

  // Fills 'problem' with trajectory 'trajectory_id' (global = local poses)
  // and returns the intra-submap constraints.
  std::vector<Constraint> Build(int trajectory_id,
                                OptimizationProblem2D* problem) const {
    std::vector<Constraint> constraints;
    for (int i = 0; i < kNumNodes; ++i) {
      NodeSpec2D node;
      node.time = common::FromNanoseconds(int64_t{i} * 1000000000);
      node.local_pose_2d = local_poses[i];
      node.global_pose_2d = local_poses[i];
      problem->InsertNode({trajectory_id, i}, node);
      if (i % kNodesPerSubmap == 0) {
        problem->InsertSubmap({trajectory_id, i / kNodesPerSubmap},
                              local_poses[i]);
      }
      for (int s = std::max(0, i / kNodesPerSubmap - 1);
           s <= i / kNodesPerSubmap; ++s) {
        constraints.push_back(Constraint{
            SubmapId{trajectory_id, s},
            NodeId{trajectory_id, i},
            {common::Rigid3d::FromRigid2(
                 local_poses[s * kNodesPerSubmap].inverse() * local_poses[i]),
             5., 400.},
            Constraint::INTRA_SUBMAP});
      }
    }
    return constraints;
  }

  // A loop closure from the true poses: node 'node' seen from submap 'submap'.
  Constraint LoopClosure(int trajectory_id, int submap, int node,
                         const Rigid2d& error = Rigid2d::Identity()) const {
    return Constraint{SubmapId{trajectory_id, submap},
                      NodeId{trajectory_id, node},
                      {common::Rigid3d::FromRigid2(
                           true_poses[submap * kNodesPerSubmap].inverse() *
                           true_poses[node] * error),
                       kLoopTranslationWeight, kLoopRotationWeight},
                      Constraint::INTER_SUBMAP};
  }

  double MaxError(int trajectory_id,
                  const OptimizationProblem2D& problem) const {
    double max_error = 0.;
    for (int i = 0; i < kNumNodes; ++i) {
      max_error = std::max(
          max_error, (problem.nodes().at({trajectory_id, i}).global_pose_2d *
                          Eigen::Vector2d::Zero() -
                      true_poses[i].translation())
                         .norm());
    }
    return max_error;
  }

  static constexpr int kNumNodes = 40;
  static constexpr int kNodesPerSubmap = 5;
  static constexpr double kHeadingBias = 0.005;
  static constexpr double kLoopTranslationWeight = 15.;
  static constexpr double kLoopRotationWeight = 2500.;
  std::vector<Rigid2d> true_poses;
  std::vector<Rigid2d> local_poses;
};

TEST(OptimizationProblem2DTest, SpaRecoversSquareLoopWithOneLoopClosure) {
  const SquareLoop loop(42);
  OptimizationProblem2D problem(TestOptions());
  std::vector<Constraint> constraints = loop.Build(0, &problem);
  const double error_before = loop.MaxError(0, problem);
  EXPECT_GT(error_before, 0.6);
  // The last node is seen from the first submap: the loop closes.
  constraints.push_back(loop.LoopClosure(0, 0, SquareLoop::kNumNodes - 1));
  const ceres::Solver::Summary summary =
      problem.Solve(constraints, {}, {}, 100, false);
  EXPECT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  // The first submap is the gauge.
  EXPECT_NEAR(problem.submaps().at({0, 0}).global_pose.translation().norm(), 0.,
              1e-12);
  EXPECT_LT(loop.MaxError(0, problem), 0.25 * error_before);
  // The loop-closing node lands where the closure says.
  const Rigid2d last =
      problem.nodes().at({0, SquareLoop::kNumNodes - 1}).global_pose_2d;
  EXPECT_LT((last.translation() - loop.true_poses.back().translation()).norm(),
            0.02);
  EXPECT_NEAR(
      common::NormalizeAngleDifference(
          last.rotation().angle() - loop.true_poses.back().rotation().angle()),
      0., common::DegToRad(0.2));
}

TEST(OptimizationProblem2DTest, HuberLossLimitsAWrongLoopClosure) {
  const SquareLoop loop(7);
  // Good closures at the end of the loop, and one wrong closure in the middle
  // that claims node 20 is 3 m and 30 degrees from where it is.
  const auto solve = [&loop](bool robust, bool wrong_closure) {
    proto::OptimizationOptions options = TestOptions();
    if (!robust) {  // 0: no loss function
      options.set_huber_scale(0.);
      options.set_rotation_huber_scale(0.);
    }
    OptimizationProblem2D problem(options);
    std::vector<Constraint> constraints = loop.Build(0, &problem);
    for (int node = 36; node < SquareLoop::kNumNodes; ++node) {
      constraints.push_back(loop.LoopClosure(0, 0, node));
    }
    if (wrong_closure) {
      constraints.push_back(
          loop.LoopClosure(0, 2, 20, Rigid2d({3., 0.}, common::DegToRad(30.))));
    }
    problem.Solve(constraints, {}, {}, 100, false);
    return loop.MaxError(0, problem);
  };
  const double clean_error = solve(true, false);
  const double robust_error = solve(true, true);
  const double plain_error = solve(false, true);
  EXPECT_LT(clean_error, 0.3);
  // The wrong closure moves the robust solution by a fraction of its 3 m.
  EXPECT_LT(robust_error, clean_error + 0.3);
  EXPECT_GT(plain_error, clean_error + 0.9);
}

TEST(OptimizationProblem2DTest, FrozenTrajectoryDoesNotMove) {
  const SquareLoop loop(3);
  OptimizationProblem2D problem(TestOptions());
  std::vector<Constraint> constraints = loop.Build(0, &problem);
  // Trajectory 1 is the same drive, started 2 m off; one closure ties its
  // first node to trajectory 0's first submap.
  for (const Constraint& c : loop.Build(1, &problem)) constraints.push_back(c);
  for (int i = 0; i < SquareLoop::kNumNodes; ++i) {
    NodeSpec2D node = problem.nodes().at({1, i});
    node.global_pose_2d = Rigid2d({2., 0.}, 0.) * node.global_pose_2d;
    problem.InsertNode({1, i}, node);
  }
  for (int s = 0; s < SquareLoop::kNumNodes / SquareLoop::kNodesPerSubmap;
       ++s) {
    problem.InsertSubmap({1, s},
                         Rigid2d({2., 0.}, 0.) *
                             loop.local_poses[s * SquareLoop::kNodesPerSubmap]);
  }
  Constraint closure = loop.LoopClosure(0, 0, 0);
  closure.node_id = NodeId{1, 0};
  constraints.push_back(closure);
  const std::map<NodeId, NodeSpec2D> frozen_before = [&problem] {
    std::map<NodeId, NodeSpec2D> result;
    for (const auto& [id, node] : problem.nodes()) {
      if (id.trajectory_id == 0) result[id] = node;
    }
    return result;
  }();
  problem.Solve(constraints, {0}, {}, 100, false);
  for (const auto& [id, node] : frozen_before) {
    const Rigid2d& after = problem.nodes().at(id).global_pose_2d;
    EXPECT_EQ(after.translation(), node.global_pose_2d.translation()) << id;
    EXPECT_EQ(after.rotation().angle(), node.global_pose_2d.rotation().angle());
  }
  // Trajectory 1 moved onto trajectory 0's start.
  EXPECT_LT(problem.nodes().at({1, 0}).global_pose_2d.translation().norm(),
            0.01);
}

// A toy provider: a strong prior pulling one node to a fixed position.
class PriorProvider : public PoseGraphResidualProvider {
 public:
  struct PriorCost {
    template <typename T>
    bool operator()(const T* const pose, T* residual) const {
      residual[0] = T(100.) * (pose[0] - T(target.x()));
      residual[1] = T(100.) * (pose[1] - T(target.y()));
      return true;
    }
    Eigen::Vector2d target;
  };

  PriorProvider(const NodeId& node, const Eigen::Vector2d& target)
      : node_(node), target_(target) {}

  void AddResiduals(const ResidualProviderContext& context,
                    ceres::Problem* problem) override {
    ++calls_;
    final_ = context.is_final_optimization();
    num_nodes_ = static_cast<int>(context.nodes().size());
    unknown_is_null_ = context.node_pose({5, 0}) == nullptr &&
                       context.submap_pose({5, 0}) == nullptr;
    double* pose = context.node_pose(node_);
    ASSERT_NE(pose, nullptr);
    problem->AddResidualBlock(new ceres::AutoDiffCostFunction<PriorCost, 2, 3>(
                                  new PriorCost{target_}),
                              nullptr, pose);
  }

  int calls_ = 0;
  bool final_ = false;
  int num_nodes_ = 0;
  bool unknown_is_null_ = false;

 private:
  const NodeId node_;
  const Eigen::Vector2d target_;
};

TEST(OptimizationProblem2DTest, ResidualProviderMovesANode) {
  const SquareLoop loop(11);
  OptimizationProblem2D problem(TestOptions());
  const std::vector<Constraint> constraints = loop.Build(0, &problem);
  const Eigen::Vector2d before =
      problem.nodes().at({0, 12}).global_pose_2d.translation();
  const Eigen::Vector2d target = before + Eigen::Vector2d(0.5, -0.3);
  PriorProvider provider({0, 12}, target);
  problem.Solve(constraints, {}, {&provider}, 100, true);
  EXPECT_EQ(provider.calls_, 1);
  EXPECT_TRUE(provider.final_);
  EXPECT_EQ(provider.num_nodes_, SquareLoop::kNumNodes);
  EXPECT_TRUE(provider.unknown_is_null_);
  const Eigen::Vector2d after =
      problem.nodes().at({0, 12}).global_pose_2d.translation();
  EXPECT_LT((after - target).norm(), 0.05);
  // Its neighbours in the graph follow.
  EXPECT_GT((problem.nodes().at({0, 13}).global_pose_2d.translation() -
             loop.local_poses[13].translation())
                .norm(),
            0.1);
}

TEST(OptimizationProblem2DTest, LocalSlamPoseResidualsTieConsecutiveNodes) {
  // Two nodes, one submap holding only the first: without the local-SLAM
  // relation the second node cannot move; with it, it follows the first.
  proto::OptimizationOptions options = TestOptions();
  options.set_local_slam_pose_translation_weight(10.);
  options.set_local_slam_pose_rotation_weight(10.);
  OptimizationProblem2D problem(options);
  NodeSpec2D a;
  a.local_pose_2d = Rigid2d::Identity();
  a.global_pose_2d = Rigid2d::Identity();
  NodeSpec2D b;
  b.local_pose_2d = Rigid2d({1., 0.}, 0.);
  b.global_pose_2d = Rigid2d({3., 1.}, 0.5);  // far from where local SLAM says
  problem.InsertNode({0, 0}, a);
  problem.InsertNode({0, 1}, b);
  problem.InsertSubmap({0, 0}, Rigid2d::Identity());
  const std::vector<Constraint> constraints = {
      {SubmapId{0, 0},
       NodeId{0, 0},
       {common::Rigid3d::Identity(), 5., 400.},
       Constraint::INTRA_SUBMAP}};
  problem.Solve(constraints, {}, {}, 100, false);
  const Rigid2d result = problem.nodes().at({0, 1}).global_pose_2d;
  EXPECT_NEAR(result.translation().x(), 1., 1e-6);
  EXPECT_NEAR(result.translation().y(), 0., 1e-6);
  EXPECT_NEAR(result.rotation().angle(), 0., 1e-6);
}

TEST(SpaCostFunction2DTest, ZeroAtTheMeasuredRelativePose) {
  const Rigid2d submap({1., 2.}, 0.7);
  const Rigid2d node({-3., 0.5}, -2.9);
  const Constraint::Pose observed{
      common::Rigid3d::FromRigid2(submap.inverse() * node), 2., 3.};
  const SpaCostFunction2D cost(observed);
  const std::array<double, 3> a = ToPoseBlock(submap);
  std::array<double, 3> b = ToPoseBlock(node);
  double residual[3];
  cost(a.data(), b.data(), residual);
  for (const double r : residual) EXPECT_NEAR(r, 0., 1e-12);
  // 0.1 m off along the submap's x axis: translation residual = weight * 0.1.
  const Rigid2d moved = node * Rigid2d({0., 0.}, 0.);
  b = ToPoseBlock(Rigid2d(
      moved.translation() + submap.rotation() * Eigen::Vector2d(0.1, 0.),
      moved.rotation().angle()));
  cost(a.data(), b.data(), residual);
  EXPECT_NEAR(std::abs(residual[0]), 0.2, 1e-9);
  EXPECT_NEAR(residual[1], 0., 1e-9);
  EXPECT_NEAR(residual[2], 0., 1e-9);
}

// Along the weak direction (here the submap's x axis, rotated by 30 degrees
// in its frame) the translation residual is scaled by weak_scale; across it
// it is not.
TEST(SpaCostFunction2DTest, WeakDirectionScalesOnlyThatComponent) {
  const Rigid2d submap({1., 2.}, 0.7);
  const Rigid2d node({-3., 0.5}, -2.9);
  const Constraint::Pose observed{
      common::Rigid3d::FromRigid2(submap.inverse() * node), 2., 3.};
  const Eigen::Vector2d weak =
      Eigen::Rotation2Dd(0.5236) * Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across(-weak.y(), weak.x());
  const SpaCostFunction2D cost(observed, weak, 0.01);
  const std::array<double, 3> a = ToPoseBlock(submap);
  double residual[3];
  for (const auto& [offset, expected] : {std::pair{0.5 * weak, 2. * 0.01 * 0.5},
                                         std::pair{0.5 * across, 2. * 0.5}}) {
    const std::array<double, 3> b =
        ToPoseBlock(Rigid2d(node.translation() + submap.rotation() * offset,
                            node.rotation().angle()));
    cost(a.data(), b.data(), residual);
    EXPECT_NEAR(std::hypot(residual[0], residual[1]), expected, 1e-9);
    EXPECT_NEAR(residual[2], 0., 1e-9);
  }
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
