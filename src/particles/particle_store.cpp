#include "particles/particle_store.hpp"

#include <cstring>

namespace salto {

void ParticleStore::resize(std::size_t n) {
  for (auto* a :
       {&x, &y, &z, &u, &v, &w, &ox, &oy, &oz, &jump_t0, &jump_x0, &jump_max_y, &rest_until})
    a->resize(n, 0.0);
  id.resize(n, 0);
  resting.resize(n, 0);
  for (auto* a : {&jump_steps, &jumps_done, &collisions, &rest_events, &bed_impacts})
    a->resize(n, 0);
}

void ParticleStore::copy(std::size_t from, std::size_t to) {
  if (from == to) return;
  for (auto* a :
       {&x, &y, &z, &u, &v, &w, &ox, &oy, &oz, &jump_t0, &jump_x0, &jump_max_y, &rest_until})
    (*a)[to] = (*a)[from];
  id[to] = id[from];
  resting[to] = resting[from];
  for (auto* a : {&jump_steps, &jumps_done, &collisions, &rest_events, &bed_impacts})
    (*a)[to] = (*a)[from];
}

namespace {
template <class T> void permute_array(std::vector<T>& a, const std::vector<std::size_t>& order) {
  std::vector<T> out(a.size());
  for (std::size_t q = 0; q < order.size(); ++q)
    out[q] = a[order[q]];
  a.swap(out);
}
} // namespace

void ParticleStore::permute(const std::vector<std::size_t>& order) {
  for (auto* a :
       {&x, &y, &z, &u, &v, &w, &ox, &oy, &oz, &jump_t0, &jump_x0, &jump_max_y, &rest_until})
    permute_array(*a, order);
  permute_array(id, order);
  permute_array(resting, order);
  for (auto* a : {&jump_steps, &jumps_done, &collisions, &rest_events, &bed_impacts})
    permute_array(*a, order);
}

namespace {
double bits_of(std::int64_t i) {
  double d;
  std::memcpy(&d, &i, sizeof d);
  return d;
}
std::int64_t int_of(double d) {
  std::int64_t i;
  std::memcpy(&i, &d, sizeof i);
  return i;
}
} // namespace

void ParticleStore::pack(std::size_t p, std::vector<double>& out) const {
  const double rec[kRecord] = {x[p],
                               y[p],
                               z[p],
                               u[p],
                               v[p],
                               w[p],
                               ox[p],
                               oy[p],
                               oz[p],
                               bits_of(static_cast<std::int64_t>(id[p])),
                               static_cast<double>(resting[p]),
                               jump_t0[p],
                               jump_x0[p],
                               jump_max_y[p],
                               bits_of(jump_steps[p]),
                               bits_of(jumps_done[p]),
                               bits_of(collisions[p]),
                               bits_of(rest_events[p]),
                               rest_until[p],
                               bits_of(bed_impacts[p])};
  out.insert(out.end(), rec, rec + kRecord);
}

void ParticleStore::unpack(std::size_t p, const double* r) {
  x[p] = r[0], y[p] = r[1], z[p] = r[2], u[p] = r[3], v[p] = r[4], w[p] = r[5];
  ox[p] = r[6], oy[p] = r[7], oz[p] = r[8];
  id[p] = static_cast<std::uint64_t>(int_of(r[9]));
  resting[p] = static_cast<std::uint8_t>(r[10]);
  jump_t0[p] = r[11], jump_x0[p] = r[12], jump_max_y[p] = r[13];
  jump_steps[p] = int_of(r[14]), jumps_done[p] = int_of(r[15]);
  collisions[p] = int_of(r[16]), rest_events[p] = int_of(r[17]);
  rest_until[p] = r[18];
  bed_impacts[p] = int_of(r[19]);
}

} // namespace salto
