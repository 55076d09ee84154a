#pragma once
/// \file bird/bird_method.hpp
/// Bird's two estimators described once (ktc/core/method.hpp): their options as ktc.bird_equilibrium
/// and ktc.bird_shear take them (the keys are their keywords) and ktc-bird's subcommands equilibrium
/// and shear (particles is --N; m, k_B and rtol are among ktc-bird's common options, --m, --units,
/// --rtol), each with its own defaults (BirdOptions{}; BirdShearOptions{}: fewer particles, more
/// collisions), and the columns of a row and the keys of a result. Not described: ktc-bird's
/// --blocks and --equilibration (no Python keyword takes them; Python runs the library's defaults),
/// and the shear's rate, which is what is computed (Python's argument beside T, ktc-bird's --rate
/// list), not how.
#include <ktc/bird/bird.hpp>
#include <ktc/bird/chi_table.hpp>
#include <ktc/core/method.hpp>

namespace ktc {

/// What one of Bird's estimators takes from its front ends: the estimator's options (BirdOptions
/// or BirdShearOptions) and those of the χ table its rows share (rtol is ChiTableOptions::abs_tol;
/// the table's threads are the front end's --threads, not an option).
template <class EstimatorOptions>
struct BirdMethodOptions {
  EstimatorOptions estimator;
  ChiTableOptions chi_table;
};
using BirdEquilibriumMethodOptions = BirdMethodOptions<BirdOptions>;
using BirdShearMethodOptions = BirdMethodOptions<BirdShearOptions>;

/// particles, collisions, seed, m, k_B, rtol.
const Method<BirdEquilibriumMethodOptions, BirdEquilibriumResult>& bird_equilibrium_method();
/// particles, collisions, step, seed, m, k_B, rtol.
const Method<BirdShearMethodOptions, BirdShearResult>& bird_shear_method();

}  // namespace ktc
