#pragma once
/// \file md/green_kubo_binary_method.hpp
/// The binary mixture by Green–Kubo described once (ktc/core/method.hpp): Green–Kubo's options
/// (green_kubo_binary takes GreenKuboOptions) and the columns of one result, those per species as
/// templates (x_NAME, D_NAME with D_NAME_error beside it) that binary_columns expands for the
/// species' names — `ktc-md-transport binary` prints them, ktc.green_kubo_binary returns them.
#include <ktc/core/method.hpp>
#include <ktc/md/green_kubo.hpp>
#include <ktc/md/green_kubo_binary.hpp>

namespace ktc {

/// What a column's getter reads: the result, and the species (0 or 1) of a per-species column.
struct BinaryColumnCell {
  const BinaryGreenKuboResult* result = nullptr;
  int species = 0;
};

const Method<GreenKuboOptions, BinaryColumnCell>& green_kubo_binary_method();

}  // namespace ktc
