#pragma once
// Particle state as a structure of arrays, in particle units (d, u*, d/u*).
// Positions are unwrapped (they keep counting across the periodic x and z
// seams) so displacements for the dispersion statistics come for free.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace salto {

struct ParticleStore {
  std::vector<double> x, y, z;    // centre position
  std::vector<double> u, v, w;    // velocity
  std::vector<double> ox, oy, oz; // spin
  std::vector<std::uint64_t> id;
  std::vector<std::uint8_t> resting;
  // The jump in progress: since the last bed impact.
  std::vector<double> jump_t0, jump_x0, jump_max_y;
  std::vector<std::int64_t> jump_steps, jumps_done;
  std::vector<std::int64_t> collisions;  // particle-particle, per particle
  std::vector<std::int64_t> rest_events; // times it came to rest
  std::vector<std::int64_t> bed_impacts; // impacts on the bed (keys the bed's random numbers)
  std::vector<double> rest_until;        // time at which a resting grain relaunches

  [[nodiscard]] std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  void copy(std::size_t from, std::size_t to);
  // Reorders the grains: grain q of the new order is grain order[q] of the old.
  void permute(const std::vector<std::size_t>& order);
  [[nodiscard]] Vec3 position(std::size_t p) const { return {x[p], y[p], z[p]}; }
  [[nodiscard]] Vec3 velocity(std::size_t p) const { return {u[p], v[p], w[p]}; }
  [[nodiscard]] Vec3 spin(std::size_t p) const { return {ox[p], oy[p], oz[p]}; }
  void set_position(std::size_t p, const Vec3& r) { x[p] = r.x(), y[p] = r.y(), z[p] = r.z(); }
  void set_velocity(std::size_t p, const Vec3& r) { u[p] = r.x(), v[p] = r.y(), w[p] = r.z(); }
  void set_spin(std::size_t p, const Vec3& r) { ox[p] = r.x(), oy[p] = r.y(), oz[p] = r.z(); }
  // Flat records for MPI migration: doubles_per_particle() values each.
  static constexpr std::size_t kRecord = 20;
  void pack(std::size_t p, std::vector<double>& out) const;
  void unpack(std::size_t p, const double* in);
};

} // namespace salto
