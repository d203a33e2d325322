// Certified A-hat norm at the default relative gap 1e-9 (issue targets: 2-state SISO
// <= 100 us, 14-state S block of a 7-joint PD loop <= 20 ms, medians on 2 cores).
// Run: bash bench/run_ahat.sh
#include "cstab/lti/ahat.hpp"
#include "cstab/lti/pd_loop.hpp"

#include <benchmark/benchmark.h>

using namespace cstab;

namespace {
void run(benchmark::State& state, const StateSpace& G) {
  AhatResult r;
  for (auto _ : state) {
    r = ahatNorm(G);
    benchmark::DoNotOptimize(r);
  }
  state.counters["cells"] = static_cast<double>(r.cells);
  state.counters["rel_gap"] = r.rel_gap;
}
PdGains gains7(bool distinct) {
  Eigen::VectorXd Kp(7), Kv(7);
  if (distinct) {
    Kp << 100, 120, 80, 150, 60, 90, 110;
    Kv << 10, 12, 9, 14, 8, 10, 11;
  } else {
    Kp.setConstant(100);
    Kv.setConstant(10);
  }
  return {Kp, Kv};
}
}  // namespace

static void BM_SISO2_PD(benchmark::State& s) {  // 1 / (s^2 + 10 s + 100): section VII's S, one joint
  run(s, transferFunction({1.0}, {1.0, 10.0, 100.0}));
}
static void BM_SISO2_RutlandLane(benchmark::State& s) {  // slow decay (poles -0.1 +- 0.995i)
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << -0.2, -1, 1, 0;
  B << 1, 0;
  C << -1, 1;
  run(s, StateSpace(A, B, C, Eigen::MatrixXd::Zero(1, 1)));
}
static void BM_S7_spring(benchmark::State& s) {  // 14 states, position rows (7x7)
  run(s, sensitivityS(gains7(false), EnvironmentModel::Spring));
}
static void BM_S7_spring_damper(benchmark::State& s) {  // 14 states, full rows (14x7)
  run(s, sensitivityS(gains7(false), EnvironmentModel::SpringDamper));
}
static void BM_S7_spring_distinct(benchmark::State& s) {  // 14 states, 7 different joints
  run(s, sensitivityS(gains7(true), EnvironmentModel::Spring));
}
static void BM_T7_spring_damper(benchmark::State& s) {  // 14 states, 2x2 blocks
  run(s, complementaryT(gains7(false), EnvironmentModel::SpringDamper));
}
BENCHMARK(BM_SISO2_PD)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SISO2_RutlandLane)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_S7_spring)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_S7_spring_damper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_S7_spring_distinct)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_T7_spring_damper)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
