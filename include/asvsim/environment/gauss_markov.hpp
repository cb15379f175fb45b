#pragma once
/// \file
/// Bounded first-order Gauss-Markov process (thesis 1.3.2, after Fossen):
///
///   dV/dt + mu V = w(t),   w zero-mean Gaussian white noise,
///
/// integrated with Euler steps of length h and the thesis's limiter: a step that
/// would leave [min, max] is reflected (V(k+1) = V(k) - h dV/dt). mu = 0 is a
/// random walk. A circular variable (a direction) wraps instead of reflecting.

#include "asvsim/core/random.hpp"

namespace asvsim {

struct GaussMarkovParams {
  double min = 0.0;        ///< lower bound (ignored when circular)
  double max = 1.0;        ///< upper bound; for a circular variable, the period
  double mu = 0.0;         ///< mean-reversion rate [1/s] (0: random walk)
  double sigma = 0.1;      ///< white-noise intensity [unit/sqrt(s)]
  bool circular = false;   ///< true: wraps modulo max (directions, max = 2 pi)
};

/// Advances value v by one Euler step of h seconds, drawing from rng.
double stepGaussMarkov(const GaussMarkovParams& p, double v, double h_s, Rng& rng);

}  // namespace asvsim
