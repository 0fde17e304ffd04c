#include "engine/output/tour_export.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "engine/output/outputs.hpp"
#include "engine/output/run_record.hpp"
#include "engine/output/tour_motion.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "io/cell_h5.hpp"
#include "io/hdf5_util.hpp"
#include "io/input_error.hpp"
#include "io/trajectory_export.hpp"
#include "io/transfer_columns.hpp"

namespace robotour {

namespace fs = std::filesystem;

namespace {

// The longest rate accepted: far above any controller, and it bounds the samples one transfer gives.
constexpr double kMaxRate = 100000;

std::string default_name(const ExportRequest& r, double rate) {
  switch (r.format) {
    case ExportFormat::ros2: return r.tour + ".ros2.yaml";
    case ExportFormat::urscript: return r.tour + ".script";
    case ExportFormat::csv: break;
  }
  return fmt::format("{}_{:g}hz.csv", r.tour, rate);
}

struct LoadedTour {
  RobotModel model;
  TransferSettings settings;
  double run_rate = 0;
  std::vector<TourLeg> legs;
  ExportedTour meta;
};

LoadedTour load_tour(const std::string& results, const std::string& tour) {
  if (!h5::File::is_hdf5(results))
    throw InputError(results, "", "missing or not an HDF5 file (run `robotour run JOB.yaml` first)");
  const h5::File file = h5::File::open_read(results);
  const std::string schema = file.string_attribute("schema");
  if (schema != kResultsSchema)
    throw InputError(results, "schema", std::string("expected ") + kResultsSchema + ", found " + schema +
                                            " (an earlier robotour wrote it; rerun the job)");
  LoadedTour t;
  t.model = read_cell_model(file, results);
  try {
    const h5::Group traj = file.open_group("trajectory");
    t.settings.grid = traj.int_attribute("grid");
    t.settings.check_factor = traj.int_attribute("check_factor");
    t.run_rate = traj.double_attribute("rate");
    const h5::Group tours = file.open_group("tours");
    if (!tours.has(tour)) throw InputError(results, "--tour", "no tour " + tour + " (min_time, min_distance or min_angle)");
    const h5::Group g = tours.open_group(tour);
    const std::vector<std::int32_t> configs = g.read_int("configs").data;
    const h5::Group transfers = g.open_group("transfers");
    const std::size_t count = transfers.open_dataset("time").shape().at(0);
    const std::vector<TransferResult> results_of_tour = read_transfer_columns(transfers, count, StatusEncoding::names);
    // A refined tour's transfers carry their own TOPP-RA grid; the others use /trajectory's.
    std::vector<std::int32_t> grids;
    if (transfers.has("grid")) {
      grids = transfers.read_int("grid").data;
      if (grids.size() != count)
        throw InputError(results, "/tours/" + tour + "/transfers/grid", "expected one grid per transfer");
      for (const std::int32_t g : grids)
        if (g < 2) throw InputError(results, "/tours/" + tour + "/transfers/grid", "expected grids >= 2");
    }
    const h5::Array<double> q = file.open_group("configurations").read_double("q");
    const std::vector<std::int32_t> point = file.open_group("configurations").read_int("point").data;
    const std::vector<std::string> branch = file.open_group("configurations").read_string("branch").data;
    const std::size_t dof = static_cast<std::size_t>(t.model.dof());
    if (q.shape.size() != 2 || q.shape[1] != dof)
      throw InputError(results, "/configurations/q", "expected [k, " + std::to_string(dof) + "]");
    const std::size_t k = q.shape[0];
    if (configs.empty() || count > configs.size() || point.size() != k || branch.size() != k)
      throw InputError(results, "/tours/" + tour, "configs and transfers do not match the configurations");
    auto config_q = [&](std::int32_t c) {
      if (c < 0 || static_cast<std::size_t>(c) >= k)
        throw InputError(results, "/tours/" + tour + "/configs", "configuration index out of range");
      return JointVec(Eigen::Map<const Eigen::VectorXd>(q.data.data() + static_cast<std::size_t>(c) * dof,
                                                        static_cast<Eigen::Index>(dof)));
    };
    for (std::size_t i = 0; i < count; ++i) {
      const std::int32_t a = configs[i], b = configs[(i + 1) % configs.size()];
      t.legs.push_back({config_q(a), config_q(b), results_of_tour[i], grids.empty() ? 0 : grids[i]});
      t.meta.transfer_times.push_back(results_of_tour[i].time);
      t.meta.transfer_labels.push_back(fmt::format("P{} ({}) -> P{} ({})", point[a] + 1, branch[a], point[b] + 1, branch[b]));
    }
    t.meta.job = file.string_attribute("job");
    t.meta.robot = t.model.name;
    t.meta.tour = tour;
    for (const JointModel& j : t.model.joints) t.meta.joint_names.push_back(j.name);
  } catch (const h5::Error& e) {
    throw InputError(results, "", e.what());
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError(results, "/tours/" + tour + "/transfers", e.what());
  }
  return t;
}

}  // namespace

ExportFormat export_format_from_string(const std::string& name) {
  if (name == "ros2") return ExportFormat::ros2;
  if (name == "urscript") return ExportFormat::urscript;
  if (name == "csv") return ExportFormat::csv;
  throw std::invalid_argument("expected ros2, urscript or csv, found '" + name + "'");
}

namespace {

// Samples `t` at the request's rate and writes it: the one writer of both forms. `where` and the
// keys name the source and the options in messages; `out` empty: the default name in outdir/export.
std::string write_export(LoadedTour t, const ExportRequest& request, const std::string& where, const std::string& format_key,
                         const std::string& rate_key, const std::string& outdir) {
  if (request.format == ExportFormat::urscript && t.model.dof() != kUrJoints)
    throw InputError(where, format_key,
                     fmt::format("URScript drives six-joint UR arms; robot {} has {} joints", t.model.name, t.model.dof()));
  const double rate =
      request.rate_hz.value_or(request.format == ExportFormat::urscript ? kUrScriptRate : t.run_rate);
  if (!(rate > 0) || rate > kMaxRate)
    throw InputError(where, rate_key, fmt::format("expected a rate in (0, {:g}] Hz, found {:g}", kMaxRate, rate));
  t.meta.rate_hz = rate;
  try {
    for_each_tour_sample(t.model, t.legs, t.settings, rate,
                         [&](int leg, const TrajectorySample& s) { t.meta.samples.push_back({leg, s}); });
  } catch (const std::invalid_argument& e) {
    throw InfeasibleError(fmt::format("tour {} of {} cannot be exported: {}", request.tour, where, e.what()));
  } catch (const std::logic_error& e) {
    throw InputError(where, "/tours/" + request.tour + "/transfers", e.what());
  }
  fs::path out = request.out;
  if (out.empty()) {
    out = fs::path(outdir) / "export" / default_name(request, rate);
    fs::create_directories(out.parent_path());
  }
  switch (request.format) {
    case ExportFormat::ros2: write_ros2_export(out.string(), t.meta); break;
    case ExportFormat::urscript: write_urscript_export(out.string(), t.meta); break;
    case ExportFormat::csv: write_csv_export(out.string(), t.meta); break;
  }
  return out.string();
}

}  // namespace

std::string export_tour(const std::string& outdir, const ExportRequest& request) {
  const std::string results = (fs::path(outdir) / "results.h5").string();
  return write_export(load_tour(results, request.tour), request, results, "--format urscript", "--rate", outdir);
}

std::string export_run_tour(const RunRecord& run, const ExportRequest& request, const std::string& where) {
  if (request.out.empty()) throw InputError(where, "path", "expected the path of the file to write");
  const MethodTour* tour = request.tour == "min_time"       ? &run.tours.min_time
                           : request.tour == "min_distance" ? &run.tours.min_distance
                           : request.tour == "min_angle"    ? &run.tours.min_angle
                                                            : nullptr;
  if (!tour) throw InputError(where, "tour", "no tour " + request.tour + " (min_time, min_distance or min_angle)");
  // What load_tour reads back from the results.h5 of this run (engine/output/outputs.cpp writes it).
  LoadedTour t;
  t.model = run.model;
  t.settings.grid = run.transfer.grid;
  t.settings.check_factor = run.transfer.check_factor;
  t.run_rate = run.trajectory_rate;
  t.legs = tour_legs(run, *tour);
  for (std::size_t i = 0; i < t.legs.size(); ++i) {
    const int a = tour->configs[i], b = tour->configs[(i + 1) % tour->configs.size()];
    const Configuration &ca = run.configs[static_cast<std::size_t>(a)], &cb = run.configs[static_cast<std::size_t>(b)];
    t.meta.transfer_times.push_back(t.legs[i].result.time);
    t.meta.transfer_labels.push_back(fmt::format("P{} ({}) -> P{} ({})", ca.point + 1, ca.branch, cb.point + 1, cb.branch));
  }
  t.meta.job = run.job;
  t.meta.robot = t.model.name;
  t.meta.tour = request.tour;
  for (const JointModel& j : t.model.joints) t.meta.joint_names.push_back(j.name);
  return write_export(std::move(t), request, where, "format", "rate", "");
}

}  // namespace robotour
