// Generalised pattern search with alternating coordinate / Householder-rotated poll bases,
// opportunistic polling, a speculative step along each successful move and step halving.
#include "solvers/transfer/pattern_search.hpp"

#include <algorithm>
#include <cmath>

namespace robotour {

namespace {

// The first primes, one Halton base per coordinate.
constexpr int kHaltonBases[kMaxSearchDimension] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43};

double radical_inverse(int index, int base) {
  double result = 0.0, digit_weight = 1.0 / base;
  for (int i = index; i > 0; i /= base, digit_weight /= base) result += (i % base) * digit_weight;
  return result;
}

}  // namespace

PatternSearch::PatternSearch(SearchObjective& objective, const PatternSearchSettings& settings)
    : objective_(objective), settings_(settings) {}

bool PatternSearch::start(const SearchPoint& y0) {
  point_ = y0.cwiseMax(-1.0).cwiseMin(1.0);
  halton_ = SearchPoint::Zero(dimension());
  step_ = settings_.initial_step;
  has_last_direction_ = false;
  iterations_ = 0;
  failed_polls_ = 0;
  evaluations_ = 1;
  value_ = objective_.value(point_, kInf);
  if (std::isnan(value_)) value_ = kInf;
  return feasible();
}

bool PatternSearch::try_point(const SearchPoint& y) {
  for (double v : y)
    if (!(std::abs(v) <= 1.0)) return false;  // outside the box: not evaluated
  ++evaluations_;
  const double f = objective_.value(y, value_);
  if (!(f < value_)) return false;  // NaN counts as no improvement
  point_ = y;
  value_ = f;
  return true;
}

// Column `column` of the Householder reflection I − 2 v vᵀ of the current Halton unit vector v:
// an orthonormal basis, a different one for every rotated poll.
void PatternSearch::rotated_direction(int column, SearchPoint& d) const {
  d.resize(dimension());
  for (int i = 0; i < dimension(); ++i) d[i] = (i == column ? 1.0 : 0.0) - 2.0 * halton_[i] * halton_[column];
}

void PatternSearch::extend(const SearchPoint& move) {
  SearchPoint m = move;
  while (evaluations_ < budget_end_) {
    SearchPoint y(dimension());
    for (int i = 0; i < dimension(); ++i) {
      m[i] *= 2.0;
      y[i] = point_[i] + m[i];
    }
    if (!try_point(y)) return;
  }
}

// One poll; true on success. A failure (every direction tried without improvement) counts towards
// halving the step; when the budget runs out mid-poll, neither happens.
bool PatternSearch::poll() {
  ++iterations_;
  const bool rotated = settings_.rotate_basis && iterations_ % 2 == 0;
  if (rotated) {
    double norm = 0.0;
    for (int i = 0; i < dimension(); ++i) {
      halton_[i] = 2.0 * radical_inverse(iterations_ / 2, kHaltonBases[i]) - 1.0;
      norm += halton_[i] * halton_[i];
    }
    norm = std::sqrt(norm);
    for (double& v : halton_) v = norm > 0.0 ? v / norm : 0.0;
  }
  const SearchPoint from = point_;
  auto attempt = [&](const SearchPoint& d) {
    const SearchPoint y = from + step_ * d;
    if (!try_point(y)) return false;
    last_direction_ = d;
    has_last_direction_ = true;
    extend(y - from);
    failed_polls_ = 0;
    step_ = std::min(step_ * settings_.expansion, settings_.max_step);
    return true;
  };
  if (has_last_direction_ && attempt(last_direction_)) return true;
  for (int column = 0; column < dimension(); ++column)
    for (double sign : {1.0, -1.0}) {
      if (evaluations_ >= budget_end_) return false;
      SearchPoint d = SearchPoint::Zero(dimension());
      if (rotated)
        rotated_direction(column, d);
      else
        d[column] = 1.0;
      for (double& v : d) v *= sign;
      if (has_last_direction_ && d == last_direction_) continue;
      if (attempt(d)) return true;
    }
  if (++failed_polls_ >= std::max(1, settings_.failed_polls_per_halving)) {
    step_ *= 0.5;
    failed_polls_ = 0;
  }
  return false;
}

void PatternSearch::run(int max_evaluations) {
  if (!feasible()) return;
  budget_end_ = evaluations_ + std::max(0, max_evaluations);
  while (!converged() && evaluations_ < budget_end_) poll();
}

}  // namespace robotour
