#include "engine/mpi/wire.hpp"

namespace robotour::wire {

namespace {

// A new field in one of these types must be added to its put/get pair below; these sizes make the
// build fail until it is (then update the size).
static_assert(sizeof(TransferResult) == 160, "TransferResult changed: update wire::put/get_transfer_result");
static_assert(sizeof(TourProblem) == 56, "TourProblem changed: update wire::put/get_tour_problem");
static_assert(sizeof(Tour) == 56, "Tour changed: update wire::put/get_tours");
static_assert(sizeof(Genome) == 32, "Genome changed: update wire::put/get_genomes");
static_assert(sizeof(PlaneObstacle) == 56, "PlaneObstacle changed: update wire::put/get_obstacles");
// TransferSettings travels as raw bytes, which carries new plain fields along. GaSettings holds a
// callback, so its plain fields are listed in ga_plain_fields (the size check catches a new one).
static_assert(std::is_trivially_copyable_v<TransferSettings>);
static_assert(sizeof(GaSettings) == 104, "GaSettings changed: update ga_plain_fields");

// Applies f to every GaSettings field that means the same on another rank (not the stop flag,
// the progress callback or the exchange, which point into the sender's memory).
template <class Settings, class F>
void ga_plain_fields(Settings& s, F&& f) {
  f(s.islands);
  f(s.population);
  f(s.generations);
  f(s.stall_generations);
  f(s.migration_interval);
  f(s.migrants);
  f(s.time_limit);
  f(s.seed);
  f(s.children);
  f(s.exact_max_clusters);
  f(s.target_cost);
}

}  // namespace

void Writer::str(const std::string& s) {
  pod<std::uint64_t>(s.size());
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

void Writer::vec3(const Vec3& v) {
  for (int k = 0; k < 3; ++k) pod(v[k]);
}

const char* Reader::take(std::size_t n) {
  if (n > static_cast<std::size_t>(end_ - at_)) throw WireError("message ends early");
  const char* p = at_;
  at_ += n;
  return p;
}

std::string Reader::str() {
  const auto n = pod<std::uint64_t>();
  if (n > static_cast<std::uint64_t>(end_ - at_)) throw WireError("message shorter than its string length");
  const char* p = take(static_cast<std::size_t>(n));
  return std::string(p, p + n);
}

Vec3 Reader::vec3() {
  Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = pod<double>();
  return v;
}

void put(Writer& w, const TransferResult& r) {
  w.pod(r.time);
  w.pod(r.straight_time);
  w.pod(r.slopes);
  w.pod(r.status);
  w.pod(r.iterations);
  w.pod(r.evaluations);
  w.pod(r.solve_seconds);
  w.pod(r.path_length);
  w.pod(r.angular_travel);
  w.pod(r.alpha);
  w.pod(r.max_torque_ratio);
  w.pod(r.max_velocity_ratio);
  w.str(r.message);
}

TransferResult get_transfer_result(Reader& r) {
  TransferResult t;
  t.time = r.pod<double>();
  t.straight_time = r.pod<double>();
  t.slopes = r.pod<std::array<double, 6>>();
  t.status = r.pod<TransferStatus>();
  t.iterations = r.pod<int>();
  t.evaluations = r.pod<int>();
  t.solve_seconds = r.pod<double>();
  t.path_length = r.pod<double>();
  t.angular_travel = r.pod<double>();
  t.alpha = r.pod<double>();
  t.max_torque_ratio = r.pod<double>();
  t.max_velocity_ratio = r.pod<double>();
  t.message = r.str();
  return t;
}

namespace {

void put_mat3(Writer& w, const Mat3& m) {
  for (int i = 0; i < 9; ++i) w.pod(m.data()[i]);
}

Mat3 get_mat3(Reader& r) {
  Mat3 m;
  for (int i = 0; i < 9; ++i) m.data()[i] = r.pod<double>();
  return m;
}

}  // namespace

void put(Writer& w, const RobotModel& m) {
  w.str(m.name);
  for (const JointModel& j : m.joints) {
    w.str(j.name);
    put_mat3(w, j.rotation);
    w.vec3(j.origin);
    w.vec3(j.axis);
    w.pod(j.link.mass);
    w.vec3(j.link.com);
    put_mat3(w, j.link.inertia);
  }
  for (const Vec3* v : {&m.tip, &m.gravity, &m.torque_limits, &m.velocity_limits, &m.lower, &m.upper, &m.viscous, &m.coulomb})
    w.vec3(*v);
  w.pod(m.payload);
}

RobotModel get_robot_model(Reader& r) {
  RobotModel m;
  m.name = r.str();
  for (JointModel& j : m.joints) {
    j.name = r.str();
    j.rotation = get_mat3(r);
    j.origin = r.vec3();
    j.axis = r.vec3();
    j.link.mass = r.pod<double>();
    j.link.com = r.vec3();
    j.link.inertia = get_mat3(r);
  }
  for (Vec3* v : {&m.tip, &m.gravity, &m.torque_limits, &m.velocity_limits, &m.lower, &m.upper, &m.viscous, &m.coulomb})
    *v = r.vec3();
  m.payload = r.pod<double>();
  return m;
}

void put(Writer& w, const std::vector<PlaneObstacle>& obstacles) {
  w.pod<std::uint64_t>(obstacles.size());
  for (const PlaneObstacle& o : obstacles) {
    w.vec3(o.point);
    w.vec3(o.normal);
    w.pod(o.clearance);
  }
}

std::vector<PlaneObstacle> get_obstacles(Reader& r) {
  const auto n = r.pod<std::uint64_t>();
  std::vector<PlaneObstacle> out;
  for (std::uint64_t k = 0; k < n; ++k) {
    PlaneObstacle o;
    o.point = r.vec3();
    o.normal = r.vec3();
    o.clearance = r.pod<double>();
    out.push_back(o);
  }
  return out;
}

void put(Writer& w, const TransferSettings& s) { w.pod(s); }
TransferSettings get_transfer_settings(Reader& r) { return r.pod<TransferSettings>(); }

void put(Writer& w, const TourProblem& p) {
  w.pod<std::int64_t>(p.cost.rows());
  w.pod<std::int64_t>(p.cost.cols());
  w.pods(std::vector<double>(p.cost.data(), p.cost.data() + p.cost.size()));
  w.pods(p.cluster);
  w.pod(p.closed);
  w.pod(p.start_cluster);
}

TourProblem get_tour_problem(Reader& r) {
  TourProblem p;
  const auto rows = r.pod<std::int64_t>(), cols = r.pod<std::int64_t>();
  const std::vector<double> cost = r.pods<double>();
  if (rows < 0 || cols < 0 || static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) != cost.size())
    throw WireError("tour problem: matrix size does not match its data");
  p.cost = Eigen::Map<const Eigen::MatrixXd>(cost.data(), rows, cols);
  p.cluster = r.pods<int>();
  p.closed = r.pod<bool>();
  p.start_cluster = r.pod<int>();
  return p;
}

void put(Writer& w, const GaSettings& s) {
  ga_plain_fields(s, [&](const auto& v) { w.pod(v); });
}

GaSettings get_ga_settings(Reader& r) {
  GaSettings s;
  ga_plain_fields(s, [&](auto& v) { v = r.pod<std::remove_reference_t<decltype(v)>>(); });
  return s;
}

void put(Writer& w, const std::vector<Tour>& tours) {
  w.pod<std::uint64_t>(tours.size());
  for (const Tour& t : tours) {
    w.pods(t.order);
    w.pods(t.nodes);
    w.pod(t.cost);
  }
}

std::vector<Tour> get_tours(Reader& r) {
  const auto n = r.pod<std::uint64_t>();
  std::vector<Tour> out;
  for (std::uint64_t k = 0; k < n; ++k) {
    Tour t;
    t.order = r.pods<int>();
    t.nodes = r.pods<int>();
    t.cost = r.pod<double>();
    out.push_back(std::move(t));
  }
  return out;
}

void put(Writer& w, const std::vector<Genome>& genomes) {
  w.pod<std::uint64_t>(genomes.size());
  for (const Genome& g : genomes) {
    w.pods(g.tour);
    w.pod(g.cost);
  }
}

std::vector<Genome> get_genomes(Reader& r) {
  const auto n = r.pod<std::uint64_t>();
  std::vector<Genome> out;
  for (std::uint64_t k = 0; k < n; ++k) {
    Genome g;
    g.tour = r.pods<int>();
    g.cost = r.pod<double>();
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace robotour::wire
