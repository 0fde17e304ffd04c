// `robotour report OUTDIR`: re-renders report.md and the figures from OUTDIR/results.h5.
#include <filesystem>
#include <memory>

#include "engine/cli.hpp"
#include "engine/commands.hpp"
#include "engine/outputs.hpp"
#include "io/hdf5_util.hpp"
#include "io/input_error.hpp"

namespace robotour {

void add_report_command(CLI::App& app, CommandAction& action) {
  auto dir = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("report", "Re-render report.md and the figures from OUTDIR/results.h5");
  sub->add_option("OUTDIR", *dir, "Output directory of an earlier run")->required();
  sub->callback([dir, &action] {
    action = [dir] {
      const std::string results = (std::filesystem::path(*dir) / "results.h5").string();
      if (!h5::File::is_hdf5(results))
        throw InputError(results, "", "missing or not an HDF5 file (run `robotour run JOB.yaml` first)");
      // /1 to /3 are what earlier versions wrote; report.py reads them all.
      const std::string schema = h5::File::open_read(results).string_attribute("schema");
      if (schema != kResultsSchema && schema != "robotour.results/3" && schema != "robotour.results/2" &&
          schema != "robotour.results/1")
        throw InputError(results, "schema", std::string("expected ") + kResultsSchema + " (or /3, /2, /1), found " + schema);
      return render_report(*dir) ? kExitOk : kExitInternal;
    };
  });
}

}  // namespace robotour
