#pragma once
// The LES seen by the particles: fluid velocity, velocity at the grain top and
// bottom, vorticity and Du/Dt, interpolated (trilinear) from two time levels
// of the staggered fields and linearly in time between them; the two levels
// are the live flow before and after its step, or two stored snapshots
// (replay). Maps particle units (d, u*, d/u*) to channel units (h, u_tau,
// h/u_tau) with d/h = Re* / Re_tau; the bed crests are the bottom wall, or
// the top of its roughness layer when the LES has one.
#include "coupling/flow_levels.hpp"
#include "coupling/staggered_interpolation.hpp"
#include "particles/flow_sampler.hpp"

namespace salto {

class SnapshotSampler final : public FlowSampler {
public:
  using FlowSampler::sample;
  // d_over_h: grain diameter in channel half-heights; time_origin: channel
  // time (h/u_tau) at particle time 0.
  // cubic: velocities by cubic Lagrange interpolation (fourth order) instead of
  // trilinear; the derived fields (vorticity, (u.grad)u) stay trilinear.
  // crest_height: channel y of the bed crests (the top of the LES roughness
  // layer, flow.roughness.height; 0 for a smooth wall).
  // single: read the levels' single-precision copy (trilinear only).
  SnapshotSampler(const ChannelGrid& g, double d_over_h, double time_origin, bool cubic = false,
                  double crest_height = 0.0, bool single = false);
  // The two levels to interpolate between (not owned).
  void set_levels(const FlowLevels* levels);
  // Channel time at particle time 0 (a replay that loops moves it back a period).
  void set_time_origin(double t0) { t0_ = t0; }
  [[nodiscard]] double time_origin() const { return t0_; }
  [[nodiscard]] FluidSample sample(const Vec3& x, double t,
                                   const SampleNeeds& needs) const override;
  void prefetch(const Vec3& x, const SampleNeeds& needs) const override;
  [[nodiscard]] const char* name() const override { return "les"; }
  [[nodiscard]] double d_over_h() const { return scale_; }
  [[nodiscard]] Vec3 to_channel(const Vec3& x) const {
    return {x.x() * scale_, crest_ + x.y() * scale_, x.z() * scale_};
  }
  [[nodiscard]] double to_particle_time(double t_channel) const {
    return (t_channel - t0_) / scale_;
  }

private:
  // x and z of a point on the faces and centres (w's z and the centres' z with
  // the velocity's two ghost planes; zd: the centres' z for the derived
  // fields, with their one).
  struct Columns {
    StaggeredInterpolator::Stop xf, xc, zf, zc, zd;
  };
  [[nodiscard]] Columns columns(const Vec3& r) const;
  // Velocity at r (on the columns c), both slots of each component; the
  // centres' y stop of r for the derived fields.
  void velocity_levels(const Columns& c, const Vec3& r, StaggeredInterpolator::Stop& y_centre,
                       double (&both)[3][2]) const;
  template <class Records>
  static void trilinear_velocity(const Records& vel, const Columns& c,
                                 const StaggeredInterpolator::Stop& yc,
                                 const StaggeredInterpolator::Stop& yf, double (&both)[3][2]);
  const ChannelGrid& g_;
  StaggeredInterpolator interp_;
  double scale_, t0_, crest_;
  bool cubic_, single_;
  const FlowLevels* levels_ = nullptr;
};

} // namespace salto
