#pragma once
// A job plan's tours, stage by stage: configurations (IK, the home start) and the dense/sparse
// choice with its memory guard; the transfer matrix (every pair, or the chosen candidates); the
// tours (GA and baselines, the transfers a tour needs outside the candidates solved on demand,
// tour refinement). The library's plan_tour (api/plan_tour.cpp) runs the stages one after the
// other; run_job (api/pipeline.cpp) prints between them, stops after the stage its command
// asks for and writes the outputs. Both get the same numbers because both go through here.
#include <string>
#include <vector>

#include "engine/output/run_record.hpp"
#include "engine/pipeline/candidate_set.hpp"
#include "engine/pipeline/job_plan.hpp"
#include "engine/pipeline/matrix_plan.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "engine/pipeline/scheduler.hpp"

namespace robotour {

class TransferCache;

// How the matrix stage ended: complete (solved and looked up; `sequence` may still miss pairs,
// MatrixStats::missing), or stopped by an interrupt while choosing the candidates (nothing solved)
// or while solving (the finished batches are cached).
enum class MatrixStop { complete, interrupted_choosing, interrupted_solving };

// What an interrupted matrix stage (`stop` not complete) tells `caller`: how far it got, whether
// the finished transfers are in a cache (`cached`), and what to rerun. The command line prints it,
// the library throws it (InterruptedError), so both say the same but for what to rerun.
std::string matrix_interruption(MatrixStop stop, const MatrixStats& stats, bool cached, Caller caller);

class TourPlanner {
 public:
  // The configurations of every point (and the home start) and the matrix plan: InputError
  // (exit 2) beyond the memory guard, before any transfer is solved. `plan` must outlive this.
  // `caller`: whom an interrupted stage's message tells to rerun.
  TourPlanner(const JobPlan& plan, Caller caller);
  // The same over given configurations (Configuration::point: their task point in plan.points),
  // without IK or its filters, and without the home start.
  TourPlanner(const JobPlan& plan, std::vector<Configuration> configs, Caller caller);

  const std::vector<Configuration>& configurations() const { return run_.configs; }
  int dropped_for_collision() const { return run_.dropped_for_collision; }
  const MatrixPlan& matrix_plan() const { return matrix_plan_; }
  const CandidateSet& candidates() const { return candidates_; }
  const MatrixOutcome& matrix() const { return matrix_; }

  // Solves (or, without solve_missing, only looks up) the dense matrix or the sparse candidates.
  // `cache`: nullptr keeps nothing. MatrixRunOptions::threads is the plan's.
  MatrixStop solve_matrix(TransferCache* cache, ProgressMode progress, bool solve_missing);

  // After a complete matrix stage: the three tours, refined when the plan asks for it (the
  // console line of the refinement is the caller's: describe(RunRecord::refinement, ...)). Throws
  // InputError when the matrix misses pairs (the `sequence` stage, whose messages name
  // `job_file` as the command line was given it), InterruptedError when interrupted,
  // InfeasibleError when no tour has a finite time.
  void sequence(const std::string& job_file);

  // The run, after sequence(): what the stages filled (plan, points, configurations, matrix, tours,
  // refinement, phase times); the trajectories and the output settings are the caller's to add.
  RunRecord take_record() { return std::move(run_); }

 private:
  void plan_matrix_and_record();  // after the configurations: the matrix plan, the record's fields
  // Interrupted while solving transfers outside the matrix (`what`): what was kept and how to resume.
  InterruptedError interrupted_solving(const std::string& what) const;

  const JobPlan& plan_;
  Caller caller_;
  TourOptions tour_;  // as sequenced: the home start included, the plan's joint speed limits
  MatrixPlan matrix_plan_;
  CandidateSet candidates_;
  MatrixOutcome matrix_;
  MatrixRunOptions options_;
  TransferCache* cache_ = nullptr;
  RunRecord run_;
};

}  // namespace robotour
