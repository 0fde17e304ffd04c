#include "engine/pipeline/matrix_plan.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "engine/pipeline/candidate_set.hpp"
#include "io/input_error.hpp"
#include "io/job_file.hpp"

namespace robotour {

namespace {

// Doubles per node pair the sequencer holds on an n² matrix: the time, angle and distance
// matrices, their TourProblem copies and the GA's working matrix (the doubled embedding of an
// asymmetric one is 4 per pair).
constexpr std::size_t kSequencerDoublesPerPair = 8;
// Bytes per held pair of a sparse matrix: the result, its flags and column, the GA's edge (both
// ways) and the neighbour lists, rounded up.
constexpr std::size_t kSparseBytesPerPair = sizeof(TransferResult) + 64;
// Per configuration in sparse mode: GA populations (islands × population tours of ints), k-d
// trees, candidate pool and its estimates, rounded up.
constexpr std::size_t kSparseBytesPerConfig = 8 * 1024;

double gib(std::size_t bytes) { return static_cast<double>(bytes) / static_cast<double>(std::size_t{1} << 30); }

}  // namespace

MatrixPlan plan_matrix(const JobPlan& plan, const std::vector<Configuration>& configs, const TourOptions& /*tour*/) {
  MatrixPlan m;
  const std::size_t k = configs.size();
  const int points = static_cast<int>(plan.points.size());
  const MatrixMode mode = resolve_matrix_mode(plan.matrix_mode, points);
  m.sparse = mode == MatrixMode::sparse;
  m.reason = plan.matrix_mode == MatrixMode::automatic
                 ? fmt::format("sequence.matrix: auto, {} points {} {}", points, m.sparse ? ">" : "<=", kSparseAutoPoints)
                 : fmt::format("sequence.matrix: {}", to_string(plan.matrix_mode));
  std::size_t dense_pairs = k * k, most_per_point = 1;
  {
    std::vector<std::size_t> per_point(plan.points.size() + 1, 0);  // + the home start
    for (const Configuration& c : configs) ++per_point[static_cast<std::size_t>(c.point)];
    for (std::size_t n : per_point) dense_pairs -= n * n, most_per_point = std::max(most_per_point, n);
  }
  const std::size_t node_matrix_bytes = k * k * sizeof(double) * kSequencerDoublesPerPair;
  if (!m.sparse) {
    m.directed_pairs = dense_pairs;
    m.bytes = k * k * (sizeof(TransferResult) + 2) + node_matrix_bytes;
  } else {
    // Every sparse job is sequenced on the sparse graph (engine/pipeline/sparse_sequencing.hpp), friction
    // (asymmetric times) included.
    m.directed_pairs = std::min(dense_pairs, candidate_pairs_bound(k, plan.candidates));
    m.estimates = k * static_cast<std::size_t>(kPreselectPerCandidate * plan.candidates + kTaskNeighbours * static_cast<int>(most_per_point));
    m.bytes = m.directed_pairs * kSparseBytesPerPair + k * kSparseBytesPerConfig;
  }
  if (m.bytes > kMemoryGuardBytes) {
    const std::string way_out = !m.sparse ? "use sequence.matrix: sparse (K candidate successors per configuration, O(n·K) memory)"
                                          : "lower sequence.candidates or split the task";
    throw InputError(plan.job_file, "sequence.matrix",
                     fmt::format("{} configurations in {} mode need about {:.1f} GiB for the transfer matrix and the "
                                 "sequencer, above the memory guard of {:.0f} GiB; {}",
                                 k, m.sparse ? "sparse" : "dense", gib(m.bytes), gib(kMemoryGuardBytes), way_out));
  }
  return m;
}

std::string describe(const MatrixPlan& m, const JobPlan& plan) {
  if (!m.sparse)
    return fmt::format("transfer matrix: dense ({}): {} directed transfers to solve, about {:.2f} GiB", m.reason,
                       m.directed_pairs, gib(m.bytes));
  return fmt::format("transfer matrix: sparse ({}), K = {} candidate successors per configuration: at most {} directed "
                     "transfers to solve (plus the few a tour needs outside them), about {} straight-line estimates; "
                     "sequenced on the sparse graph; about {:.2f} GiB",
                     m.reason, plan.candidates, m.directed_pairs, m.estimates, gib(m.bytes));
}

}  // namespace robotour
