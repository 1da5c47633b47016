#pragma once
// Dispersion statistics of Nikora et al. (2001, 2002): the variance of the
// streamwise and spanwise displacements, sigma^2(t) = <(X' - <X'>)^2>, against
// the lag t, pooled over particles and over time origins spaced along the
// run (so one grain gives statistics too); exponents gamma from least-squares
// fits of log sigma^2 = 2 gamma log t + c over the local (ballistic, within a
// jump) and intermediate (many jumps) ranges.
#include <cstdint>
#include <vector>

namespace salto {

class DispersionStats {
public:
  // Samples every `interval` (d/u*), a new origin every `origin_every`
  // samples, lags up to `max_lag` samples.
  DispersionStats(double interval, int origin_every, int max_lag);
  // Unwrapped positions of all particles (gathered on one rank), keyed by id.
  void sample(const std::vector<std::uint64_t>& ids, const std::vector<double>& x,
              const std::vector<double>& z);

  struct Curve {
    std::vector<double> lag, var_x, var_z;
  };
  [[nodiscard]] Curve curve() const;
  [[nodiscard]] double interval() const { return interval_; }
  // Everything sampled so far as one flat record (for checkpoints), and back;
  // set_raw throws InputError for a record of other settings.
  [[nodiscard]] std::vector<double> raw() const;
  void set_raw(const std::vector<double>& record);

  struct Fit {
    double gamma = 0.0, t_min = 0.0, t_max = 0.0;
    int points = 0;
  };
  // Fit of sigma^2 over lags in [t_min, t_max]; gamma is half the slope.
  static Fit fit(const Curve& c, bool spanwise, double t_min, double t_max);

private:
  double interval_;
  int origin_every_, max_lag_;
  long long samples_ = 0;
  struct Origin {
    long long sample;
    std::vector<std::uint64_t> ids;
    std::vector<double> x0, z0;
  };
  std::vector<Origin> origins_;
  std::vector<double> count_, sx_, sxx_, sz_, szz_; // per lag
};

} // namespace salto
