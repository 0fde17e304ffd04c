#pragma once
// The configurations of a job's task points: the nodes of the (generalised) TSP. Three-joint arms
// take every IK branch of the tool point; six-axis arms (dof >= kPoseDof) every pose IK branch ×
// sampled tool rotation about the approach axis −n (docs/six_axis.md), named branch@angle
// (front_up_flip@30). Both are filtered by task.ik and by the gravity load at rest.
#include <vector>

#include "engine/pipeline/job_plan.hpp"
#include "engine/pipeline/transfer_matrix.hpp"

namespace robotour {

// Throws InputError (exit 2) for a point no allowed branch reaches (at any sampled rotation) and
// InfeasibleError (exit 3) when gravity alone at a point breaks a torque bound on every one;
// both name the point. In a robot cell a configuration that collides at its task pose (closer to
// an obstacle than the clearance, or touching itself) is dropped and counted in
// `dropped_for_collision` (when given); a point left with none is an InfeasibleError naming it.
std::vector<Configuration> compute_configurations(const JobPlan& plan, int* dropped_for_collision = nullptr);

}  // namespace robotour
