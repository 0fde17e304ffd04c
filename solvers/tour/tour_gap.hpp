#pragma once
// How far a tour may be from the best possible: its cost, a certified lower bound on every tour
// (tour_lower_bound.hpp) and the relative gap between them, with the field table that every
// writer iterates (summary.json, results.h5, `robotour tsp --json` and its text lines), as
// solvers/transfer/transfer_fields.hpp does for transfers. A member added to TourGap but not to
// kTourGapFields fails the static_assert below.
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include "solvers/tour/tour_lower_bound.hpp"
#include "solvers/transfer/aggregate_arity.hpp"

namespace robotour {

struct TourGap {
  double tour_cost = std::numeric_limits<double>::quiet_NaN();
  double lower_bound = -std::numeric_limits<double>::infinity();
  // (tour_cost − lower_bound) / lower_bound: the tour is at most this fraction above the optimum.
  // NaN (null in JSON) when the bound is not positive and finite.
  double gap = std::numeric_limits<double>::quiet_NaN();
  std::string bound_method = "none";
  int bound_iterations = 0;
  // A lower bound on the tours that use only the pairs the sparse matrix holds (exact times), and
  // the tour's gap to it: how well the GA did on its own graph, not a bound on every tour. A
  // dense matrix holds every pair, and then these equal lower_bound and gap.
  double candidate_bound = -std::numeric_limits<double>::infinity();
  double candidate_gap = std::numeric_limits<double>::quiet_NaN();
};

// (cost − bound) / bound, NaN unless bound > 0 is finite and cost is finite.
inline double relative_gap(double cost, double bound) {
  if (!(bound > 0.0) || !std::isfinite(bound) || !std::isfinite(cost)) return std::numeric_limits<double>::quiet_NaN();
  return (cost - bound) / bound;
}

// (The bound's wall time is not part of it: results compare equal across runs without timings.)
inline TourGap make_tour_gap(double tour_cost, const TourBound& bound, double candidate_bound) {
  return {tour_cost,         bound.value,     relative_gap(tour_cost, bound.value),
          bound.method,      bound.iterations, candidate_bound,
          relative_gap(tour_cost, candidate_bound)};
}

template <class T>
struct TourGapField {
  using type = T;
  const char* name;         // JSON key and HDF5 attribute; never rename one
  const char* unit;         // "s" for times (the min_time problem), "1" for ratios and counts, "" for names
  const char* description;
  T TourGap::*member;
};

inline constexpr auto kTourGapFields = std::make_tuple(
    TourGapField<double>{"tour_cost", "s", "cost of the min_time tour", &TourGap::tour_cost},
    TourGapField<double>{"lower_bound", "s", "certified lower bound on every tour of the min_time problem",
                         &TourGap::lower_bound},
    TourGapField<double>{"gap", "1", "(tour_cost - lower_bound) / lower_bound; null without a positive bound",
                         &TourGap::gap},
    TourGapField<std::string>{"bound_method", "", "exact, 1-tree, cluster 1-tree (+ 2n transform) or none",
                              &TourGap::bound_method},
    TourGapField<int>{"bound_iterations", "1", "subgradient iterations of the bound", &TourGap::bound_iterations},
    TourGapField<double>{"candidate_bound", "s",
                         "lower bound on the tours over the held pairs only (sparse; dense: = lower_bound)",
                         &TourGap::candidate_bound},
    TourGapField<double>{"candidate_gap", "1", "(tour_cost - candidate_bound) / candidate_bound",
                         &TourGap::candidate_gap});

template <class F>
constexpr void for_each_gap_field(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, kTourGapFields);
}

static_assert(aggregate_arity<TourGap>() == std::tuple_size_v<decltype(kTourGapFields)>,
              "a TourGap member is missing from kTourGapFields (or vice versa)");

}  // namespace robotour
