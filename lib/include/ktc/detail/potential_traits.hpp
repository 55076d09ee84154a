#pragma once
/// \file detail/potential_traits.hpp
/// Implementation detail of ktc/potential/potential.hpp (not an interface): which optional members a kernel
/// shape or a potential type provides (f'(q)/q, a divided difference, its own φ increment).
#include <type_traits>
#include <utility>

namespace ktc::detail {

template <class S, class = void>
struct has_df_over_q : std::false_type {};
template <class S>
struct has_df_over_q<S, std::void_t<decltype(std::declval<const S&>().df_over_q(0.0))>> : std::true_type {};

template <class S, class = void>
struct has_fdiff : std::false_type {};
template <class S>
struct has_fdiff<S, std::void_t<decltype(std::declval<const S&>().fdiff_quotient(0.0, 0.0))>> : std::true_type {};

template <class P, class = void>
struct has_phi_increment : std::false_type {};
template <class P>
struct has_phi_increment<P, std::void_t<decltype(std::declval<const P&>().phi_increment(0.0, 0.0, nullptr))>>
    : std::true_type {};

/// Whether P states its own identity (`identity()`: what its results may be cached under); the
/// others are identified by their spec (name and exact parameters).
template <class P, class = void>
struct has_identity : std::false_type {};
template <class P>
struct has_identity<P, std::void_t<decltype(std::declval<const P&>().identity())>> : std::true_type {};

}  // namespace ktc::detail
