// The GA over MPI ranks: rank 0 sends the problem, settings and seeds with the order; every rank
// then runs the same solve_tour with its block of islands (MpiIslandExchange).
#include <tbb/global_control.h>

#include <optional>

#include "engine/mpi/mpi_island_exchange.hpp"
#include "engine/mpi/protocol.hpp"
#include "engine/mpi/stages.hpp"
#include "engine/pipeline/cluster.hpp"
#include "engine/pipeline/signals.hpp"

namespace robotour {

GaResult solve_tour_on_cluster(const TourProblem& problem, const GaSettings& settings, const std::vector<Tour>& seeds,
                               int threads) {
  // A sparse problem's costs include a function that cannot travel: its islands stay on rank 0
  // (the result is the same for any spread of the islands).
  if (cluster_size() == 1 || problem.sparse) return solve_tour(problem, settings, seeds);
  problem.validate();  // a bad problem is reported here, before any other rank is involved
  mpi::StageGuard guard;
  wire::Writer order;
  order.pod(mpi::Command::tour);
  order.pod<std::int32_t>(threads);
  order.pod<bool>(settings.stop != nullptr);
  wire::put(order, problem);
  wire::put(order, settings);
  wire::put(order, seeds);
  mpi::broadcast_order(order.bytes());
  mpi::MpiIslandExchange exchange;
  GaSettings spread = settings;
  spread.exchange = &exchange;
  return solve_tour(problem, spread, seeds);
}

namespace mpi {

void serve_tour(wire::Reader& order) {
  const int threads = order.pod<std::int32_t>();
  const bool stoppable = order.pod<bool>();
  const TourProblem problem = wire::get_tour_problem(order);
  GaSettings settings = wire::get_ga_settings(order);
  const std::vector<Tour> seeds = wire::get_tours(order);
  std::optional<tbb::global_control> pool;
  if (threads > 0) pool.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  MpiIslandExchange exchange;
  settings.exchange = &exchange;
  // This rank's vote when rank 0 can be stopped too; the exchange ORs all ranks' votes.
  if (stoppable) settings.stop = &interrupt_flag();
  static_cast<void>(solve_tour(problem, settings, seeds));
}

}  // namespace mpi

}  // namespace robotour
