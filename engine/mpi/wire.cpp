#include "engine/mpi/wire.hpp"

#include <memory>
#include <stdexcept>
#include <utility>
#include <variant>

#include "solvers/tour/ga/ga_fields.hpp"
#include "solvers/tour/ga/ga_island.hpp"
#include "solvers/transfer/aggregate_arity.hpp"
#include "solvers/transfer/transfer_fields.hpp"

namespace robotour::wire {

namespace {

// The fields of every record that travels, listed once: `Fields<T>::each(record, f)` calls f on
// each member, and the same list serves writing (const record) and reading (mutable record).
// A new member must be added to its list; these member counts (aggregate_arity, which a member
// hidden in padding cannot slip past, unlike a size) make the build fail until it is (then update
// the count). TransferResult and GaSettings follow their field tables (transfer_fields.hpp,
// ga_fields.hpp), whose own static_asserts (aggregate_arity) catch a missing member.
// TransferSettings travels as raw bytes, which carries new plain fields along.
// TourProblem::sparse does not travel (its unlisted-pair function points into the sender's
// memory): put() refuses a sparse problem, and solve_tour_on_cluster keeps those on rank 0.
static_assert(aggregate_arity<TourProblem>() == 5, "TourProblem changed: update Fields<TourProblem>");
static_assert(aggregate_arity<Tour>() == 3, "Tour changed: update Fields<Tour>");
static_assert(aggregate_arity<Genome>() == 2, "Genome changed: update Fields<Genome>");
static_assert(aggregate_arity<PlaneObstacle>() == 3, "PlaneObstacle changed: update Fields<PlaneObstacle>");
static_assert(std::is_trivially_copyable_v<TransferSettings>);
static_assert(std::is_trivially_copyable_v<CollisionPair>);
static_assert(std::variant_size_v<Shape> == 4, "Shape changed: update write/read(Shape)");
// The cell's records by member count (aggregate_arity), which a member hidden in padding cannot
// slip past.
static_assert(aggregate_arity<Cell>() == 4 && aggregate_arity<CollisionSettings>() == 5 &&
                  aggregate_arity<LinkShape>() == 4 && aggregate_arity<CellObstacle>() == 3 &&
                  aggregate_arity<TriangleMesh>() == 4 && aggregate_arity<Pose>() == 2 && aggregate_arity<Box>() == 1 &&
                  aggregate_arity<Cylinder>() == 2 && aggregate_arity<Sphere>() == 1,
              "a robot cell record changed: update its Fields<> below");

template <class T>
struct Fields;  // no list: the value travels as its bytes (trivially copyable types only)

template <class T>
concept HasFields = requires { sizeof(Fields<T>); };

template <>
struct Fields<TransferResult> {
  template <class R, class F>
  static void each(R& r, F&& f) {
    for_each_transfer_field([&](const auto& field) { f(r.*field.member); });
  }
};

template <>
struct Fields<PlaneObstacle> {
  template <class R, class F>
  static void each(R& o, F&& f) {
    f(o.point);
    f(o.normal);
    f(o.clearance);
  }
};

template <>
struct Fields<JointModel> {
  template <class R, class F>
  static void each(R& j, F&& f) {
    f(j.name);
    f(j.rotation);
    f(j.origin);
    f(j.axis);
    f(j.link.mass);
    f(j.link.com);
    f(j.link.inertia);
  }
};

// Receivers compare fingerprints, which catches a RobotModel member missing here.
template <>
struct Fields<RobotModel> {
  template <class R, class F>
  static void each(R& m, F&& f) {
    f(m.name);
    f(m.joints);
    f(m.tip);
    f(m.guarded_points);
    f(m.gravity);
    f(m.torque_limits);
    f(m.velocity_limits);
    f(m.lower);
    f(m.upper);
    f(m.viscous);
    f(m.coulomb);
    f(m.payload);
  }
};

template <>
struct Fields<TourProblem> {
  template <class R, class F>
  static void each(R& p, F&& f) {
    f(p.cost);
    f(p.cluster);
    f(p.closed);
    f(p.start_cluster);
  }
};

// Every setting of its field table (ga_fields.hpp), of job and code scope alike; not the members
// kGaProcessLocalMembers lists (the stop flag, the progress callback, the exchange), which point
// into the sender's memory.
template <>
struct Fields<GaSettings> {
  template <class R, class F>
  static void each(R& s, F&& f) {
    for_each_ga_setting_field([&](const auto& field) { f(s.*field.member); });
  }
};

template <>
struct Fields<Tour> {
  template <class R, class F>
  static void each(R& t, F&& f) {
    f(t.order);
    f(t.nodes);
    f(t.cost);
  }
};

template <>
struct Fields<Genome> {
  template <class R, class F>
  static void each(R& g, F&& f) {
    f(g.tour);
    f(g.cost);
  }
};

template <>
struct Fields<Pose> {
  template <class R, class F>
  static void each(R& p, F&& f) {
    f(p.rotation);
    f(p.translation);
  }
};

template <>
struct Fields<Box> {
  template <class R, class F>
  static void each(R& b, F&& f) {
    f(b.size);
  }
};

template <>
struct Fields<Cylinder> {
  template <class R, class F>
  static void each(R& c, F&& f) {
    f(c.radius);
    f(c.length);
  }
};

template <>
struct Fields<Sphere> {
  template <class R, class F>
  static void each(R& s, F&& f) {
    f(s.radius);
  }
};

template <>
struct Fields<CellObstacle> {
  template <class R, class F>
  static void each(R& o, F&& f) {
    f(o.name);
    f(o.shape);
    f(o.pose);
  }
};

template <>
struct Fields<LinkShape> {
  template <class R, class F>
  static void each(R& l, F&& f) {
    f(l.link);
    f(l.body);
    f(l.shape);
    f(l.pose);
  }
};

template <>
struct Fields<CollisionSettings> {
  template <class R, class F>
  static void each(R& s, F&& f) {
    f(s.enabled);
    f(s.self);
    f(s.clearance);
    f(s.allow);
    f(s.detour_samples);
  }
};

template <>
struct Fields<Cell> {
  template <class R, class F>
  static void each(R& c, F&& f) {
    f(c.planes);
    f(c.obstacles);
    f(c.links);
    f(c.settings);
  }
};

template <>
struct Fields<TriangleMesh> {
  template <class R, class F>
  static void each(R& m, F&& f) {
    f(m.vertices);
    f(m.triangles);
    f(m.closed);
    f(m.source);
  }
};

// write/read: one overload per kind of member; records with a field list recurse into it.
template <class T>
void write(Writer& w, const T& v);
template <class T>
void read(Reader& r, T& v);

void write(Writer& w, const std::string& s) { w.str(s); }
void read(Reader& r, std::string& s) { s = r.str(); }

void write(Writer& w, const Vec3& v) { w.vec3(v); }
void read(Reader& r, Vec3& v) { v = r.vec3(); }

// Joint vectors and slopes (run-time size, fixed capacity).
template <int kCapacity>
void write(Writer& w, const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kCapacity, 1>& v) {
  w.vector(v);
}
template <int kCapacity>
void read(Reader& r, Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kCapacity, 1>& v) {
  v = r.vector<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kCapacity, 1>>();
}

void write(Writer& w, const Mat3& m) {
  for (int i = 0; i < 9; ++i) w.pod(m.data()[i]);
}
void read(Reader& r, Mat3& m) {
  for (int i = 0; i < 9; ++i) m.data()[i] = r.pod<double>();
}

void write(Writer& w, const Eigen::MatrixXd& m) {
  w.pod<std::int64_t>(m.rows());
  w.pod<std::int64_t>(m.cols());
  w.pods(std::vector<double>(m.data(), m.data() + m.size()));
}
void read(Reader& r, Eigen::MatrixXd& m) {
  const auto rows = r.pod<std::int64_t>(), cols = r.pod<std::int64_t>();
  const std::vector<double> data = r.pods<double>();
  if (rows < 0 || cols < 0 || static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) != data.size())
    throw WireError("matrix size does not match its data");
  m = Eigen::Map<const Eigen::MatrixXd>(data.data(), rows, cols);
}

template <class A, class B>
void write(Writer& w, const std::pair<A, B>& p) {
  write(w, p.first);
  write(w, p.second);
}
template <class A, class B>
void read(Reader& r, std::pair<A, B>& p) {
  read(r, p.first);
  read(r, p.second);
}

// A shape: its alternative's index, then the alternative (a mesh by value).
void write(Writer& w, const Shape& s);
void read(Reader& r, Shape& s);

template <class T>
void write(Writer& w, const std::vector<T>& v) {
  if constexpr (std::is_trivially_copyable_v<T>) {
    w.pods(v);
  } else {
    w.pod<std::uint64_t>(v.size());
    for (const T& item : v) write(w, item);
  }
}
template <class T>
void read(Reader& r, std::vector<T>& v) {
  if constexpr (std::is_trivially_copyable_v<T>) {
    v = r.pods<T>();
  } else {
    const auto n = r.pod<std::uint64_t>();
    // Every record takes at least one byte, so a count beyond what is left is a damaged message.
    if (n > r.remaining()) throw WireError("message shorter than its list length");
    v.assign(static_cast<std::size_t>(n), T{});
    for (T& item : v) read(r, item);
  }
}

template <class T>
void write(Writer& w, const T& v) {
  if constexpr (HasFields<T>)
    Fields<T>::each(v, [&](const auto& member) { write(w, member); });
  else
    w.pod(v);
}
template <class T>
void read(Reader& r, T& v) {
  if constexpr (HasFields<T>)
    Fields<T>::each(v, [&](auto& member) { read(r, member); });
  else
    v = r.pod<T>();
}

template <class T>
T read_as(Reader& r) {
  T v{};
  read(r, v);
  return v;
}

void write(Writer& w, const Shape& s) {
  w.pod<std::uint8_t>(static_cast<std::uint8_t>(s.index()));
  std::visit(
      [&](const auto& alternative) {
        using A = std::decay_t<decltype(alternative)>;
        if constexpr (std::is_same_v<A, std::shared_ptr<const TriangleMesh>>) write(w, *alternative);
        else write(w, alternative);
      },
      s);
}
void read(Reader& r, Shape& s) {
  switch (r.pod<std::uint8_t>()) {
    case 0: s = read_as<Box>(r); break;
    case 1: s = read_as<Cylinder>(r); break;
    case 2: s = read_as<Sphere>(r); break;
    case 3: s = std::make_shared<const TriangleMesh>(read_as<TriangleMesh>(r)); break;
    default: throw WireError("unknown shape kind");
  }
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

void put(Writer& w, const TransferResult& r) { write(w, r); }
TransferResult get_transfer_result(Reader& r) { return read_as<TransferResult>(r); }

void put(Writer& w, const RobotModel& m) { write(w, m); }
RobotModel get_robot_model(Reader& r) { return read_as<RobotModel>(r); }

void put(Writer& w, const CellModel& cell) {
  write(w, cell.planes);
  w.pod<std::uint8_t>(cell.checks_collision() ? 1 : 0);
  if (!cell.checks_collision()) return;
  // The cell and the pairs its allowed-collision matrix left: the receiver builds the same
  // collision model without sampling the matrix again (receivers compare cache contexts).
  const CollisionModel& c = *cell.collision;
  write(w, c.cell());
  std::vector<CollisionPair> pairs = c.pairs();
  write(w, pairs);
}
CellModel get_cell(Reader& r, const RobotModel& model) {
  CellModel out{read_as<std::vector<PlaneObstacle>>(r), nullptr};
  if (r.pod<std::uint8_t>() == 0) return out;
  const Cell cell = read_as<Cell>(r);
  const std::vector<CollisionPair> pairs = read_as<std::vector<CollisionPair>>(r);
  try {
    out.collision = std::make_shared<const CollisionModel>(model, cell, pairs);
  } catch (const std::invalid_argument& e) {
    throw WireError(std::string("the robot cell arrived unusable: ") + e.what());
  }
  return out;
}

void put(Writer& w, const TransferSettings& s) { w.pod(s); }
TransferSettings get_transfer_settings(Reader& r) { return r.pod<TransferSettings>(); }

void put(Writer& w, const TourProblem& p) {
  if (p.sparse) throw std::logic_error("wire: a sparse TourProblem cannot be sent to another rank");
  write(w, p);
}
TourProblem get_tour_problem(Reader& r) { return read_as<TourProblem>(r); }

void put(Writer& w, const GaSettings& s) { write(w, s); }
GaSettings get_ga_settings(Reader& r) { return read_as<GaSettings>(r); }

void put(Writer& w, const std::vector<Tour>& tours) { write(w, tours); }
std::vector<Tour> get_tours(Reader& r) { return read_as<std::vector<Tour>>(r); }

void put(Writer& w, const std::vector<Genome>& genomes) { write(w, genomes); }
std::vector<Genome> get_genomes(Reader& r) { return read_as<std::vector<Genome>>(r); }

}  // namespace robotour::wire
