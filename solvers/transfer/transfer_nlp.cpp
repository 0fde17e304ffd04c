#include "solvers/transfer/transfer_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solvers/robot/kinematics.hpp"

namespace robotour {

namespace {
constexpr double kIpoptInf = 1e20;  // Ipopt treats |bound| ≥ 1e19 as no bound

// Inside a callback the calling thread holds ipopt_mutex() (taken around OptimizeTNLP); give it
// up while our own code runs.
struct ReleasedIpoptLock {
  ReleasedIpoptLock() { ipopt_mutex().unlock(); }
  ~ReleasedIpoptLock() { ipopt_mutex().lock(); }
  ReleasedIpoptLock(const ReleasedIpoptLock&) = delete;
  ReleasedIpoptLock& operator=(const ReleasedIpoptLock&) = delete;
};
}  // namespace

std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

PathConstraints::PathConstraints(const RobotModel& model, std::vector<PlaneObstacle> obstacles, int samples)
    : model_(model), obstacles_(std::move(obstacles)), samples_(std::max(1, samples)) {
  const int n_obs = static_cast<int>(obstacles_.size());
  const int rows = samples_ * kDof + n_obs * (samples_ + 2);
  lower_.assign(rows, -kIpoptInf);
  upper_.assign(rows, kIpoptInf);
  int row = 0;
  for (int i = 0; i < samples_; ++i)
    for (int j = 0; j < kDof; ++j, ++row) {
      lower_[row] = model_.lower[j];
      upper_[row] = model_.upper[j];
      jac_row_.insert(jac_row_.end(), {row, row});
      jac_col_.insert(jac_col_.end(), {j, kDof + j});
    }
  for (int o = 0; o < n_obs; ++o) {
    for (int i = 0; i < samples_; ++i, ++row) {
      upper_[row] = 0.0;
      for (int c = 0; c < 2 * kDof; ++c) {
        jac_row_.push_back(row);
        jac_col_.push_back(c);
      }
    }
    for (int end = 0; end < 2; ++end, ++row)  // bounds set per pair in set_endpoints
      for (int j = 0; j < kDof; ++j) {
        jac_row_.push_back(row);
        jac_col_.push_back(end * kDof + j);
      }
  }
}

double PathConstraints::plane_value(const PlaneObstacle& o, const Vec3& q, double s) const {
  return o.normal.dot(tip_position(model_, q) - o.point) + 4.0 * o.clearance * s * (1.0 - s);
}

void PathConstraints::set_endpoints(const Vec3& qa, const Vec3& qb) {
  qa_ = qa;
  qb_ = qb;
  int row = samples_ * kDof;
  for (const PlaneObstacle& o : obstacles_) {
    row += samples_;
    // An end point strictly inside the free side needs no slope condition.
    upper_[row] = std::abs(plane_value(o, qa, 0.0)) <= kGeometryTolerance ? 0.0 : kIpoptInf;
    upper_[row + 1] = std::abs(plane_value(o, qb, 1.0)) <= kGeometryTolerance ? 0.0 : kIpoptInf;
    row += 2;
  }
}

void PathConstraints::evaluate(const Slopes& u, double* g) const {
  const HermitePath path(qa_, qb_, u);
  int row = 0;
  for (int i = 0; i < samples_; ++i) {
    const Vec3 q = path.position(static_cast<double>(i + 1) / (samples_ + 1));
    for (int j = 0; j < kDof; ++j) g[row++] = q[j];
  }
  RobotData data;
  for (const PlaneObstacle& o : obstacles_) {
    for (int i = 0; i < samples_; ++i) {
      const double s = static_cast<double>(i + 1) / (samples_ + 1);
      g[row++] = plane_value(o, path.position(s), s);
    }
    const Vec3 wa = o.normal.transpose() * tip_jacobian(model_, data, qa_);
    const Vec3 wb = o.normal.transpose() * tip_jacobian(model_, data, qb_);
    g[row++] = wa.dot(Vec3(u[0], u[1], u[2])) + 4.0 * o.clearance;
    g[row++] = -wb.dot(Vec3(u[3], u[4], u[5])) + 4.0 * o.clearance;
  }
}

void PathConstraints::jacobian(const Slopes& u, double* values) const {
  const HermitePath path(qa_, qb_, u);
  int v = 0;
  for (int i = 0; i < samples_; ++i) {
    const HermiteBasis b = hermite_basis(static_cast<double>(i + 1) / (samples_ + 1));
    for (int j = 0; j < kDof; ++j) {
      values[v++] = b.h10;
      values[v++] = b.h11;
    }
  }
  RobotData data;
  for (const PlaneObstacle& o : obstacles_) {
    for (int i = 0; i < samples_; ++i) {
      const double s = static_cast<double>(i + 1) / (samples_ + 1);
      const HermiteBasis b = hermite_basis(s);
      const Vec3 w = o.normal.transpose() * tip_jacobian(model_, data, path.position(s));
      for (int j = 0; j < kDof; ++j) values[v++] = w[j] * b.h10;
      for (int j = 0; j < kDof; ++j) values[v++] = w[j] * b.h11;
    }
    const Vec3 wa = o.normal.transpose() * tip_jacobian(model_, data, qa_);
    const Vec3 wb = o.normal.transpose() * tip_jacobian(model_, data, qb_);
    for (int j = 0; j < kDof; ++j) values[v++] = wa[j];
    for (int j = 0; j < kDof; ++j) values[v++] = -wb[j];
  }
}

double PathConstraints::fine_violation(const HermitePath& path, int intervals, std::string* why) const {
  Vec3 lowest, highest;
  path.joint_range(lowest, highest);
  double worst = -kIpoptInf;
  char buf[160];
  for (int j = 0; j < kDof; ++j) {
    const double v = std::max(model_.lower[j] - lowest[j], highest[j] - model_.upper[j]);
    if (v > worst) {
      worst = v;
      if (why && v > kGeometryTolerance) {
        std::snprintf(buf, sizeof buf, "joint %d leaves its position limits by %.3g rad", j + 1, v);
        *why = buf;
      }
    }
  }
  for (std::size_t o = 0; o < obstacles_.size(); ++o)
    for (int k = 0; k <= intervals; ++k) {
      const double s = static_cast<double>(k) / intervals;
      const double v = plane_value(obstacles_[o], path.position(s), s);
      if (v > worst) {
        worst = v;
        if (why && v > kGeometryTolerance) {
          std::snprintf(buf, sizeof buf, "tool crosses obstacle plane %zu by %.3g m at s = %.4f", o + 1, v, s);
          *why = buf;
        }
      }
    }
  return worst;
}

double PathConstraints::endpoint_violation(std::string* why) const {
  double worst = -kIpoptInf;
  char buf[160];
  for (int e = 0; e < 2; ++e) {
    const Vec3& q = e == 0 ? qa_ : qb_;
    const char* name = e == 0 ? "qa" : "qb";
    for (int j = 0; j < kDof; ++j) {
      const double v = std::max(model_.lower[j] - q[j], q[j] - model_.upper[j]);
      if (v > worst) {
        worst = v;
        if (why && v > kGeometryTolerance) {
          std::snprintf(buf, sizeof buf, "%s is outside the position limits of joint %d", name, j + 1);
          *why = buf;
        }
      }
    }
    for (std::size_t o = 0; o < obstacles_.size(); ++o) {
      const double v = plane_value(obstacles_[o], q, 0.0);
      if (v > worst) {
        worst = v;
        if (why && v > kGeometryTolerance) {
          std::snprintf(buf, sizeof buf, "%s puts the tool %.3g m beyond obstacle plane %zu", name, v, o + 1);
          *why = buf;
        }
      }
    }
  }
  return worst;
}

TransferNlp::TransferNlp(SlopeObjective& objective, const PathConstraints& constraints)
    : objective_(objective), constraints_(constraints) {}

void TransferNlp::reset(const Slopes& start, const Slopes& half_width, double time_scale, int check_intervals) {
  start_ = start;
  check_intervals_ = std::max(1, check_intervals);
  half_width_ = half_width;
  time_scale_ = time_scale > 0.0 && std::isfinite(time_scale) ? time_scale : 1.0;
  cache_valid_ = false;
  best_time_ = kNoTime;
  evaluations_ = 0;
  solver_return_ = Ipopt::UNASSIGNED;
  jac_u_.resize(constraints_.jacobian_nonzeros());
}

Slopes TransferNlp::unscale(const Ipopt::Number* y) const {
  Slopes u;
  for (int i = 0; i < 6; ++i) u[i] = y[i] * half_width_[i];
  return u;
}

double TransferNlp::timed(const Slopes& u) {
  const double t = objective_.time(u);
  ++evaluations_;
  if (std::isfinite(t) && t < best_time_ &&
      constraints_.fine_violation(u, check_intervals_) <= PathConstraints::kGeometryTolerance) {
    best_time_ = t;
    best_u_ = u;
  }
  return t;
}

double TransferNlp::objective_at(const Ipopt::Number* y) {
  if (cache_valid_ && std::equal(y, y + 6, cached_y_.begin())) return cached_time_;
  std::copy(y, y + 6, cached_y_.begin());
  cached_time_ = timed(unscale(y));
  cache_valid_ = true;
  return cached_time_;
}

bool TransferNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                               IndexStyleEnum& index_style) {
  n = 6;
  m = constraints_.count();
  nnz_jac_g = constraints_.jacobian_nonzeros();
  nnz_h_lag = 0;  // limited-memory Hessian
  index_style = C_STYLE;
  return true;
}

bool TransferNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                  Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (int i = 0; i < n; ++i) {
    x_l[i] = -1.0;
    x_u[i] = 1.0;
  }
  std::copy(constraints_.lower().begin(), constraints_.lower().begin() + m, g_l);
  std::copy(constraints_.upper().begin(), constraints_.upper().begin() + m, g_u);
  return true;
}

bool TransferNlp::get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                                     Ipopt::Index, bool, Ipopt::Number*) {
  for (int i = 0; i < n; ++i) x[i] = start_[i] / half_width_[i];
  return true;
}

bool TransferNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  const ReleasedIpoptLock unlocked;
  const double t = objective_at(x);
  if (!std::isfinite(t)) return false;  // Ipopt cuts the step back
  obj_value = t / time_scale_;
  return true;
}

bool TransferNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  const ReleasedIpoptLock unlocked;
  const double t0 = objective_at(x);
  if (!std::isfinite(t0)) return false;
  Slopes y;
  std::copy(x, x + 6, y.begin());
  for (int i = 0; i < n; ++i) {
    // Forward difference, or backward when the forward point leaves the box or is infeasible.
    const double saved = y[i];
    double step = saved + kStep <= 1.0 ? kStep : -kStep;
    y[i] = saved + step;
    double t = timed(unscale(y.data()));
    if (!std::isfinite(t)) {
      step = -step;
      y[i] = saved + step;
      t = timed(unscale(y.data()));
    }
    y[i] = saved;
    if (!std::isfinite(t)) return false;
    grad_f[i] = (t - t0) / (step * time_scale_);
  }
  return true;
}

bool TransferNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  const ReleasedIpoptLock unlocked;
  constraints_.evaluate(unscale(x), g);
  return true;
}

bool TransferNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele_jac,
                             Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  const ReleasedIpoptLock unlocked;
  if (values == nullptr) {
    std::copy(constraints_.jacobian_rows().begin(), constraints_.jacobian_rows().end(), iRow);
    std::copy(constraints_.jacobian_cols().begin(), constraints_.jacobian_cols().end(), jCol);
    return true;
  }
  constraints_.jacobian(unscale(x), jac_u_.data());
  const std::vector<int>& cols = constraints_.jacobian_cols();
  for (int e = 0; e < nele_jac; ++e) values[e] = jac_u_[e] * half_width_[cols[e]];  // d/dy = d/du · w
  return true;
}

void TransferNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index, const Ipopt::Number*,
                                    const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*,
                                    const Ipopt::Number*, Ipopt::Number, const Ipopt::IpoptData*,
                                    Ipopt::IpoptCalculatedQuantities*) {
  solver_return_ = status;
}

}  // namespace robotour
