#include "io/collocation_json.hpp"

#include <cmath>

namespace robotour {

nlohmann::json collocation_json(const CollocationResult& c, const CollocationSettings& s, double hermite_time) {
  const ForwardCheck& k = c.check;
  return {{"time", c.time},
          {"hermite_time", hermite_time},
          // How far the Hermite time lies above the reference, relative to the reference.
          {"hermite_gap", c.time > 0.0 ? hermite_time / c.time - 1.0 : 0.0},
          {"converged", c.converged},
          {"status", c.status},
          {"iterations", c.iterations},
          {"solve_seconds", c.solve_seconds},
          {"intervals", s.intervals},
          {"substeps", s.substeps},
          {"check",
           {{"passed", k.passed},
            {"end_position_error", k.end_position_error},
            {"end_velocity_error", k.end_velocity_error},
            {"max_torque_ratio", k.max_torque_ratio},
            {"max_velocity_ratio", k.max_velocity_ratio},
            {"joint_limit_violation", k.joint_limit_violation},
            {"plane_violation", k.plane_violation},
            {"samples", k.samples}}}};
}

}  // namespace robotour
