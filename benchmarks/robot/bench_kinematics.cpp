// The cost of the robot's kinematics (thesis 3.3.1): forward kinematics of the whole humanoid
// (55 links, 48 joints), the world collision shapes, and arm inverse-kinematics solves for palm
// and elbow targets (and palm orientation) made by FK of seeded random in-limit configurations.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <vector>

#include "fixtures.hpp"
#include "wbgrasp/io/robot_json.hpp"
#include "wbgrasp/robot.hpp"

namespace {

using namespace wbgrasp;

using bench::humanoid;

/// 256 seeded random in-limit configurations.
const std::vector<VectorX<double>>& configurations() {
  static const std::vector<VectorX<double>> qs = [] {
    std::mt19937_64 rng(1);
    std::vector<VectorX<double>> out;
    const RobotModel& m = humanoid();
    for (int i = 0; i < 256; ++i) {
      VectorX<double> q(m.configuration_size());
      for (Eigen::Index k = 0; k < q.size(); ++k)
        q[k] = m.lower_limits()[k] +
               std::uniform_real_distribution<double>(0, 1)(rng) * (m.upper_limits()[k] - m.lower_limits()[k]);
      out.push_back(q);
    }
    return out;
  }();
  return qs;
}

void BM_forward_kinematics(benchmark::State& state) {
  const RobotModel& m = humanoid();
  RobotData d(m);
  const auto& qs = configurations();
  std::size_t i = 0;
  for (auto _ : state) {
    forward_kinematics(m, d, qs[i++ % qs.size()]);
    benchmark::DoNotOptimize(d.X_WL.back().p.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_forward_kinematics);

void BM_world_collision_shapes(benchmark::State& state) {
  const RobotModel& m = humanoid();
  RobotData d(m);
  forward_kinematics(m, d, configurations()[0]);
  std::vector<PartShapeTpl<double>> shapes;
  for (auto _ : state) {
    shapes.clear();
    append_world_collision_shapes(m, d, shapes);
    benchmark::DoNotOptimize(shapes.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_world_collision_shapes);

/// IK solves per second; arg 0: palm and elbow positions, 1: plus palm orientation.
void BM_arm_ik(benchmark::State& state) {
  const RobotModel& m = humanoid();
  RobotData d(m);
  std::vector<ArmIkRequest> requests;
  for (const auto& q : configurations()) {
    forward_kinematics(m, d, q);
    ArmIkRequest r;
    r.side = requests.size() % 2 ? Side::left : Side::right;
    r.palm_position = palm_point(m, d, r.side);
    r.elbow_position = elbow_point(m, d, r.side);
    if (state.range(0) == 1) r.palm_orientation = link_pose(d, m.hand(r.side).palm).R;
    requests.push_back(r);
  }
  const VectorX<double> q0 = m.neutral_configuration();
  std::size_t i = 0, reached = 0, total = 0;
  ArmIkResult res;
  for (auto _ : state) {
    reached += solve_arm_ik(m, d, q0, requests[i++ % requests.size()], res) ? 1 : 0;
    ++total;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["reached"] = static_cast<double>(reached) / static_cast<double>(total);
}
BENCHMARK(BM_arm_ik)->Arg(0)->Arg(1);

}  // namespace
