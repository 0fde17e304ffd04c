#include "engine/output/tour_motion.hpp"

namespace robotour {

void for_each_tour_sample(const RobotModel& model, const std::vector<TourLeg>& legs, const TransferSettings& settings,
                          double rate_hz, const std::function<void(int, const TrajectorySample&)>& visit) {
  double offset = 0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const TourLeg& leg = legs[i];
    TransferSettings leg_settings = settings;
    if (leg.grid != 0) leg_settings.grid = leg.grid;
    for (TrajectorySample s : sample_transfer(model, leg.qa, leg.qb, leg.result, leg_settings, rate_hz)) {
      s.t += offset;
      visit(static_cast<int>(i), s);
    }
    offset += leg.result.time;
  }
}

TourMotion sample_motion(const RobotModel& model, const std::vector<TourLeg>& legs, const TransferSettings& settings,
                         double rate_hz) {
  TourMotion m;
  for_each_tour_sample(model, legs, settings, rate_hz, [&](int leg, const TrajectorySample& s) {
    m.t.push_back(s.t);
    m.segment.push_back(leg);
    m.q.insert(m.q.end(), s.q.data(), s.q.data() + s.q.size());
    m.tip.insert(m.tip.end(), s.tip.data(), s.tip.data() + 3);
  });
  return m;
}

}  // namespace robotour
