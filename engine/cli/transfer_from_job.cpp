#include "engine/cli/transfer_from_job.hpp"

#include <fmt/format.h>

#include "api/pipeline.hpp"
#include "engine/pipeline/configurations.hpp"
#include "io/input_error.hpp"

namespace robotour {

namespace {

// "P[:BRANCH]" → the matching configuration (the first allowed branch when none is given).
const Configuration& pick(const JobPlan& plan, const std::vector<Configuration>& configs, const std::string& spec,
                          const std::string& option) {
  const std::size_t colon = spec.find(':');
  std::string number = spec.substr(0, colon);
  const std::string branch = colon == std::string::npos ? std::string() : spec.substr(colon + 1);
  if (!number.empty() && (number[0] == 'P' || number[0] == 'p')) number.erase(0, 1);
  std::size_t used = 0;
  int point = 0;
  try {
    point = std::stoi(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != number.size() || point < 1 || point > static_cast<int>(plan.points.size()))
    throw InputError("command line", option,
                     fmt::format("expected a point number 1..{} of {}, optionally with :BRANCH, got '{}'",
                                 plan.points.size(), plan.job_file, spec));
  std::string available;
  for (const Configuration& c : configs) {
    if (c.point != point - 1) continue;
    if (branch.empty() || c.branch == branch) return c;
    available += (available.empty() ? "" : ", ") + c.branch;
  }
  throw InputError("command line", option,
                   fmt::format("point P{} has no configuration on branch '{}' in this job (available: {})", point,
                               branch, available));
}

}  // namespace

JobTransfer resolve_job_transfer(const std::string& job_file, const std::string& from, const std::string& to) {
  const JobPlan plan = load_job_plan(job_file);  // the job's plan as `robotour run` makes it
  const std::vector<Configuration> configs = compute_configurations(plan);
  const Configuration& a = pick(plan, configs, from, "--from");
  const Configuration& b = pick(plan, configs, to, "--to");
  JobTransfer t;
  t.model = plan.model;
  t.cell = plan.cell;
  t.settings = plan.transfer;
  t.refine_grid = plan.refine_grid;
  t.refine_knots = plan.refine_knots;
  t.qa = a.q;
  t.qb = b.q;
  t.from = fmt::format("P{}:{}", a.point + 1, a.branch);
  t.to = fmt::format("P{}:{}", b.point + 1, b.branch);
  return t;
}

}  // namespace robotour
