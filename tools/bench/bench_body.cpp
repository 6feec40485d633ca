// Body benchmarks (issue 3 target: BM_Crossflow >= 50,000 distributions/s/core, tables cached).
#include <benchmark/benchmark.h>

#include <memory>

#include "engine/body/body_coefficients.hpp"
#include "engine/body/crossflow.hpp"
#include "engine/core/units.hpp"
#include "engine/gas/cone_table.hpp"

namespace {

using namespace spinfin;

const body::SurfaceFlow& blunt_cone_at_mach_10() {
  static const body::SurfaceFlow flow(body::make_sphere_cone(deg_to_rad(10.0), 0.25),
                                      body::FreeStream{10.0, {}, {}});
  return flow;
}

// One full distribution: 37 nodes at 5 deg, blunt 10 deg cone, Mach 10, alpha 5 deg.
void crossflow_with(benchmark::State& state, body::EntropyModel entropy) {
  const body::SurfaceFlow& flow = blunt_cone_at_mach_10();
  body::CrossflowOptions o;
  o.entropy = entropy;
  double alpha = deg_to_rad(5.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(alpha);
    benchmark::DoNotOptimize(body::crossflow(flow, alpha, o));
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_Crossflow(benchmark::State& state) { crossflow_with(state, body::EntropyModel::blunt); }
BENCHMARK(BM_Crossflow);

// The same with the continuous `auto` entropy: one entropy-layer swallowing solution (64 Simpson
// panels of Rotta's mass balance) per distribution on top.
void BM_CrossflowAutoEntropy(benchmark::State& state) { crossflow_with(state, body::EntropyModel::automatic); }
BENCHMARK(BM_CrossflowAutoEntropy);

// Fin-side use: the local flow at an arbitrary roll angle from a distribution.
void BM_CrossflowAt(benchmark::State& state) {
  const body::CrossflowDistribution d = body::crossflow(blunt_cone_at_mach_10(), deg_to_rad(5.0));
  double roll = 1.234;
  for (auto _ : state) {
    benchmark::DoNotOptimize(roll);
    benchmark::DoNotOptimize(d.at(roll));
  }
}
BENCHMARK(BM_CrossflowAt);

// Everything `spinfin body` prints: CN, CA, Cm and Cmq at alpha, the small-angle derivatives of
// both pressure models (ten body integrations) and one first-order yawed-cone solution.
void BM_BodyAerodynamics(benchmark::State& state) {
  const body::SurfaceFlow& flow = blunt_cone_at_mach_10();
  double alpha = deg_to_rad(5.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(alpha);
    benchmark::DoNotOptimize(body::body_aerodynamics(flow, alpha, 0.6));
  }
}
BENCHMARK(BM_BodyAerodynamics);

void BM_ConeSliceLookup(benchmark::State& state) {
  const gas::ConeSlice& slice = blunt_cone_at_mach_10().cone();
  double angle = deg_to_rad(12.3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(angle);
    benchmark::DoNotOptimize(slice.at(angle));
  }
}
BENCHMARK(BM_ConeSliceLookup);

void BM_ConeTableLookup(benchmark::State& state) {
  static const auto table = gas::ConeTable::build();
  double mach = 6.7, angle = deg_to_rad(12.3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(mach);
    benchmark::DoNotOptimize(angle);
    benchmark::DoNotOptimize(table->at(mach, angle));
  }
}
BENCHMARK(BM_ConeTableLookup);

}  // namespace
