#pragma once
/// \file md/eos_method.hpp
/// The EOS by MD described once (ktc/core/method.hpp): the option ktc-eos and ktc.md_eos take
/// beyond the state point, the integrator and the ensemble, and the columns of one run's result.
#include <ktc/core/method.hpp>
#include <ktc/md/eos.hpp>

namespace ktc {

const Method<EosOptions, EosResult>& eos_method();

}  // namespace ktc
