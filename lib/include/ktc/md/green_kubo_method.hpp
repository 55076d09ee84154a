#pragma once
/// \file md/green_kubo_method.hpp
/// Green–Kubo described once (ktc/core/method.hpp): the options ktc-md-transport green-kubo and
/// ktc.green_kubo take beyond the state point, and the columns of its result, in the order the app
/// prints them and under the names Python returns them.
#include <ktc/core/method.hpp>
#include <ktc/md/green_kubo.hpp>

namespace ktc {

const Method<GreenKuboOptions, GreenKuboResult>& green_kubo_method();

}  // namespace ktc
