// The grains' part of a checkpoint (grain_checkpoint.hpp), and what
// ParticleRecorder has sampled, so that a stopped run continues as if it had
// not stopped.
#include "particles/grain_checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/mpi_comm.hpp"
#include "particles/particle_recorder.hpp"
#include "particles/particle_system.hpp"

namespace salto {

namespace {

// The store's columns by name; `real` gets the double columns, `integer`
// the counting ones (ids, flags, counts).
template <class Store, class Real, class Integer>
void visit_columns(Store& s, Real real, Integer integer) {
  real("x", s.x), real("y", s.y), real("z", s.z);
  real("u", s.u), real("v", s.v), real("w", s.w);
  real("omega_x", s.ox), real("omega_y", s.oy), real("omega_z", s.oz);
  real("jump_t0", s.jump_t0), real("jump_x0", s.jump_x0), real("jump_max_y", s.jump_max_y);
  real("rest_until", s.rest_until);
  integer("id", s.id), integer("resting", s.resting);
  integer("jump_steps", s.jump_steps), integer("jumps_done", s.jumps_done);
  integer("collisions", s.collisions), integer("rest_events", s.rest_events);
  integer("bed_impacts", s.bed_impacts);
}

// A count stored as a double: a non-negative whole number below 2^53.
double whole(const std::string& what, double v) {
  if (!(v >= 0.0 && v < 9.0e15 && v == std::floor(v)))
    throw InputError("checkpoint: '" + what + "' holds " + short_number(v) +
                     ", not a count (a corrupt file)");
  return v;
}

std::vector<double> read_sized(H5File& file, const std::string& name, std::size_t size) {
  std::vector<double> v = file.read_array(name);
  if (v.size() != size)
    throw InputError("checkpoint: '" + name + "' holds " + std::to_string(v.size()) +
                     " values, expected " + std::to_string(size) +
                     " (another setup, or a corrupt file)");
  return v;
}

// The same InputError on every rank when one of them (the root, which owns
// the output files) finds `why`.
void refuse_on_all(const Comm& comm, const std::string& why) {
  if (comm.sum(static_cast<long long>(why.empty() ? 0 : 1)) > 0)
    throw InputError(why.empty() ? "checkpoint: refused on rank 0 (see its message)" : why);
}

} // namespace

void GrainCheckpoint::write(const ParticleSystem& grains, H5File& file, const std::string& at) {
  const Comm comm(grains.comm_);
  const std::string g = at + "/grains/";
  file.write_root_array(g + "per_rank",
                        comm.gather_to_root({static_cast<double>(grains.store_.size())}));
  visit_columns(
      grains.store_,
      [&](const char* name, const std::vector<double>& c) {
        file.write_root_array(g + name, comm.gather_to_root(c));
      },
      [&](const char* name, const auto& c) {
        const std::vector<double> as_real(c.begin(), c.end());
        file.write_root_array(g + name, comm.gather_to_root(as_real));
      });
  std::vector<double> basset, full_lengths, full;
  for (std::size_t p = 0; p < grains.store_.size(); ++p) {
    grains.basset_.pack(p, basset);
    const std::vector<double>& h = grains.basset_.full_history(p);
    full_lengths.push_back(static_cast<double>(h.size()));
    full.insert(full.end(), h.begin(), h.end());
  }
  file.write_root_array(g + "basset", comm.gather_to_root(basset),
                        grains.basset_.doubles_per_particle());
  if (grains.basset_.method() == BassetMethod::Full) {
    file.write_root_array(g + "basset_full_lengths", comm.gather_to_root(full_lengths));
    file.write_root_array(g + "basset_full", comm.gather_to_root(full));
  }
  const ParticleSystem::Counters c = grains.counters();
  file.write_array(at + "/clock", {grains.time_, static_cast<double>(grains.step_)});
  file.write_array(at + "/counters",
                   {static_cast<double>(c.bed_impacts), static_cast<double>(c.particle_collisions),
                    static_cast<double>(c.rest_events), static_cast<double>(c.double_collisions),
                    static_cast<double>(c.sub_step_hops)});
  file.write_array(at + "/audit", {static_cast<double>(grains.audit_.checks),
                                   grains.audit_.max_depth, grains.audit_.max_overlap,
                                   grains.audit_.max_speed, grains.audit_.max_collision_gain,
                                   static_cast<double>(grains.audit_.collision_checks),
                                   grains.audit_.worst_overlap_time});
  std::vector<double> jumps;
  for (const Jump& j : grains.gather_jumps()) {
    const double row[7] = {
        static_cast<double>(j.id),   j.start_time, j.height, j.length, j.mean_u, j.duration,
        static_cast<double>(j.index)};
    jumps.insert(jumps.end(), row, row + 7);
  }
  file.write_root_array(at + "/jumps", jumps, 7);
}

std::vector<std::size_t> GrainCheckpoint::rows_to_read(const ParticleSystem& grains, H5File& file,
                                                       const std::string& g, std::size_t total) {
  const std::vector<double> per_rank = file.read_array(g + "per_rank");
  // The counts per rank must add up to the grains the columns hold.
  double counted = 0.0;
  for (const double n : per_rank)
    counted += whole(g + "per_rank", n);
  if (counted != static_cast<double>(total))
    throw InputError("checkpoint: '" + g + "per_rank' counts " + short_number(counted) +
                     " grains, its columns hold " + std::to_string(total) + " (a corrupt file)");
  // The rows this rank takes back: its own in their order, or those in its slab.
  std::vector<std::size_t> rows;
  if (per_rank.size() == static_cast<std::size_t>(grains.nranks_)) {
    std::size_t first = 0;
    for (int r = 0; r < grains.rank_; ++r)
      first += static_cast<std::size_t>(per_rank[static_cast<std::size_t>(r)]);
    rows.resize(static_cast<std::size_t>(per_rank[static_cast<std::size_t>(grains.rank_)]));
    std::iota(rows.begin(), rows.end(), first);
  } else {
    const std::vector<double> z = read_sized(file, g + "z", total);
    for (std::size_t q = 0; q < total; ++q)
      if (grains.exchange_.owns(z[q])) rows.push_back(q);
  }
  return rows;
}

void GrainCheckpoint::read(ParticleSystem& grains, H5File& file, const std::string& at) {
  const std::string g = at + "/grains/";
  // The ids' column says how many grains the file holds (its size is checked
  // against the file's).
  const std::size_t total = file.read_array(g + "id").size();
  const std::vector<std::size_t> rows = rows_to_read(grains, file, g, total);
  grains.store_.resize(rows.size());
  grains.basset_.resize(rows.size());
  visit_columns(
      grains.store_,
      [&](const char* name, std::vector<double>& c) {
        const std::vector<double> all = read_sized(file, g + name, total);
        for (std::size_t p = 0; p < rows.size(); ++p)
          c[p] = all[rows[p]];
      },
      [&](const char* name, auto& c) {
        const std::vector<double> all = read_sized(file, g + name, total);
        using Int = typename std::decay_t<decltype(c)>::value_type;
        for (std::size_t p = 0; p < rows.size(); ++p)
          c[p] = static_cast<Int>(whole(g + name, all[rows[p]]));
      });
  refuse_grains_outside(grains, g);
  read_basset(grains, file, g, rows, total);
  read_clock_and_tallies(grains, file, at);
}

void GrainCheckpoint::refuse_grains_outside(const ParticleSystem& grains, const std::string& g) {
  // A centre half a diameter below the crests is inside the bed's spheres.
  constexpr double kLowest = -0.5;
  long long outside = 0;
  double worst = 0.0;
  const std::vector<double>& y = grains.store_.y;
  for (double height : y)
    if (height < kLowest || height > grains.setup_.top)
      if (outside++ == 0) worst = height;
  const Comm comm(grains.comm_);
  if (comm.sum(outside) == 0) return;
  const double top = grains.setup_.top;
  throw InputError("checkpoint: '" + g + "y' puts " + std::to_string(comm.sum(outside)) +
                   " grain(s) outside the flow (one at " + short_number(worst) +
                   " d above the crests; a grain centre lies between " + short_number(kLowest) +
                   " d and " +
                   (top < 1e299 ? short_number(top) + " d, the channel's top"
                                : std::string("any height above")) +
                   "): a corrupt or foreign file");
}

void GrainCheckpoint::read_basset(ParticleSystem& grains, H5File& file, const std::string& g,
                                  const std::vector<std::size_t>& rows, std::size_t total) {
  const std::size_t stride = grains.basset_.doubles_per_particle();
  const std::vector<double> basset = read_sized(file, g + "basset", total * stride);
  for (std::size_t p = 0; p < rows.size(); ++p)
    grains.basset_.unpack(p, basset.data() + rows[p] * stride);
  if (grains.basset_.method() != BassetMethod::Full) return;
  const std::vector<double> lengths = read_sized(file, g + "basset_full_lengths", total);
  const std::vector<double> full = file.read_array(g + "basset_full");
  std::vector<std::size_t> start(total + 1, 0);
  for (std::size_t q = 0; q < total; ++q) {
    const double length = whole(g + "basset_full_lengths", lengths[q]);
    if (length > static_cast<double>(full.size() - start[q]))
      throw InputError("checkpoint: '" + g + "basset_full' is shorter than its lengths");
    start[q + 1] = start[q] + static_cast<std::size_t>(length);
  }
  if (start[total] != full.size())
    throw InputError("checkpoint: '" + g + "basset_full' does not match its lengths");
  for (std::size_t p = 0; p < rows.size(); ++p)
    grains.basset_.set_full_history(
        p, std::vector<double>(full.begin() + static_cast<std::ptrdiff_t>(start[rows[p]]),
                               full.begin() + static_cast<std::ptrdiff_t>(start[rows[p] + 1])));
}

void GrainCheckpoint::read_clock_and_tallies(ParticleSystem& grains, H5File& file,
                                             const std::string& at) {
  const std::vector<double> clock = read_sized(file, at + "/clock", 2);
  const std::vector<double> counts = read_sized(file, at + "/counters", 5);
  const std::vector<double> audit = read_sized(file, at + "/audit", 7);
  const std::vector<double> jumps = file.read_array(at + "/jumps");
  if (jumps.size() % 7 != 0) throw InputError("checkpoint: '" + at + "/jumps' is not 7 columns");
  grains.time_ = clock[0];
  grains.step_ = static_cast<long long>(whole(at + "/clock", clock[1]));
  // The counters are summed over ranks when read: the root holds them all.
  const bool root = grains.rank_ == 0;
  auto count = [&](int n) { return root ? static_cast<long long>(whole(at, counts[n])) : 0; };
  grains.counters_ = {count(0), count(1), count(2), count(3), count(4)};
  grains.audit_ = {static_cast<long long>(whole(at + "/audit", audit[0])),
                   audit[1],
                   audit[2],
                   audit[3],
                   audit[4],
                   static_cast<long long>(whole(at + "/audit", audit[5])),
                   audit[6]};
  grains.jumps_.clear();
  if (root)
    for (std::size_t q = 0; q < jumps.size(); q += 7)
      grains.jumps_.push_back({static_cast<std::uint64_t>(whole(at + "/jumps", jumps[q])),
                               jumps[q + 1], jumps[q + 2], jumps[q + 3], jumps[q + 4], jumps[q + 5],
                               static_cast<std::int64_t>(whole(at + "/jumps", jumps[q + 6]))});
}

void ParticleRecorder::write_state(H5File& file, const std::string& at) {
  const Comm comm(comm_);
  double trace_bytes = 0.0; // the root's: 0 before the first row
  if (comm.is_root() && trace_.is_open()) {
    trace_.flush();
    trace_bytes = static_cast<double>(trace_.tellp());
  }
  file.write_array(at + "/counters", {static_cast<double>(fluid_samples_),
                                      static_cast<double>(samples_seen_), trace_bytes});
  file.write_array(at + "/fluid_u_sum", fluid_u_sum_);
  file.write_root_array(at + "/dispersion",
                        comm.is_root() ? dispersion_.raw() : std::vector<double>{});
  file.write_root_array(at + "/layer", comm.is_root() ? layer_.raw() : std::vector<double>{});
}

void ParticleRecorder::read_state(H5File& file, const std::string& at) {
  const Comm comm(comm_);
  const std::vector<double> counts = read_sized(file, at + "/counters", 3);
  fluid_u_sum_ = read_sized(file, at + "/fluid_u_sum", kProfileHeights);
  fluid_samples_ = static_cast<long long>(whole(at + "/counters", counts[0]));
  samples_seen_ = static_cast<long long>(whole(at + "/counters", counts[1]));
  const auto trace_bytes = static_cast<std::uintmax_t>(whole(at + "/counters", counts[2]));
  const std::vector<double> dispersion = file.read_array(at + "/dispersion");
  const std::vector<double> layer = file.read_array(at + "/layer");
  std::string why;
  if (comm.is_root()) {
    try {
      dispersion_.set_raw(dispersion);
      layer_.set_raw(layer);
    } catch (const InputError& e) {
      why = "checkpoint: " + std::string(e.what());
    }
    if (trace_.is_open()) trace_.close();
    std::error_code ec;
    const auto have = std::filesystem::file_size(trace_path_, ec);
    if (why.empty() && trace_bytes > 0 && (ec || have < trace_bytes))
      why = trace_path_ + ": a continued run appends to the " + std::to_string(trace_bytes) +
            " bytes it had at the checkpoint, and it " +
            (ec ? std::string("is missing") : "has " + std::to_string(have)) +
            ": continue in the run's own output folder";
  }
  refuse_on_all(comm, why);
  resume_trace_bytes_ = trace_bytes;
}

void ParticleRecorder::resume_output() {
  if (!Comm(comm_).is_root() || resume_trace_bytes_ == 0) return;
  std::filesystem::resize_file(trace_path_, resume_trace_bytes_);
  trace_.open(trace_path_, std::ios::app);
  trace_.precision(9);
  resume_trace_bytes_ = 0;
}

} // namespace salto
