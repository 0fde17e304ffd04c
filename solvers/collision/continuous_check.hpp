#pragma once
// The certified whole-arm check of a path (docs/collision.md, "What is guaranteed"): conservative
// advancement on a distance bound. For each pair that must stay apart the distance d is measured at
// s (by FCL, or by the bounding spheres' lower bound where that leaves room enough); no point of a
// link moves faster along the path than a bound from the configuration at s and the joints' speed
// bounds over the stretch ahead (step_for), so the pair stays `required` apart over the step at
// which that motion reaches d − required − ε, where it is measured again. Nothing between the
// measurements can be missed: the bound holds for every s, not only at samples. One sweep serves
// every pair. A pair that comes within kMinimumGap of its required distance is reported as not
// certified (it may be clear, but the steps would shrink without end).
//
// The verdicts of the last few paths are remembered: the transfer solver's verification checks
// again the very path an optimiser's run has just certified. And a path between the same two
// configurations as the last one that failed is first checked where that one failed: the
// optimiser's next candidates are small changes of it, and most often fail at the same place.
// And the sweep of a path between the same two configurations as the last path that passed
// renews a pair from that sweep's nearest measurement, less how far the links have moved between
// the two placements, before it asks FCL.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "solvers/collision/collision_model.hpp"
#include "solvers/path/hermite_path.hpp"

namespace robotour {

struct ClearanceCheck {
  bool clear = true;
  double s = 0.0;          // where the failure was found (the first one the sweep met)
  double margin = 0.0;     // its distance minus the required one there, m (≤ kMinimumGap)
  int pair = -1;           // index into CollisionModel::pairs()
  long queries = 0;        // FCL distance queries made
};

// What the certified checks of one ContinuousCheck have cost, for the cost figures (bench/): the
// paths certified (a remembered verdict is not counted again), those that failed, and the FCL
// queries spent on each kind.
struct CheckCounts {
  long paths = 0, failed = 0;
  long queries_passed = 0, queries_failed = 0;
};

class ContinuousCheck {
 public:
  // m: the accuracy the certificate allows FCL's GJK distance (its stopping tolerance, with room).
  static constexpr double kDistanceAccuracy = 1e-6;
  // m: closer than this to the required distance, a pair is not certified.
  static constexpr double kMinimumGap = 1e-5;

  explicit ContinuousCheck(const CollisionModel& model) : model_(model), data_(model) {}
  ClearanceCheck check(const HermitePath& path);
  // A new pair of end configurations: forgets the remembered verdicts and where the last path
  // failed, so that what a check reports (where a failing path fails) never depends on which
  // pairs this object checked before — on which thread solved what.
  void start_pair();
  // Paths whose verdict is remembered (the optimiser's certified pick, then its verification).
  static constexpr int kRemembered = 4;
  // The least (distance − required) over every pair at one configuration, and that pair. A caller
  // that only needs margins below `enough` exactly passes it: a greater margin then reads as
  // `enough` (a lower bound on every pair's margin), found with fewer or no FCL queries.
  double margin_at(const JointVec& q, int* pair = nullptr,
                   double enough = std::numeric_limits<double>::infinity(), DistanceMemory* memory = nullptr);
  CollisionData& data() { return data_; }
  const CollisionData& data() const { return data_; }
  const CheckCounts& counts() const { return counts_; }

 private:
  // The joint motion a step may rely on: bounds on every |dq_k/ds| and |d²q_k/ds²| over the
  // step, and dq/ds exactly at its start.
  struct StepMotion {
    JointVec speed, acceleration, velocity;
  };
  // The longest step from the configuration last set over which pair p cannot close `gap`.
  double step_for(const CollisionPair& p, double gap, const StepMotion& motion) const;

  ClearanceCheck certify(const HermitePath& path);  // the quick look, then the sweep

  // A pair's exact distance at one stop of a sweep, and where its links were then.
  struct Measurement {
    double s = 0.0;
    double distance = -1.0;  // < 0: not measured yet
    Vec3 centre[2];
    Mat3 rotation[2];
  };
  // Every pair's measurements of one sweep, in the order of s, and the path's end configurations.
  struct SweepRecord {
    JointVec start, end;
    std::vector<std::vector<Measurement>> by_pair;
  };
  static bool same_ends(const SweepRecord& record, const HermitePath& path);
  // The measurement nearest to s (null when there is none).
  static const Measurement* nearest_measurement(const std::vector<Measurement>& list, double s);

  struct Verdict {
    JointVec start, end;
    Slopes slopes;
    ClearanceCheck check;
  };
  const CollisionModel& model_;
  CollisionData data_;
  std::array<Verdict, kRemembered> remembered_;
  // Evenly spaced samples of the quick look before the certificate: 16 catch nearly every path the
  // optimisers bend too close, at a few queries each.
  static constexpr int kQuickSamples = 16;
  // What the quick look learnt at each of its samples on the last path: the next path an optimiser
  // certifies is most often a small change of it.
  std::array<DistanceMemory, kQuickSamples> quick_memory_;
  int next_remembered_ = 0;
  CheckCounts counts_;
  // Where the last path that failed its check failed, with its end configurations, and what the
  // closest-pair search learnt there.
  struct Failure {
    JointVec start, end;
    double s = -1.0;  // < 0: none yet
    DistanceMemory memory;
  } last_failure_;
  // The last sweep that passed (its ends empty when none since start_pair), and the one running.
  SweepRecord passed_, recording_;
};

}  // namespace robotour
