// `robotour export OUTDIR --format ros2|urscript|csv`: a run's tour for a controller (docs/exports.md).
#include <iostream>
#include <memory>

#include "engine/cli/cli.hpp"
#include "engine/cli/commands.hpp"
#include "engine/output/tour_export.hpp"

namespace robotour {

void add_export_command(CLI::App& app, CommandAction& action) {
  struct Options {
    std::string dir, format, tour = "min_time", out;
    double rate = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("export", "Write a tour of OUTDIR/results.h5 for a controller (ROS 2, URScript, CSV)");
  sub->add_option("OUTDIR", o->dir, "Output directory of an earlier run")->required();
  sub->add_option("--format", o->format, "ros2 (JointTrajectory YAML), urscript (UR program) or csv")
      ->required()
      ->check(CLI::IsMember({"ros2", "urscript", "csv"}));
  sub->add_option("--rate", o->rate, "Sample rate, Hz (default: urscript 500, e-Series; ros2 and csv the run's own)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--tour", o->tour, "Which tour")->check(CLI::IsMember({"min_time", "min_distance", "min_angle"}));
  sub->add_option("--out", o->out, "File to write (default: OUTDIR/export/<tour>.ros2.yaml | .script | _<rate>hz.csv)");
  sub->callback([o, sub, &action] {
    const bool rate_given = sub->count("--rate") > 0;
    action = [o, rate_given] {
      ExportRequest r;
      r.format = export_format_from_string(o->format);
      r.tour = o->tour;
      if (rate_given) r.rate_hz = o->rate;
      r.out = o->out;
      const std::string written = export_tour(o->dir, r);
      std::cout << "wrote " << written << "\n";
      return kExitOk;
    };
  });
}

}  // namespace robotour
