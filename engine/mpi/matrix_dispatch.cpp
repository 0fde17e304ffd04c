// The transfer matrix over MPI ranks. Rank 0 hands out batches of pending pairs as workers ask
// (each worker keeps kPrefetch batches in hand), solves small chunks itself between looking at
// its messages, and passes every finished batch to the single writer as it arrives.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <deque>
#include <optional>

#include "engine/mpi/mpi_comm.hpp"
#include "engine/mpi/protocol.hpp"
#include "engine/mpi/stages.hpp"
#include "engine/pipeline/cluster.hpp"
#include "engine/pipeline/pair_batch.hpp"
#include "engine/pipeline/signals.hpp"
#include "io/cache_key.hpp"
#include "robotour/version.hpp"

namespace robotour {

namespace {

// Rank 0 solves this many pairs per thread between two looks at its messages: long enough to
// keep its threads busy, short next to a worker's batch so no worker runs dry.
constexpr std::size_t kLocalChunkPerThread = 4;
// Near the end batches shrink (guided self-scheduling) so that no rank is left idle while another
// still holds up to kPrefetch full batches: a batch is at most the remaining work over this many
// batches per rank, and at least kMinBatch pairs (each received batch costs rank 0 one fsync).
constexpr std::size_t kTailBatchesPerRank = mpi::kPrefetch + 1;
constexpr std::size_t kMinBatch = 4;

struct Span {
  std::uint64_t first = 0, last = 0;
};

wire::Bytes batch_message(const std::vector<PairQuery>& queries, Span s) {
  wire::Writer w;
  w.pod(s);
  for (std::uint64_t i = s.first; i < s.last; ++i) {
    w.vector(queries[i].qa);
    w.vector(queries[i].qb);
  }
  return w.take();
}

wire::Bytes results_message(Span s, const std::vector<std::uint8_t>& done, const std::vector<TransferResult>& results) {
  wire::Writer w;
  w.pod(s);
  for (std::size_t i = 0; i < done.size(); ++i) {
    w.pod(done[i]);
    if (done[i]) wire::put(w, results[i]);
  }
  return w.take();
}

// What rank 0 knows of one worker.
struct WorkerState {
  int requests = 0;         // initial work requests received (kPrefetch when it is fully started)
  std::deque<Span> held;    // batches sent and not yet returned, oldest first
};

}  // namespace

bool solve_pairs_on_cluster(const RobotModel& model, const CellModel& cell,
                            const TransferSettings& settings, const std::vector<PairQuery>& queries,
                            const PairSolveOptions& options, const PairSink& sink) {
  if (queries.empty()) return true;
  mpi::StageGuard guard;
  const int ranks = cluster_size();
  {
    wire::Writer order;
    order.pod(mpi::Command::matrix);
    order.str(kVersion);
    order.str(kTransferSolverVersion);
    order.pod<std::int32_t>(options.threads);
    wire::put(order, model);
    wire::put(order, cell);
    wire::put(order, settings);
    order.str(make_cell_cache_context(model.name, model.fingerprint(), cell, settings).canonical);
    mpi::broadcast_order(order.bytes());
  }

  const std::size_t n = queries.size();
  std::size_t next = 0, delivered = 0;
  std::vector<WorkerState> workers(static_cast<std::size_t>(ranks));
  mpi::PendingSends sends;
  std::size_t messages = 0, bytes = 0;  // both directions, for the log line
  std::size_t remote = 0;               // pairs solved by other ranks
  bool interrupted = false;

  const auto reply = [&](int w) {
    Span s{next, next};
    if (!interrupted && next < n) {
      const std::size_t guided = (n - next) / (kTailBatchesPerRank * static_cast<std::size_t>(ranks));
      s.last = std::min(n, next + std::clamp(guided, kMinBatch, std::max(kMinBatch, options.batch_size)));
      next = s.last;
      workers[static_cast<std::size_t>(w)].held.push_back(s);
    }
    wire::Bytes m = batch_message(queries, s);
    ++messages;
    bytes += m.size();
    sends.start(std::move(m), w, mpi::kTagBatch);
  };
  const auto take_results = [&](int w, const wire::Bytes& m) {
    wire::Reader r(m);
    const Span s = r.pod<Span>();
    auto& held = workers[static_cast<std::size_t>(w)].held;
    if (held.empty() || held.front().first != s.first || held.front().last != s.last)
      throw wire::WireError(fmt::format("rank {} returned pairs [{}, {}) it was not given", w, s.first, s.last));
    held.pop_front();
    std::vector<std::size_t> indices;
    std::vector<TransferResult> results;
    for (std::uint64_t i = s.first; i < s.last; ++i)
      if (r.pod<std::uint8_t>()) {
        indices.push_back(static_cast<std::size_t>(i));
        results.push_back(wire::get_transfer_result(r));
      }
    if (!indices.empty()) sink(indices, results);
    delivered += indices.size();
    remote += indices.size();
    if (options.progress) options.progress->advance(indices.size());
  };

  // Rank 0's own share, written in batches of batch_size like everybody's.
  PairBatchSolver local(model, cell, settings);
  std::vector<std::size_t> local_indices;
  std::vector<TransferResult> local_results, chunk_results;
  std::vector<std::uint8_t> chunk_done;
  const auto flush_local = [&] {
    if (local_indices.empty()) return;
    sink(local_indices, local_results);
    delivered += local_indices.size();
    local_indices.clear();
    local_results.clear();
  };
  const std::size_t chunk =
      kLocalChunkPerThread * std::max<std::size_t>(1, tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));

  mpi::Backoff backoff;
  while (true) {
    bool busy = false;
    while (const auto a = mpi::probe_now(MPI_ANY_SOURCE, MPI_ANY_TAG)) {
      const wire::Bytes m = mpi::receive(*a);
      ++messages;
      bytes += m.size();
      busy = true;
      if (a->tag == mpi::kTagWorkRequest) {
        ++workers[static_cast<std::size_t>(a->source)].requests;
        reply(a->source);
      } else if (a->tag == mpi::kTagResults) {
        take_results(a->source, m);
        reply(a->source);
      } else if (a->tag == mpi::kTagWorkerError) {
        wire::Reader r(m);
        throw std::runtime_error(fmt::format("rank {}: {}", a->source, r.str()));
      } else {
        throw wire::WireError(fmt::format("unexpected message (tag {}) from rank {} during the matrix", a->tag, a->source));
      }
    }
    sends.progress();
    if (!interrupted && interrupt_requested()) {
      interrupted = true;
      flush_local();
      std::size_t in_flight = 0;
      for (const WorkerState& w : workers) in_flight += w.held.size();
      // Under mpirun a signal here usually means the whole job is being stopped (Ctrl-C, SIGTERM
      // or a dead rank: mpirun then kills every rank a second later), so say now what is kept.
      spdlog::warn("interrupted: {} of {} subproblems solved and stored (rerun the same command to resume); no new "
                   "batches, waiting for the {} that other ranks hold", delivered, n, in_flight);
    }
    if (!interrupted && next < n) {
      const std::size_t first = next, last = std::min(n, next + chunk);
      next = last;
      local.solve(queries, first, last, chunk_results, chunk_done, options.progress);
      for (std::size_t i = first; i < last; ++i)
        if (chunk_done[i - first]) {
          local_indices.push_back(i);
          local_results.push_back(std::move(chunk_results[i - first]));
        }
      if (local_indices.size() >= options.batch_size) flush_local();
      busy = true;
    } else {
      flush_local();
      bool finished = true;
      for (int w = 1; w < ranks; ++w)
        finished = finished && workers[static_cast<std::size_t>(w)].requests == mpi::kPrefetch &&
                   workers[static_cast<std::size_t>(w)].held.empty();
      if (finished) break;
    }
    if (busy) backoff.reset();
    else backoff.pause();
  }
  sends.finish();
  spdlog::info("transfer matrix over {} ranks: {} subproblems, {} solved by other ranks; {} messages, {} bytes ({:.4f} "
               "messages and {:.1f} bytes per subproblem sent out)",
               ranks, delivered, remote, messages, bytes, remote ? double(messages) / remote : 0.0,
               remote ? double(bytes) / remote : 0.0);
  return !interrupted && delivered == n;
}

namespace mpi {

namespace {

void send_error(const std::string& text) {
  wire::Writer w;
  w.str(text);
  send(w.bytes(), 0, kTagWorkerError);
}

}  // namespace

void serve_matrix(wire::Reader& order) {
  const std::string version = order.str(), solver_version = order.str();
  const int threads = order.pod<std::int32_t>();
  const RobotModel model = wire::get_robot_model(order);
  const CellModel cell = wire::get_cell(order, model);
  const TransferSettings settings = wire::get_transfer_settings(order);
  const std::string context = order.str();
  if (version != kVersion || solver_version != kTransferSolverVersion) {
    // Rank 0 waits for this worker's requests: the error reaches it in their place.
    send_error(fmt::format("runs robotour {} ({}), rank 0 runs {} ({}); every rank needs the same build", kVersion,
                           kTransferSolverVersion, version, solver_version));
    return;
  }
  if (make_cell_cache_context(model.name, model.fingerprint(), cell, settings).canonical != context) {
    send_error("the robot, obstacles or transfer settings arrived altered (engine/mpi/wire.cpp misses a field)");
    return;
  }
  std::optional<tbb::global_control> pool;
  if (threads > 0) pool.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

  PairBatchSolver solver(model, cell, settings);
  for (int k = 0; k < kPrefetch; ++k) send({}, 0, kTagWorkRequest);
  int outstanding = kPrefetch;  // requests rank 0 has still to answer
  struct Batch {
    Span span;
    std::vector<PairQuery> queries;
  };
  std::deque<Batch> held;
  std::vector<TransferResult> results;
  std::vector<std::uint8_t> done;
  while (true) {
    while (outstanding > 0) {
      const std::optional<Arrived> a = held.empty() ? std::optional<Arrived>(probe_wait(0, kTagBatch)) : probe_now(0, kTagBatch);
      if (!a) break;
      const Bytes m = receive(*a);
      --outstanding;
      wire::Reader r(m);
      Batch b{r.pod<Span>(), {}};
      for (std::uint64_t i = b.span.first; i < b.span.last; ++i) {
        PairQuery q;
        q.qa = r.vector<JointVec>();
        q.qb = r.vector<JointVec>();
        b.queries.push_back(q);
      }
      if (!b.queries.empty()) held.push_back(std::move(b));
    }
    if (held.empty()) {
      if (outstanding == 0) return;
      continue;
    }
    const Batch b = std::move(held.front());
    held.pop_front();
    solver.solve(b.queries, 0, b.queries.size(), results, done, nullptr);
    send(results_message(b.span, done, results), 0, kTagResults);
    ++outstanding;
  }
}

}  // namespace mpi

}  // namespace robotour
