#pragma once
/// \file md/heat_flow_method.hpp
/// The heat flow described once (ktc/md/state_point_method.hpp): the options ktc-md-transport heat
/// and ktc.heat_flow take beyond the state point, the columns of its result, the call and its
/// engines.
#include <ktc/md/heat_flow.hpp>
#include <ktc/md/state_point_method.hpp>

namespace ktc {

const StatePointMethod<HeatFlowOptions, HeatFlowResult>& heat_flow_method();

}  // namespace ktc
