#include "mapping/pose_graph_2d.h"

#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "common/math.h"
#include "common/thread_pool.h"
#include "gtest/gtest.h"
#include "mapping/pose_graph/pose_graph_options_for_testing.h"
#include "mapping/pose_graph/synthetic_room_for_testing.h"
#include "mapping/submap_2d.h"

namespace thermal_slam {
namespace mapping {
namespace {

using common::Rigid2d;

// Local SLAM stand-in: scans ray-cast at the true poses, inserted into
// submaps at poses that drift (a heading bias and noise per node), as scan
// matching against the active submap would leave them.
struct SimulatedRun {
  SimulatedRun(const std::vector<Rigid2d>& true_poses, double heading_bias,
               unsigned seed)
      : truth(true_poses) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0., 0.005);
    Rigid2d local = truth.front();
    for (size_t i = 0; i < truth.size(); ++i) {
      if (i > 0) {
        const Rigid2d step = truth[i - 1].inverse() * truth[i];
        local = local * Rigid2d(step.translation() +
                                    Eigen::Vector2d(noise(rng), noise(rng)),
                                step.rotation().angle() + heading_bias +
                                    0.2 * noise(rng));
      }
      local_poses.push_back(local);
    }
  }

  // Feeds every node to 'pose_graph' as trajectory 'trajectory_id'.
  void Run(int trajectory_id, const proto::SubmapsOptions& submaps_options,
           PoseGraph2D* pose_graph) const {
    const std::vector<testing::Segment> walls = testing::SyntheticRoom();
    ActiveSubmaps2D active(submaps_options);
    for (size_t i = 0; i < truth.size(); ++i) {
      const sensor::PointCloud scan = testing::SimulateScan(
          walls, truth[i], static_cast<unsigned>(trajectory_id * 100000 + i));
      auto node = std::make_shared<TrajectoryNode::Data>();
      node->time = common::FromNanoseconds(static_cast<int64_t>(i) * 100000000);
      node->local_pose = common::Rigid3d::FromRigid2(local_poses[i]);
      node->filtered_gravity_aligned_point_cloud = scan;
      const auto insertion_submaps =
          active.InsertRangeData(testing::ToRangeData(scan, local_poses[i]));
      pose_graph->AddNode(node, trajectory_id, insertion_submaps);
    }
  }

  // Largest position and heading errors of 'poses' against the truth, after
  // the rigid alignment of the positions that fits best (least squares).
  void Errors(const std::vector<Rigid2d>& poses, double* max_translation,
              double* max_degrees) const {
    CHECK_EQ(poses.size(), truth.size());
    Eigen::Vector2d mean_pose = Eigen::Vector2d::Zero();
    Eigen::Vector2d mean_truth = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < truth.size(); ++i) {
      mean_pose += poses[i].translation() / truth.size();
      mean_truth += truth[i].translation() / truth.size();
    }
    double cross = 0.;
    double dot = 0.;
    for (size_t i = 0; i < truth.size(); ++i) {
      const Eigen::Vector2d p = poses[i].translation() - mean_pose;
      const Eigen::Vector2d q = truth[i].translation() - mean_truth;
      dot += p.dot(q);
      cross += p.x() * q.y() - p.y() * q.x();
    }
    const double angle = std::atan2(cross, dot);
    const Rigid2d align =
        Rigid2d(mean_truth, angle) * Rigid2d::Translation(-mean_pose);
    *max_translation = 0.;
    *max_degrees = 0.;
    for (size_t i = 0; i < truth.size(); ++i) {
      const Rigid2d error = truth[i].inverse() * align * poses[i];
      *max_translation = std::max(*max_translation, error.translation().norm());
      *max_degrees = std::max(
          *max_degrees, std::abs(common::RadToDeg(error.normalized_angle())));
    }
  }

  std::vector<Rigid2d> truth;
  std::vector<Rigid2d> local_poses;
};

std::vector<Rigid2d> GlobalPoses(const PoseGraph2D& pose_graph,
                                 int trajectory_id) {
  std::vector<Rigid2d> poses;
  for (const auto& [id, node] : pose_graph.GetTrajectoryNodes()) {
    if (id.trajectory_id == trajectory_id) {
      poses.push_back(node.global_pose.ToRigid2());
    }
  }
  return poses;
}

proto::SubmapsOptions TestSubmapsOptions() {
  proto::SubmapsOptions options = testing::ShippedSubmapsOptions();
  options.set_num_range_data(20);
  return options;
}

proto::PoseGraphOptions TestPoseGraphOptions() {
  proto::PoseGraphOptions options = testing::ShippedPoseGraphOptions();
  options.set_optimize_every_n_nodes(20);
  // The drift here stays well inside a smaller window than the shipped
  // one, which keeps the test fast.
  auto* matcher = options.mutable_constraint_builder()
                      ->mutable_fast_correlative_scan_matcher();
  matcher->set_linear_search_window(3.);
  matcher->set_angular_search_window(common::DegToRad(15.));
  return options;
}

TEST(PoseGraph2DTest, ClosesTheLoopOfADriftingRun) {
  // 1.2 laps of a 28 m loop, a node every 0.2 m; 0.05 degree heading drift
  // per node (about 8 degrees over the run) and noise.
  const SimulatedRun run(testing::LoopDrive(0.2, 1.2), common::DegToRad(0.05),
                         5);
  double drift_translation, drift_degrees;
  run.Errors(run.local_poses, &drift_translation, &drift_degrees);
  EXPECT_GT(drift_translation, 0.4);
  EXPECT_GT(drift_degrees, 4.);

  common::ThreadPool pool(1);
  PoseGraph2D pose_graph(TestPoseGraphOptions(), &pool);
  run.Run(0, TestSubmapsOptions(), &pose_graph);
  pose_graph.FinishTrajectory(0);
  pose_graph.RunFinalOptimization();

  double translation, degrees;
  run.Errors(GlobalPoses(pose_graph, 0), &translation, &degrees);
  const PoseGraph2D::Statistics statistics = pose_graph.statistics();
  std::cout << "drift " << drift_translation << " m " << drift_degrees
            << " deg; optimised " << translation << " m " << degrees << " deg; "
            << statistics.num_inter_submap_constraints << " loop closures of "
            << statistics.searches.local_searches << " searches; "
            << statistics.num_optimizations << " optimisations, last "
            << statistics.last_optimization_seconds << " s\n";
  // The floor: submaps built from drifting poses are themselves bent by up to
  // ~2 degrees, which no pose graph can undo.
  EXPECT_LT(translation, 0.05);
  EXPECT_LT(degrees, 1.5);
  EXPECT_GT(statistics.num_inter_submap_constraints, 0);
  EXPECT_EQ(pose_graph.GetAllSubmapData().size(),
            static_cast<size_t>(run.truth.size() / 20 + 1));
}

// Pulls one node sideways, in the final optimisation only.
class NudgeProvider : public PoseGraphResidualProvider {
 public:
  struct Cost {
    template <typename T>
    bool operator()(const T* const pose, T* residual) const {
      residual[0] = T(1000.) * (pose[0] - T(target.x()));
      residual[1] = T(1000.) * (pose[1] - T(target.y()));
      return true;
    }
    Eigen::Vector2d target;
  };

  explicit NudgeProvider(const NodeId& node) : node_(node) {}

  void AddResiduals(const ResidualProviderContext& context,
                    ceres::Problem* problem) override {
    if (!context.is_final_optimization()) {
      ++intermediate_calls;
      EXPECT_TRUE(context.scheduled_by().has_value());
      if (context.scheduled_by().has_value()) {
        scheduled_by.push_back(*context.scheduled_by());
      }
      return;
    }
    EXPECT_FALSE(context.scheduled_by().has_value());
    ++final_calls;
    double* pose = context.node_pose(node_);
    ASSERT_NE(pose, nullptr);
    target = Eigen::Vector2d(pose[0], pose[1]) + Eigen::Vector2d(0., 0.3);
    problem->AddResidualBlock(
        new ceres::AutoDiffCostFunction<Cost, 2, 3>(new Cost{target}), nullptr,
        pose);
  }

  int intermediate_calls = 0;
  int final_calls = 0;
  std::vector<NodeId> scheduled_by;  // of the intermediate calls
  Eigen::Vector2d target;

 private:
  const NodeId node_;
};

TEST(PoseGraph2DTest, ResidualProviderTakesPartInOptimisations) {
  const SimulatedRun run(testing::LoopDrive(0.2, 0.25), 0., 1);
  proto::PoseGraphOptions options = TestPoseGraphOptions();
  options.mutable_constraint_builder()->set_sampling_ratio(0.);
  common::ThreadPool pool(0);
  PoseGraph2D pose_graph(options, &pool);
  NudgeProvider provider({0, 17});
  pose_graph.AddResidualProvider(&provider);
  run.Run(0, TestSubmapsOptions(), &pose_graph);
  // The provider's counters are not the pose graph's: wait for its thread.
  pose_graph.WaitForQueuedNodes();
  const int num_periodic = static_cast<int>(run.truth.size()) / 20;
  EXPECT_EQ(provider.intermediate_calls, num_periodic);
  // Every 20th node scheduled one.
  ASSERT_EQ(provider.scheduled_by.size(), static_cast<size_t>(num_periodic));
  for (int i = 0; i < num_periodic; ++i) {
    EXPECT_EQ(provider.scheduled_by[i], (NodeId{0, 20 * i + 19}));
  }
  pose_graph.RunFinalOptimization();
  EXPECT_EQ(provider.final_calls, 1);
  const std::map<NodeId, TrajectoryNode> nodes =
      pose_graph.GetTrajectoryNodes();
  EXPECT_LT(
      (nodes.at({0, 17}).global_pose.translation().head<2>() - provider.target)
          .norm(),
      0.01);
}

// A saved, frozen map and a new trajectory that starts at an unknown place in
// it: whole-submap searches find it, and the old map does not move.
TEST(PoseGraph2DTest, NewTrajectoryRelocalisesInFrozenSavedMap) {
  const std::vector<Rigid2d> drive = testing::LoopDrive(0.2, 1.);
  common::ThreadPool pool(1);
  PoseGraph2D first(TestPoseGraphOptions(), &pool);
  SimulatedRun(drive, 0., 2).Run(0, TestSubmapsOptions(), &first);
  first.FinishTrajectory(0);
  first.RunFinalOptimization();

  proto::PoseGraphOptions options = TestPoseGraphOptions();
  options.set_global_sampling_ratio(0.02);
  PoseGraph2D pose_graph(options, &pool);
  for (const auto& [id, data] : first.GetAllSubmapData()) {
    ASSERT_TRUE(
        pose_graph.AddSubmapFromSavedState(id, data.submap, data.pose).ok());
  }
  for (const auto& [id, node] : first.GetTrajectoryNodes()) {
    ASSERT_TRUE(
        pose_graph
            .AddNodeFromSavedState(id, node.constant_data, node.global_pose)
            .ok());
  }
  for (const Constraint& constraint : first.constraints()) {
    ASSERT_TRUE(pose_graph.AddConstraint(constraint).ok());
  }
  // Damaged state is refused with a message naming the id.
  const absl::Status duplicate = pose_graph.AddNodeFromSavedState(
      {0, 3}, first.GetTrajectoryNodes().at({0, 3}).constant_data,
      common::Rigid3d::Identity());
  EXPECT_FALSE(duplicate.ok());
  EXPECT_NE(duplicate.message().find("duplicate saved node (0, 3)"),
            std::string::npos)
      << duplicate;
  Constraint dangling = first.constraints().front();
  dangling.node_id = NodeId{7, 0};
  const absl::Status unknown = pose_graph.AddConstraint(dangling);
  EXPECT_FALSE(unknown.ok());
  EXPECT_NE(unknown.message().find("(7, 0): unknown node"), std::string::npos)
      << unknown;
  pose_graph.FreezeTrajectory(0);
  EXPECT_TRUE(pose_graph.IsTrajectoryFrozen(0));
  EXPECT_FALSE(pose_graph.IsTrajectoryFrozen(1));

  // Trajectory 1 drives part of the loop again; its local frame starts at its
  // first pose, which the pose graph does not know.
  const std::vector<Rigid2d> part(drive.begin() + 50, drive.begin() + 110);
  SimulatedRun second(part, 0., 3);
  const Rigid2d start = second.truth.front();
  for (Rigid2d& pose : second.local_poses) pose = start.inverse() * pose;
  second.Run(1, TestSubmapsOptions(), &pose_graph);
  pose_graph.FinishTrajectory(1);
  pose_graph.RunFinalOptimization();

  // The frozen map is where it was.
  const std::map<NodeId, TrajectoryNode> before = first.GetTrajectoryNodes();
  const std::map<NodeId, TrajectoryNode> after =
      pose_graph.GetTrajectoryNodes();
  for (const auto& [id, node] : before) {
    EXPECT_EQ(after.at(id).global_pose.translation(),
              node.global_pose.translation());
  }
  // Trajectory 1 found its place: in the map frame (the first run's, which
  // starts at drive[0] like the truth).
  const Rigid2d map_from_truth =
      before.begin()->second.global_pose.ToRigid2() * drive.front().inverse();
  const Rigid2d local_to_global =
      pose_graph.GetLocalToGlobalTransform(1).ToRigid2();
  const Rigid2d expected = map_from_truth * start;
  EXPECT_LT((local_to_global.translation() - expected.translation()).norm(),
            0.1)
      << local_to_global << " vs " << expected;
  EXPECT_LT(
      std::abs(common::NormalizeAngleDifference(
          local_to_global.rotation().angle() - expected.rotation().angle())),
      common::DegToRad(1.));
  int between_trajectories = 0;
  for (const Constraint& constraint : pose_graph.constraints()) {
    if (constraint.node_id.trajectory_id == 1 &&
        constraint.submap_id.trajectory_id == 0) {
      ++between_trajectories;
    }
  }
  EXPECT_GT(between_trajectories, 0);
  EXPECT_GT(pose_graph.statistics().searches.global_matches, 0);
}

// The whole pipeline gives identical poses on 1 and 2 threads.
TEST(PoseGraph2DTest, DeterministicForAFixedThreadCount) {
  const SimulatedRun run(testing::LoopDrive(0.2, 0.8), common::DegToRad(0.1),
                         9);
  const auto poses = [&run](int num_threads) {
    common::ThreadPool pool(num_threads);
    PoseGraph2D pose_graph(TestPoseGraphOptions(), &pool);
    run.Run(0, TestSubmapsOptions(), &pose_graph);
    pose_graph.RunFinalOptimization();
    return GlobalPoses(pose_graph, 0);
  };
  const std::vector<Rigid2d> one = poses(1);
  const std::vector<Rigid2d> two = poses(2);
  ASSERT_EQ(one.size(), two.size());
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].translation(), two[i].translation()) << i;
    EXPECT_EQ(one[i].rotation().angle(), two[i].rotation().angle()) << i;
  }
}

// Local SLAM running ahead (a queue of 1 or of the shipped length) gives the
// graph that inserting each node inside AddNode gives, bit for bit.
TEST(PoseGraph2DTest, QueuedNodesGiveTheSameGraphAsInsertionInAddNode) {
  const SimulatedRun run(testing::LoopDrive(0.2, 0.8), common::DegToRad(0.1),
                         9);
  const auto build = [&run](int max_queued_nodes,
                            std::vector<Constraint>* constraints) {
    proto::PoseGraphOptions options = TestPoseGraphOptions();
    options.set_max_queued_nodes(max_queued_nodes);
    common::ThreadPool pool(1);
    PoseGraph2D pose_graph(options, &pool);
    run.Run(0, TestSubmapsOptions(), &pose_graph);
    pose_graph.RunFinalOptimization();
    *constraints = pose_graph.constraints();
    const PoseGraph2D::Statistics statistics = pose_graph.statistics();
    EXPECT_LE(statistics.max_queue_length, max_queued_nodes);
    EXPECT_EQ(statistics.num_optimizations,
              static_cast<int>(run.truth.size()) / 20 + 1);
    return GlobalPoses(pose_graph, 0);
  };
  ASSERT_GT(testing::ShippedPoseGraphOptions().max_queued_nodes(), 1);
  std::vector<Constraint> in_add_node_constraints;
  const std::vector<Rigid2d> in_add_node = build(0, &in_add_node_constraints);
  for (const int max_queued_nodes :
       {1, testing::ShippedPoseGraphOptions().max_queued_nodes()}) {
    SCOPED_TRACE(max_queued_nodes);
    std::vector<Constraint> queued_constraints;
    const std::vector<Rigid2d> queued =
        build(max_queued_nodes, &queued_constraints);
    ASSERT_EQ(queued.size(), in_add_node.size());
    for (size_t i = 0; i < queued.size(); ++i) {
      EXPECT_EQ(queued[i].translation(), in_add_node[i].translation()) << i;
      EXPECT_EQ(queued[i].rotation().angle(), in_add_node[i].rotation().angle())
          << i;
    }
    ASSERT_EQ(queued_constraints.size(), in_add_node_constraints.size());
    for (size_t i = 0; i < queued_constraints.size(); ++i) {
      EXPECT_EQ(queued_constraints[i].submap_id,
                in_add_node_constraints[i].submap_id);
      EXPECT_EQ(queued_constraints[i].node_id,
                in_add_node_constraints[i].node_id);
      EXPECT_TRUE(queued_constraints[i].pose.zbar_ij.translation() ==
                  in_add_node_constraints[i].pose.zbar_ij.translation())
          << i;
    }
  }
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
