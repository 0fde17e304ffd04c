#pragma once
// Test helpers over the TransferResult field table: results with every field distinct, and a
// field-by-field comparison. Both iterate the table, so a field added to it is covered at once.
#include <bit>
#include <cstdint>
#include <string>
#include <type_traits>

#include "solvers/transfer/transfer_fields.hpp"

namespace robotour::test_support {

template <class>
inline constexpr bool kUnhandledTestKind = false;

// Every field of result `seed` gets a value no other field of any result has: numbers from one
// running counter (never a default such as 0 or 1), a status other than the default, a message
// with non-ASCII text. Filled through the table, so a field added to it is covered here too.
inline TransferResult distinct_result(int seed) {
  TransferResult r;
  double counter = 1000.0 * seed + 0.125;
  auto next = [&] { return counter += 1.0 / 3.0; };
  for_each_transfer_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    T& v = r.*field.member;
    if constexpr (std::is_same_v<T, double>)
      v = next();
    else if constexpr (std::is_same_v<T, int>)
      v = static_cast<int>(next() * 3);
    else if constexpr (std::is_same_v<T, TransferSlopes>) {
      v = TransferSlopes::Zero(6);  // a 3-joint arm's six slopes
      for (double& x : v) x = -next();
    } else if constexpr (std::is_same_v<T, JointVec>) {
      v = JointVec::Zero(3);  // a 3-joint arm's configuration
      for (double& x : v) x = -next();
    }
    else if constexpr (std::is_same_v<T, TransferStatus>)
      v = kAllTransferStatuses[static_cast<std::size_t>(seed) % 2 == 0 ? 2 : 4];  // fallback / degenerate
    else if constexpr (std::is_same_v<T, std::string>)
      v = "result " + std::to_string(seed) + ": ü, \"quoted\", line\nbreak";
    else
      static_assert(kUnhandledTestKind<T>, "distinct_result: a field of a new kind");
  });
  return r;
}

// Field by field, doubles by bit pattern (so +inf and −0.0 must survive exactly); names the
// first field that differs.
inline std::string first_difference(const TransferResult& a, const TransferResult& b) {
  std::string diff;
  for_each_transfer_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    const T& x = a.*field.member;
    const T& y = b.*field.member;
    bool same;
    if constexpr (std::is_same_v<T, double>)
      same = std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
    else if constexpr (std::is_same_v<T, TransferSlopes> || std::is_same_v<T, JointVec>)
      same = x.size() == y.size() && x == y;
    else
      same = x == y;
    if (!same && diff.empty()) diff = field.name;
  });
  return diff;
}

}  // namespace robotour::test_support
