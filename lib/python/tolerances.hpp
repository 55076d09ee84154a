#pragma once
// Python's two tolerance keywords and the C++ names they stand for, written once (docs/design.md,
// "Names"): `rtol` is an accuracy tolerance, C++ `rel_tol` (here CollisionOptions::rel_tol);
// `tol` is the agreement of successive Sonine orders, C++ `order_tol` (SonineOrderOptions).
#include <ktc/dilute/collision.hpp>
#include <ktc/dilute/sonine_transport.hpp>

namespace ktcpy {

/// The collision-integral options of Python's rtol, m, k_B, max_evaluations and threads.
inline ktc::CollisionOptions collision_options(double rtol, double mass, double boltzmann, long max_evaluations,
                                               int threads = 1) {
  ktc::CollisionOptions o;
  o.rel_tol = rtol, o.mass = mass, o.boltzmann = boltzmann, o.max_evaluations = max_evaluations, o.threads = threads;
  return o;
}

/// The Sonine order of Python's order and tol (max_order: the library's unless given).
inline ktc::SonineOrderOptions order_options(int order, double tol, int max_order = ktc::SonineOrderOptions{}.max_order) {
  ktc::SonineOrderOptions so;
  so.order = order, so.order_tol = tol, so.max_order = max_order;
  return so;
}

}  // namespace ktcpy
