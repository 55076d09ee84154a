#pragma once
/// \file md/green_kubo_method.hpp
/// Green–Kubo described once (ktc/md/state_point_method.hpp): the options ktc-md-transport
/// green-kubo and ktc.green_kubo take beyond the state point, the columns of its result (in the
/// order the app prints them, under the names Python returns them), the call and its engines.
#include <ktc/md/green_kubo.hpp>
#include <ktc/md/state_point_method.hpp>

namespace ktc {

const StatePointMethod<GreenKuboOptions, GreenKuboResult>& green_kubo_method();

}  // namespace ktc
