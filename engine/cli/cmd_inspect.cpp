// `robotour inspect CACHE.h5`: what a transfer cache holds — its entries (main file and
// segments), which robot/settings fingerprints made them, statuses, failures with their messages
// and time statistics; `--json` prints the same as one JSON object. Never modifies the cache.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/cli/cli.hpp"
#include "engine/cli/commands.hpp"
#include "io/transfer_cache.hpp"
#include "io/transfer_json.hpp"
#include "solvers/transfer/transfer_fields.hpp"

namespace robotour {

namespace {

constexpr std::size_t kFailuresShown = 20;

struct InspectOptions {
  std::string path;
  bool json = false;
};

struct Stats {
  std::size_t count = 0;
  double min = 0, median = 0, mean = 0, max = 0;
};

Stats stats_of(std::vector<double> v) {
  Stats s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  const std::size_t m = v.size() / 2;
  s.median = v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  return s;
}

nlohmann::json to_json(const Stats& s) {
  return {{"count", s.count}, {"min", s.min}, {"median", s.median}, {"mean", s.mean}, {"max", s.max}};
}

std::string fingerprint_hex(std::uint64_t fp) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fp));
  return buf;
}

bool is_failure(TransferStatus s) { return s == TransferStatus::infeasible || s == TransferStatus::fallback; }

// Everything inspect reports, gathered once and then printed as text or JSON.
nlohmann::json summarise(const TransferCache& cache) {
  const std::vector<CacheRecord> records = cache.records();
  const std::map<std::uint64_t, std::string> contexts = cache.contexts();

  std::map<std::uint64_t, std::size_t> per_fingerprint;
  std::map<std::string, std::size_t> per_status;
  for (TransferStatus s : kAllTransferStatuses) per_status[to_string(s)] = 0;
  std::vector<double> times, gains, seconds;
  nlohmann::json failures = nlohmann::json::array();
  std::size_t failure_count = 0;
  for (const CacheRecord& r : records) {
    const TransferResult& t = r.result;
    ++per_fingerprint[r.context];
    ++per_status[to_string(t.status)];
    seconds.push_back(t.solve_seconds);
    if (std::isfinite(t.time) && t.status != TransferStatus::degenerate) {
      times.push_back(t.time);
      if (std::isfinite(t.straight_time) && t.straight_time > 0)
        gains.push_back((t.straight_time - t.time) / t.straight_time);
    }
    if (is_failure(t.status)) {
      if (failures.size() < kFailuresShown) {
        nlohmann::json f = {{"key", r.key.to_hex()}};
        f.update(transfer_result_json(t));  // every field of the record (the field table)
        failures.push_back(std::move(f));
      }
      ++failure_count;
    }
  }

  nlohmann::json fingerprints = nlohmann::json::array();
  for (const auto& [fp, n] : per_fingerprint) {
    const auto it = contexts.find(fp);
    fingerprints.push_back({{"fingerprint", fp == 0 ? std::string("unknown") : fingerprint_hex(fp)},
                            {"entries", n},
                            {"description", it == contexts.end() ? std::string() : it->second}});
  }
  const Stats solve = stats_of(seconds);
  return {
      {"file", cache.path()},
      {"schema", kCacheSchema},
      {"entries", records.size()},
      {"main_entries", cache.main_entries()},
      {"segment_entries", records.size() - cache.main_entries()},
      {"segments", cache.segment_count()},
      {"warnings", cache.warnings()},
      {"fingerprints", fingerprints},
      {"status", per_status},
      {"failures_total", failure_count},
      {"failures", failures},
      {"time_s", to_json(stats_of(times))},
      {"gain_vs_straight", to_json(stats_of(gains))},
      {"solve_seconds",
       {{"total", solve.mean * static_cast<double>(solve.count)}, {"mean", solve.mean}, {"max", solve.max}}}};
}

void print_text(const nlohmann::json& s) {
  auto num = [](const nlohmann::json& v, const char* fmt) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v.get<double>());
    return std::string(buf);
  };
  std::cout << "cache      " << s["file"].get<std::string>() << "\n"
            << "schema     " << s["schema"].get<std::string>() << "\n"
            << "entries    " << s["entries"] << " (main file " << s["main_entries"] << ", segments "
            << s["segment_entries"] << " in " << s["segments"] << " files)\n";
  for (const auto& w : s["warnings"]) std::cout << "warning    " << w.get<std::string>() << "\n";
  std::cout << "fingerprints (robot + obstacles + transfer settings + solver version):\n";
  for (const auto& f : s["fingerprints"])
    std::cout << "  " << f["fingerprint"].get<std::string>() << "  " << f["entries"] << " entries"
              << (f["description"].get<std::string>().empty() ? ""
                                                              : "  " + f["description"].get<std::string>())
              << "\n";
  std::cout << "status    ";
  for (const auto& [name, n] : s["status"].items()) std::cout << " " << name << " " << n;
  std::cout << "\n";
  const nlohmann::json& t = s["time_s"];
  if (t["count"].get<std::size_t>() > 0)
    std::cout << "time       " << t["count"] << " feasible transfers: min " << num(t["min"], "%.4f")
              << " s, median " << num(t["median"], "%.4f") << " s, mean " << num(t["mean"], "%.4f")
              << " s, max " << num(t["max"], "%.4f") << " s\n";
  const nlohmann::json& g = s["gain_vs_straight"];
  auto percent = [&](const char* field) { return num(100.0 * g[field].get<double>(), "%.2f %%"); };
  if (g["count"].get<std::size_t>() > 0)
    std::cout << "gain       over the straight joint line: median " << percent("median") << ", mean "
              << percent("mean") << ", max " << percent("max") << "\n";
  std::cout << "solve time " << num(s["solve_seconds"]["total"], "%.3f") << " s total, mean "
            << num(s["solve_seconds"]["mean"], "%.6f") << " s per transfer\n";
  const std::size_t failures = s["failures_total"].get<std::size_t>();
  std::cout << "failures   " << failures << " (infeasible or fallback)";
  if (failures > s["failures"].size()) std::cout << ", the first " << s["failures"].size() << " shown";
  std::cout << "\n";
  for (const auto& f : s["failures"])
    std::cout << "  " << f["key"].get<std::string>() << "  " << f["status"].get<std::string>() << "  "
              << (f["time"].is_null() ? std::string("inf") : num(f["time"], "%.4f s")) << "  "
              << f["message"].get<std::string>() << "\n";
}

int run_inspect(const InspectOptions& opts) {
  const TransferCache cache = TransferCache::open_read_only(opts.path);
  const nlohmann::json summary = summarise(cache);
  if (opts.json)
    std::cout << summary.dump(2) << "\n";
  else
    print_text(summary);
  return kExitOk;
}

}  // namespace

void add_inspect_command(CLI::App& app, CommandAction& action) {
  auto opts = std::make_shared<InspectOptions>();
  CLI::App* cmd =
      app.add_subcommand("inspect", "Summarise a transfer cache (entries, statuses, failures, times)");
  cmd->add_option("cache", opts->path, "The cache file (e.g. ~/.cache/robotour/transfers.h5)")->required();
  cmd->add_flag("--json", opts->json, "Print one JSON object");
  cmd->callback([opts, &action] { action = [opts] { return run_inspect(*opts); }; });
}

}  // namespace robotour
