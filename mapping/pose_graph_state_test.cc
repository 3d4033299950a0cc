#include "mapping/pose_graph_state.h"

#include <memory>
#include <vector>

#include "common/thread_pool.h"
#include "google/protobuf/io/coded_stream.h"
#include "google/protobuf/io/zero_copy_stream_impl_lite.h"
#include "gtest/gtest.h"
#include "mapping/pose_graph/pose_graph_options_for_testing.h"
#include "mapping/pose_graph/synthetic_room_for_testing.h"

namespace thermal_slam {
namespace mapping {
namespace {

std::string Bytes(const google::protobuf::Message& message) {
  std::string bytes;
  google::protobuf::io::StringOutputStream stream(&bytes);
  google::protobuf::io::CodedOutputStream coded(&stream);
  coded.SetSerializationDeterministic(true);
  message.SerializeToCodedStream(&coded);
  coded.Trim();
  return bytes;
}

// A drive around the synthetic room fed to a pose graph as trajectory 0.
void BuildGraph(PoseGraph2D* pose_graph) {
  proto::SubmapsOptions submaps = testing::ShippedSubmapsOptions();
  submaps.set_num_range_data(10);
  ActiveSubmaps2D active(submaps);
  const std::vector<testing::Segment> walls = testing::SyntheticRoom();
  const std::vector<common::Rigid2d> drive = testing::LoopDrive(0.3, 0.6);
  for (size_t i = 0; i < drive.size(); ++i) {
    const sensor::PointCloud scan =
        testing::SimulateScan(walls, drive[i], static_cast<unsigned>(i));
    auto node = std::make_shared<TrajectoryNode::Data>();
    node->time = common::FromNanoseconds(1000000000 + 100000000 * int64_t(i));
    node->local_pose = common::Rigid3d::FromRigid2(drive[i]);
    node->gravity_alignment =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()));
    node->filtered_gravity_aligned_point_cloud = scan;
    node->gravity_aligned_returns = scan;
    pose_graph->AddNode(
        node, 0, active.InsertRangeData(testing::ToRangeData(scan, drive[i])));
  }
  pose_graph->FinishTrajectory(0);
  pose_graph->RunFinalOptimization();
}

TEST(PoseGraphStateTest, NodeRoundTripIsExact) {
  TrajectoryNode node;
  auto data = std::make_shared<TrajectoryNode::Data>();
  data->time = common::FromNanoseconds(1234567890123456789);
  data->gravity_alignment = Eigen::Quaterniond(
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 0).normalized()));
  data->filtered_gravity_aligned_point_cloud = {{1.f, 2.f, 0.f},
                                                {0.1f, -3.3f, 0.f}};
  data->gravity_aligned_returns = {{7.f, 8.f, 0.25f}};
  data->local_pose =
      common::Rigid3d::FromRigid2(common::Rigid2d({1.5, -2.}, 0.7));
  node.constant_data = data;
  node.global_pose =
      common::Rigid3d::FromRigid2(common::Rigid2d({3., 4.}, -2.9));
  const proto::NodeState proto = NodeToProto(NodeId{2, 17}, node);
  const absl::StatusOr<NodeFromState> back = NodeFromProto(proto);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->id, (NodeId{2, 17}));
  EXPECT_EQ(back->node.constant_data->time, data->time);
  EXPECT_EQ(back->node.constant_data->gravity_aligned_returns,
            data->gravity_aligned_returns);
  EXPECT_EQ(back->node.constant_data->filtered_gravity_aligned_point_cloud,
            data->filtered_gravity_aligned_point_cloud);
  EXPECT_EQ(back->node.global_pose.rotation().coeffs(),
            node.global_pose.rotation().coeffs());
  EXPECT_EQ(Bytes(NodeToProto(back->id, back->node)), Bytes(proto));
}

TEST(PoseGraphStateTest, BadRecordsAreRejectedWithTheirName) {
  TrajectoryNode node;
  node.constant_data = std::make_shared<TrajectoryNode::Data>();
  proto::NodeState proto = NodeToProto(NodeId{0, 3}, node);
  proto.mutable_gravity_aligned_returns()->add_xyz(1.f);
  absl::StatusOr<NodeFromState> back = NodeFromProto(proto);
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.status().message().find("node (0, 3) gravity_aligned_returns"),
            std::string::npos)
      << back.status();
  EXPECT_NE(back.status().message().find("multiple of 3"), std::string::npos);

  proto = NodeToProto(NodeId{0, 3}, node);
  proto.mutable_global_pose()->mutable_rotation()->set_w(2.);
  back = NodeFromProto(proto);
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.status().message().find("global_pose"), std::string::npos);

  proto = NodeToProto(NodeId{0, 3}, node);
  proto.mutable_local_pose()->mutable_translation()->set_x(std::nan(""));
  EXPECT_FALSE(NodeFromProto(proto).ok());

  proto = NodeToProto(NodeId{-1, 3}, node);
  EXPECT_FALSE(NodeFromProto(proto).ok());

  Constraint constraint{SubmapId{0, 1},
                        NodeId{0, 2},
                        {common::Rigid3d::Identity(), 1., 2.},
                        Constraint::INTER_SUBMAP};
  proto::ConstraintState c = ConstraintToProto(constraint);
  c.set_tag(static_cast<proto::ConstraintState::Tag>(7));
  absl::StatusOr<Constraint> cb = ConstraintFromProto(c);
  ASSERT_FALSE(cb.ok());
  EXPECT_NE(cb.status().message().find("unknown tag 7"), std::string::npos);
  c = ConstraintToProto(constraint);
  c.set_rotation_weight(-1.);
  EXPECT_FALSE(ConstraintFromProto(c).ok());
  c = ConstraintToProto(constraint);
  cb = ConstraintFromProto(c);
  ASSERT_TRUE(cb.ok());
  EXPECT_EQ(cb->tag, Constraint::INTER_SUBMAP);
  EXPECT_EQ(cb->pose.rotation_weight, 2.);
}

TEST(PoseGraphStateTest, ExtractRestoreExtractGivesTheSameRecords) {
  common::ThreadPool pool(1);
  PoseGraph2D original(testing::ShippedPoseGraphOptions(), &pool);
  BuildGraph(&original);
  const PoseGraphState state = ExtractPoseGraphState(original, {0});
  ASSERT_EQ(state.trajectories.size(), 1u);
  EXPECT_FALSE(state.trajectories[0].frozen());
  EXPECT_GT(state.submaps.size(), 2u);
  EXPECT_EQ(state.nodes.size(), original.GetTrajectoryNodes().size());
  EXPECT_EQ(state.constraints.size(), original.constraints().size());
  for (size_t i = 1; i < state.constraints.size(); ++i) {
    const auto key = [](const proto::ConstraintState& c) {
      return std::make_tuple(
          c.submap_id().trajectory_id(), c.submap_id().submap_index(),
          c.node_id().trajectory_id(), c.node_id().node_index());
    };
    EXPECT_LE(key(state.constraints[i - 1]), key(state.constraints[i]));
  }

  PoseGraph2D restored(testing::ShippedPoseGraphOptions(), &pool);
  ASSERT_TRUE(
      RestorePoseGraphState(state, /*freeze_all=*/true, &restored).ok());
  EXPECT_TRUE(restored.IsTrajectoryFrozen(0));
  const PoseGraphState again = ExtractPoseGraphState(restored, {});
  ASSERT_EQ(again.nodes.size(), state.nodes.size());
  // Poses pass through the optimisation problem's 2D poses: equal to
  // rounding; everything else exactly.
  for (size_t i = 0; i < state.nodes.size(); ++i) {
    proto::NodeState a = state.nodes[i];
    proto::NodeState b = again.nodes[i];
    EXPECT_NEAR(a.global_pose().translation().x(),
                b.global_pose().translation().x(), 1e-12);
    EXPECT_NEAR(a.global_pose().rotation().z(), b.global_pose().rotation().z(),
                1e-12);
    a.clear_global_pose();
    b.clear_global_pose();
    EXPECT_EQ(Bytes(a), Bytes(b)) << i;
  }
  for (size_t i = 0; i < state.submaps.size(); ++i) {
    EXPECT_EQ(Bytes(state.submaps[i].submap()),
              Bytes(again.submaps[i].submap()));
  }
  ASSERT_EQ(again.constraints.size(), state.constraints.size());
  for (size_t i = 0; i < state.constraints.size(); ++i) {
    EXPECT_EQ(Bytes(state.constraints[i]), Bytes(again.constraints[i])) << i;
  }
  EXPECT_TRUE(again.trajectories[0].frozen());

  // Restoring the same ids twice is an error naming the duplicate.
  const absl::Status status = RestorePoseGraphState(state, false, &restored);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("duplicate"), std::string::npos) << status;
}

TEST(PoseGraphStateTest, ConstraintToAnUnknownSubmapIsRejected) {
  common::ThreadPool pool(1);
  PoseGraph2D original(testing::ShippedPoseGraphOptions(), &pool);
  BuildGraph(&original);
  PoseGraphState state = ExtractPoseGraphState(original, {0});
  state.constraints.back().mutable_submap_id()->set_submap_index(999);
  PoseGraph2D restored(testing::ShippedPoseGraphOptions(), &pool);
  const absl::Status status = RestorePoseGraphState(state, false, &restored);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("unknown submap"), std::string::npos)
      << status;
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
