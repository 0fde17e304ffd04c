#include "engine/pipeline/error_report.hpp"

#include <new>
#include <stdexcept>
#include <system_error>

#include "engine/pipeline/run_outcome.hpp"
#include "io/input_error.hpp"
#include "solvers/robot/robot_model.hpp"

namespace robotour {

ErrorReport report_error(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    return {kExitBadInput, std::string("robotour: error: ") + e.what()};
  } catch (const ModelError& e) {
    return {kExitBadInput, std::string("robotour: error: ") + e.what()};
  } catch (const InfeasibleError& e) {
    return {kExitInfeasible, std::string("robotour: infeasible: ") + e.what()};
  } catch (const InterruptedError& e) {
    return {kExitInterrupted, std::string("robotour: ") + e.what()};
  } catch (const std::system_error& e) {
    // The environment, not a bug: a full disk, an I/O error, a permission (the message names the file).
    return {kExitInternal, std::string("robotour: error: ") + e.what()};
  } catch (const std::bad_alloc&) {
    return {kExitInternal,
            "robotour: out of memory (is a size in the job file, e.g. grid or trajectory_rate, far too large?)"};
  } catch (const std::exception& e) {
    return {kExitInternal, std::string("robotour: internal error: ") + e.what()};
  }
}

}  // namespace robotour
