#include "engine/output/outputs.hpp"

#include <fmt/format.h>

#include <dlfcn.h>
#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <system_error>
#include <vector>

#include "engine/output/run_stats_fields.hpp"
#include "engine/output/tour_gap_json.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "engine/pipeline/signals.hpp"
#include "io/cell_h5.hpp"
#include "io/file_bytes.hpp"
#include "io/hdf5_util.hpp"
#include "io/input_error.hpp"
#include "io/transfer_columns.hpp"
#include "robotour/version.hpp"

namespace robotour {

namespace fs = std::filesystem;

namespace {

const MethodTour& method_of(const RunRecord& run, int i) {
  return i == 0 ? run.tours.min_time : (i == 1 ? run.tours.min_distance : run.tours.min_angle);
}
constexpr const char* kMethods[] = {"min_time", "min_distance", "min_angle"};

// (baseline − best) / baseline; null when the baseline tour itself is infeasible.
nlohmann::json improvement(double baseline, double best) {
  return std::isfinite(baseline) && baseline > 0 ? nlohmann::json((baseline - best) / baseline) : nlohmann::json(nullptr);
}

// summary.json's "timing" and "pairs": one key per field of their tables (run_stats_fields.hpp).
nlohmann::json timing_json(const RunRecord& run) {
  nlohmann::json out = nlohmann::json::object();
  for_each_timing_field([&](const auto& f) { out[f.name] = run_stat(run, f); });
  return out;
}
nlohmann::json pair_counts_json(const RunRecord& run) {
  nlohmann::json out = nlohmann::json::object();
  for_each_pair_count_field([&](const auto& f) { out[f.name] = run_stat(run, f); });
  return out;
}

nlohmann::json summary_body(const RunRecord& run) {
  using nlohmann::json;
  json methods = json::object();
  for (int i = 0; i < 3; ++i) {
    const MethodTour& t = method_of(run, i);
    json branches = json::array();
    for (int c : t.configs) branches.push_back(run.configs[c].branch);
    methods[kMethods[i]] = {{"order", t.order},
                            {"configs", t.configs},
                            {"branches", branches},
                            {"total_time", t.total_time},
                            {"path_length", t.path_length},
                            {"angular_travel", t.angular_travel},
                            {"transfer_times", t.transfer_times},
                            {"transfer_lengths", t.transfer_lengths}};
  }
  const double best = run.tours.min_time.total_time;
  return {{"schema", "robotour.summary/1"},
          {"version", kVersion},
          {"job", run.job},
          {"robot", run.robot},
          {"points", run.points.size()},
          {"configs", run.configs.size()},
          {"tour", run.closed ? "closed" : "open"},
          {"pairs", pair_counts_json(run)},
          {"methods", methods},
          {"improvement",
           {{"vs_min_distance", improvement(run.tours.min_distance.total_time, best)},
            {"vs_min_angle", improvement(run.tours.min_angle.total_time, best)}}},
          {"timing", timing_json(run)},
          {"matrix",
           {{"layout", run.matrix.is_sparse() ? "sparse" : "dense"},
            {"pairs_held", run.matrix.slots()},
            {"candidates", run.candidates}}},
          {"threads", run.threads},
          {"seed", run.seed},
          {"generations", run.tours.ga.generations},
          {"stop_reason", run.tours.ga.stop_reason},
          {"gap", tour_gap_json(run.tours.gap)}};
}

// A robot cell's part of the summary: what was checked and what it cost the task.
nlohmann::json collision_summary(const RunRecord& run) {
  const CollisionModel& c = *run.cell.collision;
  return {{"clearance_m", c.cell().settings.clearance},
          {"self", c.cell().settings.self},
          {"detour_samples", c.cell().settings.detour_samples},
          {"transfers_with_detour", run.stats.detours},
          {"solid_obstacles", c.cell().obstacles.size()},
          {"link_shapes", c.link_count()},
          {"pairs_checked", c.pairs().size()},
          {"configurations_dropped", run.dropped_for_collision},
          {"transfers_infeasible", run.stats.failed}};
}

// Tour refinement's part of the summary: the tours' matrix times next to the refined ones.
void add_refinement_summary(nlohmann::json& out, const RunRecord& run) {
  const RefinementSummary& r = run.refinement;
  for (int i = 0; i < 3; ++i) out["methods"][kMethods[i]]["matrix_total_time"] = r.matrix_time[i];
  const double refined = run.tours.min_time.total_time;
  out["refinement"] = {{"grid", r.grid},
                       {"matrix_tour_time", r.matrix_time[0]},
                       {"refined_tour_time", refined},
                       {"gain", r.matrix_time[0] > 0 ? (r.matrix_time[0] - refined) / r.matrix_time[0] : 0.0},
                       {"rounds", r.rounds},
                       {"converged", r.converged},
                       {"resequenced", r.resequenced},
                       {"tour_changes", r.tour_changes},
                       {"transfers", r.transfers},
                       {"faster", r.faster},
                       {"from_cache", r.from_cache},
                       {"seconds", r.seconds}};
}

nlohmann::json summary_json(const RunRecord& run) {
  nlohmann::json out = summary_body(run);
  if (run.cell.checks_collision()) out["collision"] = collision_summary(run);
  if (run.refinement.grid > 0) add_refinement_summary(out, run);
  return out;
}

void write_text(const fs::path& path, const std::string& text) { write_file_bytes(path.string(), text); }

void write_trajectory_csv(const fs::path& path, const RunRecord& run) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path.string());
  // t, segment, then q1..qn, qd1..qdn, qdd1..qddn, tau1..taun (n joints) and the tool tip x, y, z.
  const int dof = run.model.dof();
  std::string header = "t,segment";
  for (const char* name : {"q", "qd", "qdd", "tau"})
    for (int j = 1; j <= dof; ++j) header += fmt::format(",{}{}", name, j);
  header += ",x,y,z\n";
  std::fputs(header.c_str(), f);
  for (const TourSample& ts : run.trajectory) {
    const TrajectorySample& s = ts.s;
    std::fprintf(f, "%.9f,%d", s.t, ts.segment);
    for (const JointVec* v : {&s.q, &s.qd, &s.qdd, &s.tau})
      for (int j = 0; j < dof; ++j) std::fprintf(f, ",%.12g", (*v)[j]);
    for (int k = 0; k < 3; ++k) std::fprintf(f, ",%.12g", s.tip[k]);
    std::fputc('\n', f);
  }
  const bool ok = std::fflush(f) == 0 && fsync(fileno(f)) == 0;
  const int err = errno;
  if (std::fclose(f) != 0 || !ok)
    throw std::system_error(ok ? errno : err, std::generic_category(), "cannot write " + path.string());
}

void write_results_groups(h5::File& file, const RunRecord& run);

// results.h5 stores the pair counts as int32 attributes, as it always has (a matrix within the
// memory guard holds far fewer than 2^31 pairs), and the timings as float64.
void set_stat_attribute(h5::Group& g, const char* name, std::size_t count) {
  g.set_attribute(name, static_cast<int>(count));
}
void set_stat_attribute(h5::Group& g, const char* name, double seconds) { g.set_attribute(name, seconds); }

// Row after row: Cartesian points (3 wide) or joint vectors (dof wide).
template <class V>
std::vector<double> flatten(const std::vector<V>& v) {
  std::vector<double> out;
  for (const V& x : v) out.insert(out.end(), x.data(), x.data() + x.size());
  return out;
}

std::vector<double> as_vector(const JointVec& v) { return {v.data(), v.data() + v.size()}; }

// Built in memory and written with POSIX calls: a full disk is then a clean error (see
// h5::File::create_in_memory), not a crash when the process exits.
void write_results_h5(const fs::path& path, const RunRecord& run) {
  h5::File file = h5::File::create_in_memory(path.string());
  write_results_groups(file, run);
  const std::string image = file.image();
  file.close();  // every group and dataset handle is gone by now
  write_file_bytes(path.string(), image);
}

// One dataset per TransferResult field (the field table), each [k, k] (slopes [k, k, 2·dof]).
// Cells without a result (pairs within one point, an unfinished matrix) hold TransferResult{}'s
// values (time +inf) and the status "missing"; the diagonal is the degenerate transfer (time 0).
void write_dense_matrix(h5::Group& mat, const RunRecord& run) {
  const std::size_t k = run.configs.size();
  mat.set_attribute("layout", "dense");
  std::vector<TransferResult> cells(k * k);
  std::vector<std::string> status(k * k);
  std::vector<std::int8_t> cached(k * k);
  for (std::size_t i = 0; i < k * k; ++i) {
    const bool diag = i / k == i % k;
    const bool have = run.matrix.solved[i] != 0;
    if (have) cells[i] = run.matrix.results[i];
    if (diag) {
      cells[i].time = cells[i].straight_time = 0.0;
      cells[i].status = TransferStatus::degenerate;
    }
    status[i] = diag || have ? to_string(cells[i].status) : "missing";
    cached[i] = static_cast<std::int8_t>(run.matrix.from_cache[i]);
  }
  write_transfer_columns(mat, cells, ColumnOptions{{k, k}, StatusEncoding::names, std::move(status), true});
  mat.write("from_cache", cached, {k, k});
}

// The sparse layout (CSR): pair i is from[i] → to[i], rows sorted by (from, to), row a's pairs
// are i in [row_start[a], row_start[a + 1]); one dataset per field of the field table, each
// [nnz] (slopes [nnz, 2·dof]); on_demand marks the pairs a tour needed outside the candidate set.
void write_sparse_matrix(h5::Group& mat, const RunRecord& run) {
  const TransferMatrix& m = run.matrix;
  const std::size_t nnz = m.slots();
  mat.set_attribute("layout", "sparse");
  mat.set_attribute("candidates", run.candidates);
  std::vector<std::int32_t> from(nnz), to(nnz);
  std::vector<std::string> status(nnz);
  std::vector<std::int8_t> cached(nnz), on_demand(nnz);
  for (std::size_t i = 0; i < nnz; ++i) {
    const auto [a, b] = m.pair_of(i);
    from[i] = a;
    to[i] = b;
    status[i] = m.solved[i] ? to_string(m.results[i].status) : "missing";
    cached[i] = static_cast<std::int8_t>(m.from_cache[i]);
    on_demand[i] = static_cast<std::int8_t>(m.on_demand[i]);
  }
  mat.write("row_start", std::vector<std::uint64_t>(m.row_start.begin(), m.row_start.end()));
  mat.write("from", from);
  mat.write("to", to);
  write_transfer_columns(mat, m.results, ColumnOptions{{nnz}, StatusEncoding::names, std::move(status), true});
  mat.write("from_cache", cached);
  mat.write("on_demand", on_demand);
}

// The tour's transfers in order, one dataset per TransferResult field ([transfers], slopes
// [transfers, 2·dof]): what `robotour export` resamples, whatever the matrix layout. With tour
// refinement, the refined transfers and `grid` int32[transfers], each one's TOPP-RA grid.
void write_tour_transfers(h5::Group& tour_group, const RunRecord& run, const MethodTour& tour) {
  std::vector<TransferResult> results;
  std::vector<std::int32_t> grids;
  for (const TourLeg& leg : tour_legs(run, tour)) {
    results.push_back(leg.result);
    grids.push_back(leg.grid != 0 ? leg.grid : run.transfer.grid);
  }
  h5::Group g = tour_group.create_group("transfers");
  write_transfer_columns(g, results, ColumnOptions{{results.size()}, StatusEncoding::names, {}, true});
  if (run.refinement.grid > 0) g.write("grid", grids);
}

// Tour refinement (docs/tour_refinement.md): what it did, as attributes.
void write_refinement_group(h5::File& file, const RunRecord& run) {
  const RefinementSummary& r = run.refinement;
  h5::Group g = file.create_group("refinement");
  g.set_attribute("grid", r.grid);
  g.set_attribute("matrix_tour_time", r.matrix_time[0]);
  g.set_attribute("refined_tour_time", run.tours.min_time.total_time);
  g.set_attribute("rounds", r.rounds);
  g.set_attribute("converged", r.converged ? 1 : 0);
  g.set_attribute("resequenced", r.resequenced ? 1 : 0);
  g.set_attribute("transfers", static_cast<int>(r.transfers));
  g.set_attribute("faster", static_cast<int>(r.faster));
  g.set_attribute("seconds", r.seconds);
}

// A baseline's motion (t, segment, q, tip); no group for a tour that was not sampled.
void write_motion(h5::Group& tour_group, const TourMotion& m, std::size_t dof) {
  if (m.t.empty()) return;
  h5::Group g = tour_group.create_group("trajectory");
  g.write("t", m.t);
  g.write("segment", m.segment);
  g.write("q", m.q, {m.t.size(), dof});
  g.write("tip", m.tip, {m.t.size(), 3});
}

void write_results_groups(h5::File& file, const RunRecord& run) {
  file.set_attribute("schema", kResultsSchema);
  file.set_attribute("version", kVersion);
  file.set_attribute("job", run.job);
  file.set_attribute("robot", run.robot);
  file.set_attribute("seed", static_cast<std::uint64_t>(run.seed));
  file.set_attribute("threads", run.threads);
  file.set_attribute("stop_reason", run.tours.ga.stop_reason);
  file.set_attribute("tour_kind", run.closed ? "closed" : "open");
  const std::size_t n = run.points.size(), k = run.configs.size();
  file.write("points", flatten(run.points), {n, 3});

  h5::Group cfg = file.create_group("configurations");
  const std::size_t dof = static_cast<std::size_t>(run.model.dof());
  std::vector<JointVec> qs;
  std::vector<std::int32_t> point_of;
  std::vector<std::string> branch;
  for (const Configuration& c : run.configs) {
    qs.push_back(c.q);
    point_of.push_back(c.point);
    branch.push_back(c.branch);
  }
  cfg.write("q", flatten(qs), {k, dof});
  cfg.write("point", point_of);
  cfg.write("branch", branch);

  h5::Group mat = file.create_group("matrix");
  if (run.matrix.is_sparse()) write_sparse_matrix(mat, run);
  else write_dense_matrix(mat, run);

  h5::Group tours = file.create_group("tours");
  for (int i = 0; i < 3; ++i) {
    const MethodTour& t = method_of(run, i);
    h5::Group g = tours.create_group(kMethods[i]);
    g.set_attribute("total_time", t.total_time);
    g.set_attribute("path_length", t.path_length);
    g.set_attribute("angular_travel", t.angular_travel);
    if (run.refinement.grid > 0) g.set_attribute("matrix_total_time", run.refinement.matrix_time[i]);
    g.write("order", std::vector<std::int32_t>(t.order.begin(), t.order.end()));
    g.write("configs", std::vector<std::int32_t>(t.configs.begin(), t.configs.end()));
    g.write("transfer_times", t.transfer_times);
    g.write("transfer_lengths", t.transfer_lengths);
    write_tour_transfers(g, run, t);
    if (i > 0) write_motion(g, i == 1 ? run.min_distance_motion : run.min_angle_motion, dof);
  }

  h5::Group traj = file.create_group("trajectory");
  traj.set_attribute("rate", run.trajectory_rate);
  traj.set_attribute("grid", run.transfer.grid);  // the verification `robotour export` resamples with
  traj.set_attribute("check_factor", run.transfer.check_factor);
  const std::size_t s = run.trajectory.size();
  std::vector<double> t(s);
  std::vector<std::int32_t> seg(s);
  std::vector<JointVec> q(s), qd(s), qdd(s), tau(s);
  std::vector<Vec3> tip(s);
  for (std::size_t i = 0; i < s; ++i) {
    const TourSample& ts = run.trajectory[i];
    t[i] = ts.s.t;
    seg[i] = ts.segment;
    q[i] = ts.s.q;
    qd[i] = ts.s.qd;
    qdd[i] = ts.s.qdd;
    tau[i] = ts.s.tau;
    tip[i] = ts.s.tip;
  }
  traj.write("t", t);
  traj.write("segment", seg);
  traj.write("q", flatten(q), {s, dof});
  traj.write("qd", flatten(qd), {s, dof});
  traj.write("qdd", flatten(qdd), {s, dof});
  traj.write("tau", flatten(tau), {s, dof});
  traj.write("tip", flatten(tip), {s, 3});

  if (run.refinement.grid > 0) write_refinement_group(file, run);

  h5::Group robot = file.create_group("robot");
  robot.set_attribute("name", run.robot);
  robot.set_attribute("dof", run.model.dof());
  robot.set_attribute("torque_limits", as_vector(run.model.torque_limits));
  robot.set_attribute("velocity_limits", as_vector(run.model.velocity_limits));
  robot.set_attribute("lower", as_vector(run.model.lower));
  robot.set_attribute("upper", as_vector(run.model.upper));

  h5::Group obs = file.create_group("obstacles");
  std::vector<double> planes;
  for (const PlaneObstacle& p : run.cell.planes) {
    planes.insert(planes.end(), p.point.data(), p.point.data() + 3);
    planes.insert(planes.end(), p.normal.data(), p.normal.data() + 3);
    planes.push_back(p.clearance);
  }
  obs.write("planes", planes, {run.cell.planes.size(), 7});
  write_cell_group(file, run.model, run.cell.description());

  h5::Group ga = file.create_group("ga");
  const auto& conv = run.tours.ga.convergence;
  const double inf = std::numeric_limits<double>::infinity();  // an island that never ran
  std::size_t gens = 0;
  for (const auto& island : conv) gens = std::max(gens, island.size());
  std::vector<double> flat;
  for (const auto& island : conv)
    for (std::size_t g = 0; g < gens; ++g) flat.push_back(g < island.size() ? island[g] : island.empty() ? inf : island.back());
  ga.write("convergence", flat, {conv.size(), gens});
  // The GA's clock at its epoch boundaries: report.py draws the gap over time from them.
  const GaResult& result = run.tours.ga;
  ga.write("epoch_generation", std::vector<std::int32_t>(result.epoch_generations.begin(), result.epoch_generations.end()));
  ga.write("epoch_seconds", result.epoch_seconds);

  // One attribute per field of the gap's field table (NaN / -inf where the JSON has null).
  h5::Group gap = file.create_group("gap");
  for_each_gap_field([&](const auto& f) { gap.set_attribute(f.name, run.tours.gap.*f.member); });

  // One attribute per field of the timing and pair-count tables, the groups of summary.json.
  h5::Group timing = file.create_group("timing");
  for_each_timing_field([&](const auto& f) { set_stat_attribute(timing, f.name, run_stat(run, f)); });
  h5::Group pairs = file.create_group("pairs");
  for_each_pair_count_field([&](const auto& f) { set_stat_attribute(pairs, f.name, run_stat(run, f)); });
}

void fsync_path(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

// Where report.py lives: $ROBOTOUR_SCRIPTS_DIR; else, in an installed tree, the scripts folder
// beside the library running this code (librobotour, which the Python module loads) or beside the
// executable; else the source tree it was built from.
fs::path scripts_dir() {
  if (const char* env = std::getenv("ROBOTOUR_SCRIPTS_DIR")) return env;
  std::vector<fs::path> installed;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&scripts_dir), &info) != 0 && info.dli_fname != nullptr && *info.dli_fname)
    installed.push_back(fs::path(info.dli_fname).parent_path() / ROBOTOUR_SCRIPTS_FROM_LIB);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) installed.push_back(exe.parent_path() / ROBOTOUR_SCRIPTS_FROM_BIN);
  for (const fs::path& dir : installed)
    if (fs::exists(dir / "report.py", ec)) return dir.lexically_normal();
  return fs::path(ROBOTOUR_SOURCE_DIR) / "scripts";
}

}  // namespace

fs::path output_path(const std::string& dir) {
  fs::path out = fs::absolute(dir).lexically_normal();
  if (out.filename().empty()) out = out.parent_path();  // "results/" → "results"
  return out;
}

void check_output_dir(const std::string& dir) {
  const fs::path out = output_path(dir);
  if (out == out.root_path()) throw InputError(dir, "output.dir", "the file-system root cannot be an output directory");
  std::error_code ec;
  fs::create_directories(out.parent_path(), ec);
  const fs::path probe = out.parent_path() / (".robotour-probe-" + std::to_string(getpid()));
  std::ofstream f(probe);
  if (ec || !f)
    throw InputError(dir, "output.dir", "cannot create or write the output directory's parent " +
                                            out.parent_path().string() + (ec ? " (" + ec.message() + ")" : ""));
  f.close();
  fs::remove(probe, ec);
  if (fs::exists(out) && !fs::is_directory(out)) throw InputError(dir, "output.dir", "exists and is not a directory");
  // The whole directory is replaced at the end of a run, so it must be ours (or empty).
  if (fs::is_directory(out) && !fs::is_empty(out) && !fs::exists(out / kOutputMarker))
    throw InputError(dir, "output.dir",
                     "exists and is not a robotour output directory (no " + std::string(kOutputMarker) +
                         "); robotour replaces its output directory as a whole, so choose an empty or new one");
}

bool render_report(const std::string& dir) {
  const fs::path script = scripts_dir() / "report.py";
  const char* python = "/usr/bin/python3";
  if (!fs::exists(script) || !fs::exists(python)) {
    spdlog::warn("report not rendered: {} or {} is missing", script.string(), python);
    return false;
  }
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);  // a terminal Ctrl-C goes to robotour, which decides; not straight into Python
    // The staging directory name would only confuse in report.py's own "wrote ..." line.
    const int devnull = ::open("/dev/null", O_WRONLY);
    if (devnull >= 0) dup2(devnull, STDOUT_FILENO);
    execl(python, python, script.c_str(), dir.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    spdlog::warn("report not rendered: {} {} failed (exit status {})", script.string(), dir,
                 WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    return false;
  }
  return true;
}

void write_outputs(const std::string& dir, const RunRecord& run, bool with_report, Caller caller) {
  check_output_dir(dir);
  const fs::path out = output_path(dir);
  const std::string tag = std::to_string(getpid());
  const fs::path staging = out.parent_path() / ("." + out.filename().string() + ".partial-" + tag);
  fs::remove_all(staging);
  fs::create_directories(staging);
  try {
    write_text(staging / kOutputMarker, std::string("robotour.summary/1 ") + kResultsSchema + "\n");
    write_text(staging / "summary.json", summary_json(run).dump(2) + "\n");
    write_trajectory_csv(staging / "trajectory.csv", run);
    write_results_h5(staging / "results.h5", run);
    for (const ExportFormat format : run.exports) {  // from the results.h5 just written, as `robotour export` does
      ExportRequest request;
      request.format = format;
      request.rate_hz = run.export_rate;
      export_tour(staging.string(), request);
    }
    if (with_report) render_report(staging.string());
    if (interrupt_requested())
      throw InterruptedError(fmt::format("interrupted while writing the outputs; {} is unchanged. Rerun {} (the matrix "
                                         "is cached).",
                                         out.string(), rerun_what(caller)));
    for (const auto& e : fs::directory_iterator(staging)) fsync_path(e.path());
    fsync_path(staging);
    // Swap atomically: at every instant `out` is either the old complete output or the new one.
    if (fs::exists(out)) {
      if (renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, out.c_str(), RENAME_EXCHANGE) != 0)
        throw std::system_error(errno, std::generic_category(), "cannot swap " + staging.string() + " into " + out.string());
      fsync_path(out.parent_path());
      fs::remove_all(staging);  // now holds the previous output
    } else {
      fs::rename(staging, out);
      fsync_path(out.parent_path());
    }
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging, ec);
    throw;
  }
  spdlog::info("outputs written to {}", out.string());
}

std::vector<TourLeg> tour_legs(const RunRecord& run, const MethodTour& tour) {
  const std::size_t n = tour.configs.size();
  const std::size_t transfers = run.closed ? n : (n ? n - 1 : 0);
  std::vector<TourLeg> legs;
  for (std::size_t i = 0; i < transfers; ++i) {
    const int a = tour.configs[i], b = tour.configs[(i + 1) % n];
    const RefinedTransfer* refined = run.refined.find(run.matrix.index(a, b));
    if (refined)
      legs.push_back({run.configs[a].q, run.configs[b].q, refined->result, refined->grid});
    else
      legs.push_back({run.configs[a].q, run.configs[b].q, run.matrix.at(a, b)});
  }
  return legs;
}

std::vector<TourSample> sample_tour(const RunRecord& run, const TransferSettings& settings, double rate) {
  std::vector<TourSample> out;
  for_each_tour_sample(run.model, tour_legs(run, run.tours.min_time), settings, rate,
                       [&](int leg, const TrajectorySample& s) { out.push_back({leg, s}); });
  return out;
}

TourMotion sample_baseline_motion(const RunRecord& run, const MethodTour& tour, const TransferSettings& settings,
                                  double rate) {
  if (!std::isfinite(tour.total_time)) return {};
  return sample_motion(run.model, tour_legs(run, tour), settings, rate);
}

}  // namespace robotour
