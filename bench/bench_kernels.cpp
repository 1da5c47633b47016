// Micro-benchmarks of the flow kernels on the thesis grid (one rank).
#include <benchmark/benchmark.h>
#include <mpi.h>

#include "core/grid.hpp"
#include "core/mpi_comm.hpp"
#include "coupling/analytic_samplers.hpp"
#include "coupling/grains_in_flow.hpp"
#include "coupling/les_sampler.hpp"
#include "flow/channel_flow.hpp"
#include "flow/initial_condition.hpp"
#include "flow/poisson_fft.hpp"
#include "flow/poisson_petsc.hpp"
#include "particles/particle_system.hpp"

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace {
salto::GridSpec thesis_grid() {
  salto::GridSpec s;
  s.nx = 120;
  s.ny = 110;
  s.nz = 100;
  s.stretching = salto::stretching_for_first_cell(s.ny, 1.0 / 590.0);
  return s;
}

void BM_FftPoisson(benchmark::State& state) {
  const salto::ChannelGrid g(thesis_grid(), 0, 1);
  salto::FftPoissonSolver solver(g, MPI_COMM_WORLD);
  salto::Field3 rhs(g.nx, g.ny, g.nz_local), phi(g.nx, g.ny, g.nz_local);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        rhs(i, j, k) = std::sin(0.1 * i + 0.2 * j + 0.3 * k);
  for (auto _ : state)
    solver.solve(rhs, phi);
  state.counters["ns_per_cell"] = benchmark::Counter(static_cast<double>(g.cells()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
BENCHMARK(BM_FftPoisson)->Unit(benchmark::kMillisecond);

// One forward and one inverse x-z transform of a whole field (the unit the
// Fourier path's step is counted in): ns per cell for the pair, with the
// plans salto runs take (0: FFTW_ESTIMATE) and measured ones (1: FFTW_MEASURE).
void BM_XzTransformPair(benchmark::State& state) {
  const salto::ChannelGrid g(thesis_grid(), 0, 1);
  salto::XzTransform transform(g, MPI_COMM_WORLD,
                               state.range(0) == 0 ? FFTW_ESTIMATE : FFTW_MEASURE);
  salto::Field3 field(g.nx, g.ny, g.nz_local);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        field(i, j, k) = std::sin(0.1 * i + 0.2 * j + 0.3 * k);
  salto::Spectrum modes;
  for (auto _ : state) {
    transform.forward(field, modes);
    transform.inverse(modes, field);
  }
  state.counters["ns_per_cell"] = benchmark::Counter(static_cast<double>(g.cells()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
BENCHMARK(BM_XzTransformPair)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Rk3Step(benchmark::State& state) {
  const salto::ChannelGrid g(thesis_grid(), 0, 1);
  salto::FlowParams p;
  // 0: fft; 1: petsc with its x-z multigrid; 2: petsc with GAMG (both rtol 1e-6).
  p.pressure_solver = state.range(0) ? "petsc" : "fft";
  p.petsc_options = state.range(0) == 2 ? "-ksp_type cg -pc_type gamg -ksp_rtol 1e-6"
                                        : "-ksp_type cg -ksp_rtol 1e-6";
  salto::ChannelFlow flow(g, p, MPI_COMM_WORLD);
  salto::set_initial_condition(flow, {});
  flow.step();
  for (auto _ : state)
    flow.step();
  state.counters["ns_per_cell"] = benchmark::Counter(static_cast<double>(g.cells()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
BENCHMARK(BM_Rk3Step)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(3.0);
// Free flight only: 1000 grains in the log-law flow high above the bed, so no
// impacts change the work; re-seeded every 50 steps outside the timing.
void BM_FreeFlight(benchmark::State& state) {
  static const std::vector<std::vector<std::string>> sets = {
      {"weight", "drag"},
      {"weight", "drag", "lift"},
      {"weight", "drag", "lift", "magnus"},
      {"weight", "drag", "lift", "magnus", "added_mass", "fluid_acceleration"},
      {"weight", "drag", "lift", "basset", "magnus", "added_mass", "fluid_acceleration"}};
  salto::ParticleRunSetup setup;
  setup.params.forces = salto::ForceSet::from_names(sets[static_cast<std::size_t>(state.range(0))]);
  const salto::LogLawSampler flow(setup.params.re_star(), 0.25);
  std::unique_ptr<salto::ParticleSystem> sys;
  long long steps = 0;
  for (auto _ : state) {
    if (steps % 50 == 0) {
      state.PauseTiming();
      sys = std::make_unique<salto::ParticleSystem>(setup, flow, MPI_COMM_WORLD);
      for (int n = 0; n < 1000; ++n)
        sys->add_particle(n, salto::Vec3(0.2 * n, 15.0 + 0.01 * n, 0.1 * n),
                          salto::Vec3(8.0, 0.0, 0.0));
      state.ResumeTiming();
    }
    sys->step();
    ++steps;
  }
  std::string label;
  for (const auto& f : sets[static_cast<std::size_t>(state.range(0))])
    label += f + " ";
  state.SetLabel(label);
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      1000.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FreeFlight)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

// A Re_tau = 590 flow on g from the turbulent initial field.
std::unique_ptr<salto::ChannelFlow> turbulent_590(const salto::ChannelGrid& g) {
  salto::FlowParams fp;
  fp.re_tau = 590.0;
  auto flow = std::make_unique<salto::ChannelFlow>(g, fp, MPI_COMM_WORLD);
  salto::InitialCondition ic;
  ic.type = "turbulent";
  salto::set_initial_condition(*flow, ic);
  return flow;
}

// Grains in the LES as cases/thesis.toml runs them: the thesis grid with a
// turbulent initial field (two captured levels, every derived field), every
// force, 0.69 mm sand at tau*/tau*c = 2.67 over the rough layer (crests at
// y = 0.033 h); Arg: grains, collisions on (1) or off (0), the grid, the
// samples' precision (0 double, 1 single). A whole particle step (flight,
// bed, collisions) per iteration.
void BM_GrainsInLes(benchmark::State& state) {
  // Arg 3 (optional, 1): the quickstart grid 32 x 48 x 32, whose fields fit in cache.
  salto::GridSpec spec = thesis_grid();
  const bool small = state.range(2) != 0;
  if (small) {
    spec.nx = 32, spec.ny = 48, spec.nz = 32;
    spec.stretching = salto::stretching_for_first_cell(spec.ny, 1.0 / 590.0);
  }
  const salto::ChannelGrid g(spec, 0, 1);
  const auto flow_owner = turbulent_590(g);
  salto::ChannelFlow& flow = *flow_owner;
  salto::ParticleRunSetup scene;
  scene.params.forces = salto::ForceSet::from_names(
      {"weight", "drag", "lift", "basset", "magnus", "added_mass", "fluid_acceleration"});
  scene.params.tau_star = 2.67 * 0.032; // tau*/tau*c = 2.67, tau*c = 0.032
  scene.count = state.range(0);
  scene.collisions = state.range(1) != 0;
  scene.seed_height = 3.0;
  const salto::ParticleRunSetup setup = salto::particle_setup_in_channel(scene, g, 590.0);
  const double d_over_h = setup.params.re_star() / 590.0;
  const salto::SampleNeeds all;
  const bool single = state.range(3) != 0;
  salto::FlowLevels levels(g, all, single);
  levels.hold(flow.state(), MPI_COMM_WORLD);
  const double t0 = flow.state().time;
  flow.step();
  levels.push(flow.state(), MPI_COMM_WORLD);
  salto::SnapshotSampler sampler(g, d_over_h, t0, false, 0.033, single);
  sampler.set_levels(&levels);
  salto::ParticleSystem sys(setup, sampler, MPI_COMM_WORLD);
  sys.seed_particles();
  for (int n = 0; n < 20; ++n) // past the launch
    sys.step();
  for (auto _ : state)
    sys.step();
  state.SetLabel(
      std::string(scene.collisions ? "all forces, collisions" : "all forces, no collisions") +
      (small ? ", 32 x 48 x 32" : ", thesis grid") + (single ? ", single-precision samples" : ""));
  state.counters["ns_per_grain_step"] = benchmark::Counter(
      static_cast<double>(scene.count),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_GrainsInLes)
    ->Args({6500, 1, 0, 0})
    ->Args({6500, 0, 0, 0})
    ->Args({6500, 1, 0, 1})
    ->Args({6500, 0, 0, 1})
    ->Args({1000, 0, 0, 0})
    ->Args({3000, 0, 1, 0})
    ->Args({3000, 0, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
// What the grains cost the flow side per flow step: the new level into the
// grains' layout (velocity and every derived field) on the thesis grid.
void BM_FlowLevelsPush(benchmark::State& state) {
  const salto::ChannelGrid g(thesis_grid(), 0, 1);
  const auto flow = turbulent_590(g);
  salto::FlowLevels levels(g, salto::SampleNeeds{});
  for (auto _ : state)
    levels.push(flow->state(), MPI_COMM_WORLD);
  state.counters["ns_per_cell"] = benchmark::Counter(static_cast<double>(g.cells()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
BENCHMARK(BM_FlowLevelsPush)->Unit(benchmark::kMillisecond);

// The machine's limits the grain kernels are measured against (one core).
// Streaming bandwidth: a[i] = b[i] + s c[i] over three 64 MB arrays, 24 bytes
// an element as STREAM counts them (the write's read-for-ownership not counted).
void BM_MachineTriad(benchmark::State& state) {
  const std::size_t n = std::size_t{8} << 20;
  std::vector<double> a(n, 1.0), b(n, 2.0), c(n, 0.5);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i)
      a[i] = b[i] + 0.5 * c[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * 24 * n));
  state.SetLabel("stream triad, 3 x 64 MB");
}
BENCHMARK(BM_MachineTriad)->Unit(benchmark::kMillisecond);

// Independent reads of 64-byte lines at random places in 256 MB (what a
// grain's flow reads are on a large grid): the rate at which the memory
// system serves scattered lines, with every read known in advance.
void BM_MachineRandomLines(benchmark::State& state) {
  constexpr std::size_t kLine = 8; // doubles
  const std::size_t n = std::size_t{32} << 20;
  std::vector<double> data(n, 1.0);
  std::vector<std::uint32_t> at(1u << 20);
  std::mt19937 g(1);
  for (auto& i : at)
    i = static_cast<std::uint32_t>(g() % (n / kLine) * kLine);
  for (auto _ : state) {
    double sum = 0.0;
    for (const std::uint32_t i : at)
      sum += data[i];
    benchmark::DoNotOptimize(sum);
  }
  state.counters["ns_per_line"] = benchmark::Counter(static_cast<double>(at.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
  state.SetLabel("independent 64-byte reads over 256 MB");
}
BENCHMARK(BM_MachineRandomLines)->Unit(benchmark::kMillisecond);

// Peak double-precision arithmetic of the build's lanes: 16 independent
// fused multiply-adds per round on four-wide vectors (x86-64-v3's width).
void BM_MachineFmaPeak(benchmark::State& state) {
  using Lanes = double __attribute__((vector_size(32)));
  constexpr int kChains = 16, kRounds = 1 << 16;
  Lanes acc[kChains];
  for (int c = 0; c < kChains; ++c)
    acc[c] = Lanes{1.0, 1.0, 1.0, 1.0} * (1.0 + 1e-3 * c);
  const Lanes m = {0.999999, 0.999999, 0.999999, 0.999999}, s = {1e-7, 1e-7, 1e-7, 1e-7};
  for (auto _ : state) {
    for (int r = 0; r < kRounds; ++r)
      for (auto& a : acc)
        a = a * m + s;
    benchmark::DoNotOptimize(acc);
  }
  state.counters["flops"] = benchmark::Counter(2.0 * 4 * kChains * kRounds,
                                               benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel("four-wide FMA, 16 chains");
}
BENCHMARK(BM_MachineFmaPeak)->Unit(benchmark::kMillisecond);
} // namespace

int main(int argc, char** argv) {
  salto::MpiSession mpi(&argc, &argv);
  {
    salto::PetscSession petsc;
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  }
  return 0;
}
