#ifndef THERMAL_SLAM_THERMAL_SLAM_STATE_SMALL_STATE_FOR_TESTING_H_
#define THERMAL_SLAM_THERMAL_SLAM_STATE_SMALL_STATE_FOR_TESTING_H_

// Test helper (header only).

#include <memory>
#include <string>
#include <vector>

#include "common/rigid_transform.h"
#include "common/time.h"
#include "mapping/pose_graph_state.h"
#include "mapping/probability_grid.h"
#include "mapping/submap_2d.h"
#include "thermal_slam/state/state_file.h"
#include "thermal_slam/thermal/thermal_state.h"

namespace thermal_slam {
namespace state {

// A valid state of a few hundred bytes for tests: one trajectory with three
// scans (the second dropped by the motion filter), one submap, two nodes, two
// intra-submap constraints, a thermal cloud for the second node and a
// two-point thermal map; the site is named 'site_name'.
inline SavedState SmallStateForTesting(const std::string& site_name) {
  SavedState state;
  state.header = CurrentHeader();
  state.options.set_robot_name("test_robot");
  state.session.set_site_name(site_name);
  state.session.set_start_time_ns(1000);
  state.session.set_end_time_ns(2000);
  state.session.set_hours_since_pour(24.5);

  proto::TrajectoryState& trajectory = state.trajectories.emplace_back();
  trajectory.set_trajectory_id(0);
  for (int i = 0; i < 3; ++i) {
    trajectory.mutable_scans()->add_time_ns(1000 + 100 * i);
    for (const double v : {0.1 * i, 0., 0., 0., 0., 0., 1.}) {
      trajectory.mutable_scans()->add_local_pose(v);
    }
    trajectory.mutable_scans()->add_node_index(i == 1 ? -1 : i / 2);
  }

  auto grid = std::make_unique<mapping::ProbabilityGrid>(mapping::MapLimits(
      0.05, Eigen::Vector2d(1., 1.), mapping::CellLimits{40, 40}));
  grid->SetProbability(Eigen::Array2i(3, 4), 0.8f);
  grid->FinishUpdate();
  mapping::Submap2D submap(Eigen::Vector2f(0.f, 0.f), std::move(grid));
  proto::SubmapState& submap_state = state.submaps.emplace_back();
  submap_state.mutable_id()->set_trajectory_id(0);
  submap_state.mutable_id()->set_submap_index(0);
  submap_state.mutable_global_pose()->mutable_rotation()->set_w(1.);
  *submap_state.mutable_submap() = submap.ToProto();

  for (int i = 0; i < 2; ++i) {
    mapping::TrajectoryNode node;
    auto data = std::make_shared<mapping::TrajectoryNode::Data>();
    data->time = common::FromNanoseconds(1000 + 200 * i);
    data->gravity_aligned_returns = {{1.f, 0.5f * i, 0.f}};
    data->filtered_gravity_aligned_point_cloud = {{1.f, 0.5f * i, 0.f}};
    data->local_pose =
        common::Rigid3d::FromRigid2(common::Rigid2d({0.2 * i, 0.}, 0.));
    node.constant_data = data;
    node.global_pose = data->local_pose;
    state.nodes.push_back(mapping::NodeToProto(mapping::NodeId{0, i}, node));
    state.constraints.push_back(mapping::ConstraintToProto(
        mapping::Constraint{mapping::SubmapId{0, 0},
                            mapping::NodeId{0, i},
                            {data->local_pose, 10., 20.},
                            mapping::Constraint::INTRA_SUBMAP}));
  }
  thermal::ThermalCloud cloud;
  cloud.node_time = common::FromNanoseconds(1200);
  cloud.image_time = common::FromNanoseconds(1190);
  cloud.points.push_back(thermal::ThermalPoint{
      {1.f, 0.5f, 0.3f}, {-1.f, 0.f}, 21.5f, 1.1f, 0.1f, 0.002f, 0});
  state.thermal_clouds.push_back(
      thermal::ThermalCloudToProto(mapping::NodeId{0, 1}, cloud));
  std::vector<thermal::ThermalMapPoint> points(2);
  for (auto& point : points) {
    point = thermal::ThermalMapPoint{{1.f, 0.5f, 0.3f},
                                     {-1.f, 0.f},
                                     21.5f,
                                     0.f,
                                     1,
                                     common::FromNanoseconds(1190),
                                     common::FromNanoseconds(1190),
                                     0.f};
  }
  state.thermal_map = thermal::ThermalMapToProto(points);
  return state;
}

}  // namespace state
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_STATE_SMALL_STATE_FOR_TESTING_H_
