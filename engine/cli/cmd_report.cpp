// `robotour report OUTDIR`: re-renders report.md and the figures from OUTDIR/results.h5.
#include <filesystem>
#include <memory>

#include "engine/cli/cli.hpp"
#include "engine/cli/commands.hpp"
#include "engine/output/outputs.hpp"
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
      // Earlier schemas are still rendered: report.py reads every one of kReportableResultsSchemas.
      const std::string schema = h5::File::open_read(results).string_attribute("schema");
      std::string readable;
      for (const char* s : kReportableResultsSchemas) {
        if (schema == s) return render_report(*dir) ? kExitOk : kExitInternal;
        readable += std::string(readable.empty() ? "" : ", ") + s;
      }
      throw InputError(results, "schema", "expected one of " + readable + ", found " + schema);
    };
  });
}

}  // namespace robotour
