#include "asvsim/environment/gauss_markov.hpp"

#include <cmath>

namespace asvsim {

double stepGaussMarkov(const GaussMarkovParams& p, double v, double h_s, Rng& rng) {
  // Euler step of dV/dt = -mu V + w, white noise of intensity sigma: the
  // discrete increment has standard deviation sigma * sqrt(h)
  const double increment = -p.mu * v * h_s + p.sigma * std::sqrt(h_s) * rng.normal();
  if (p.circular) {
    double w = std::fmod(v + increment, p.max);
    if (w < 0.0) w += p.max;
    return w >= p.max ? 0.0 : w;
  }
  double next = v + increment;
  // the thesis's limiter: a step that leaves the band is taken backwards
  if (next > p.max || next < p.min) next = v - increment;
  // a step larger than the band itself could still leave it: clamp as a last resort
  if (next > p.max) next = p.max;
  if (next < p.min) next = p.min;
  return next;
}

}  // namespace asvsim
