// solve_matrix and Cache: the n² fan-out of the engine's scheduler (engine/pipeline/scheduler.hpp), the
// same batches, cache and interrupt handling as `robotour matrix`.
#include <fmt/format.h>

#include <limits>

#include "api/api_internal.hpp"
#include "api/run_scope.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "engine/pipeline/scheduler.hpp"
#include "engine/pipeline/signals.hpp"
#include "engine/pipeline/tour_planner.hpp"
#include "io/input_error.hpp"

namespace robotour::api {

Cache::Cache(const std::string& path) : impl_(std::make_unique<Impl>()) {
  reporting_errors([&] {
    impl_->cache.emplace(TransferCache::open(path));
    return 0;
  });
}
Cache::~Cache() = default;
Cache::Cache(Cache&&) noexcept = default;
Cache& Cache::operator=(Cache&&) noexcept = default;
std::size_t Cache::entries() const { return impl_->cache->size(); }

MatrixResult solve_matrix(const Robot& robot, const std::vector<Eigen::VectorXd>& configurations,
                          const Obstacles& obstacles, const TransferSettings& settings, const MatrixOptions& options) {
  return reporting_errors([&] {
    const RobotModel& model = robot.impl().model;
    const int n = static_cast<int>(configurations.size());
    if (!options.clusters.empty() && options.clusters.size() != configurations.size())
      throw InputError("argument", "clusters",
                       fmt::format("expected one cluster per configuration ({}), got {}", n, options.clusters.size()));
    std::vector<Configuration> configs;
    for (int i = 0; i < n; ++i) {
      check_configuration(model, configurations[static_cast<std::size_t>(i)], "configurations");
      const int point = options.clusters.empty() ? i : options.clusters[static_cast<std::size_t>(i)];
      if (point < 0) throw InputError("argument", "clusters", fmt::format("expected ids >= 0, got {}", point));
      configs.push_back({point, "", configurations[static_cast<std::size_t>(i)]});
    }
    if (options.threads < 0) throw InputError("argument", "threads", "expected 0 (all cores) or a positive count");
    const robotour::TransferSettings engine = engine_settings(settings);
    MatrixRunOptions run;
    run.cache = options.cache && options.cache->impl().cache ? &*options.cache->impl().cache : nullptr;
    run.progress = options.progress ? ProgressMode::always : ProgressMode::never;
    run.threads = options.threads;
    MatrixOutcome outcome;
    {
      const RunScope scope(options.threads, options.handle_signals);
      outcome = solve_transfer_matrix(model, cell_for(model, obstacles), engine, configs, run);
    }
    const MatrixStats& st = outcome.stats;
    if (outcome.interrupted) {
      clear_interrupt();
      throw InterruptedError(matrix_interruption(MatrixStop::interrupted_solving, st, run.cache != nullptr, Caller::call));
    }
    MatrixResult out;
    out.time = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity());
    for (int a = 0; a < n; ++a) {
      out.time(a, a) = 0.0;
      for (int b = 0; b < n; ++b)
        if (configs[static_cast<std::size_t>(a)].point != configs[static_cast<std::size_t>(b)].point)
          out.time(a, b) = outcome.matrix.at(a, b).time;
    }
    out.solved = st.solved;
    out.from_cache = st.from_cache;
    out.failed = st.failed;
    out.seconds = outcome.seconds;
    return out;
  });
}

}  // namespace robotour::api
