#pragma once
/// \file bird/bird_method.hpp
/// Bird's two estimators described once (ktc/core/method.hpp): the columns of a row of ktc-bird
/// equilibrium / shear and the keys of ktc.bird_equilibrium / ktc.bird_shear. Their options (N,
/// collisions, seed, blocks; shear's step) are the apps' and Python's by hand: ktc-bird takes them
/// once for both subcommands, with each estimator's own defaults (BirdOptions{}, BirdShearOptions{}).
#include <ktc/bird/bird.hpp>
#include <ktc/core/method.hpp>

namespace ktc {

const Method<BirdOptions, BirdEquilibriumResult>& bird_equilibrium_method();
const Method<BirdShearOptions, BirdShearResult>& bird_shear_method();

}  // namespace ktc
