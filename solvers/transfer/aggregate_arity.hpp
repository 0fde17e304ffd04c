#pragma once
// aggregate_arity<T>(): the number of members of an aggregate struct, found at compile time by
// brace-initialising T from ever more "convert-to-anything" stand-in arguments until it stops working.
// The field tables (transfer_fields.hpp) static_assert against it, so a member added to a struct
// but not to its table is a compile error rather than a silently dropped field. Unlike a sizeof
// check it also catches a member that happens to fit into padding.
#include <cstddef>
#include <utility>

namespace robotour {

namespace detail {

// Converts to any member type; only ever used in unevaluated requires-expressions.
struct AnyMember {
  template <class T>
  constexpr operator T() const noexcept;  // NOLINT: implicit on purpose
};

template <class T, std::size_t... I>
constexpr bool brace_initializable(std::index_sequence<I...>) {
  return requires { T{(static_cast<void>(I), AnyMember{})...}; };
}

}  // namespace detail

// Members of T (an aggregate without base classes). A member of class type converts from the
// stand-in argument as a whole, so std::array and Eigen members count once (no brace elision).
template <class T, std::size_t N = 0>
constexpr std::size_t aggregate_arity() {
  if constexpr (detail::brace_initializable<T>(std::make_index_sequence<N + 1>{}))
    return aggregate_arity<T, N + 1>();
  else
    return N;
}

}  // namespace robotour
