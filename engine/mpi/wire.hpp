#pragma once
// The byte layout of every MPI message robotour sends: a Writer appends, a Reader takes back in
// the same order. Doubles travel as their exact bits, so a worker solves exactly rank 0's problem
// and rank 0 stores exactly the worker's result. All ranks run the same robotour build on one
// kind of machine (rank 0 checks the version), so native byte order and sizes are used.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "solvers/collision/cell_model.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour::wire {

using Bytes = std::vector<char>;

// A message that does not decode as expected: a protocol bug or a foreign sender.
struct WireError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &v, sizeof(T));
  }
  template <class T>
  void pods(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod<std::uint64_t>(v.size());
    const std::size_t at = bytes_.size();
    bytes_.resize(at + v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(bytes_.data() + at, v.data(), v.size() * sizeof(T));
  }
  void str(const std::string& s);
  void vec3(const Vec3& v);
  // An Eigen vector of run-time size (a joint vector, slopes): its size, then its values.
  template <class V>
  void vector(const V& v) {
    pod<std::uint64_t>(static_cast<std::uint64_t>(v.size()));
    for (Eigen::Index k = 0; k < v.size(); ++k) pod<double>(v[k]);
  }
  const Bytes& bytes() const { return bytes_; }
  Bytes take() { return std::move(bytes_); }

 private:
  Bytes bytes_;
};

class Reader {
 public:
  explicit Reader(const Bytes& bytes) : at_(bytes.data()), end_(bytes.data() + bytes.size()) {}
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> pods() {
    const auto n = pod<std::uint64_t>();
    if (n > static_cast<std::uint64_t>(end_ - at_) / sizeof(T)) throw WireError("message shorter than its array length");
    std::vector<T> v(static_cast<std::size_t>(n));
    if (n) std::memcpy(v.data(), take(v.size() * sizeof(T)), v.size() * sizeof(T));
    return v;
  }
  std::string str();
  Vec3 vec3();
  template <class V>
  V vector() {
    const auto n = pod<std::uint64_t>();
    if (n > static_cast<std::uint64_t>(V::MaxSizeAtCompileTime)) throw WireError("vector longer than its type holds");
    V v(static_cast<Eigen::Index>(n));
    for (Eigen::Index k = 0; k < v.size(); ++k) v[k] = pod<double>();
    return v;
  }
  bool at_end() const { return at_ == end_; }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - at_); }

 private:
  const char* take(std::size_t n);
  const char* at_;
  const char* end_;
};

// Every TransferResult field, as its field table (solvers/transfer/transfer_fields.hpp) lists them.
void put(Writer& w, const TransferResult& r);
TransferResult get_transfer_result(Reader& r);

// The robot as the transfer solver uses it. Receivers compare the fingerprints to catch a field
// this serialiser does not know.
void put(Writer& w, const RobotModel& m);
RobotModel get_robot_model(Reader& r);

void put(Writer& w, const CellModel& cell);
// A robot cell travels with the pairs its allowed-collision matrix left, so the receiver builds
// the same collision model without sampling the matrix again.
CellModel get_cell(Reader& r, const RobotModel& model);

void put(Writer& w, const TransferSettings& s);
TransferSettings get_transfer_settings(Reader& r);

void put(Writer& w, const TourProblem& p);
TourProblem get_tour_problem(Reader& r);

// Plain fields only: the stop flag and the exchange are the receiver's own.
void put(Writer& w, const GaSettings& s);
GaSettings get_ga_settings(Reader& r);

void put(Writer& w, const std::vector<Tour>& tours);
std::vector<Tour> get_tours(Reader& r);

void put(Writer& w, const std::vector<Genome>& genomes);
std::vector<Genome> get_genomes(Reader& r);

}  // namespace robotour::wire
