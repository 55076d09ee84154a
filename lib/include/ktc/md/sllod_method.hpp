#pragma once
/// \file md/sllod_method.hpp
/// SLLOD described once (ktc/core/method.hpp): the option ktc-md-transport shear and
/// ktc.sllod_shear take beyond the state point, the rate and the thermostat, and the columns of one
/// run's result. Not a state-point method (ktc/methods.hpp): a row per (state point, rate),
/// and the zero-rate fit's rows.
#include <ktc/core/method.hpp>
#include <ktc/md/sllod.hpp>

namespace ktc {

const Method<SllodOptions, SllodResult>& sllod_method();

}  // namespace ktc
