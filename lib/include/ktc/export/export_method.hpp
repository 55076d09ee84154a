#pragma once
/// \file export/export_method.hpp
/// The exports described once (ktc/core/method.hpp): the options ktc-export and ktc.export take
/// beyond the format, the potential (or mixture), the temperatures, the units and the output, and
/// the columns of the fits' report (ktc-export's table with --output; Python returns the fits as
/// dicts). The formats are the library's registry (export_formats()).
///
/// The Sonine `order` (converged = 0, the default default_export_order, or 1 … max_sonine_order)
/// is not among the options: the apps read it as a word or a number (app::parse_sonine_order),
/// Python's converter as "converged" or an integer, which no OptionKind says.
#include <ktc/core/method.hpp>
#include <ktc/export/export.hpp>

namespace ktc {

/// The options of an export: the Sonine order's, the collision integrals' and the fits'.
struct ExportMethodOptions {
  ExportMethodOptions() { sonine.order = default_export_order; }
  SonineOrderOptions sonine;
  CollisionOptions collision;
  ExportOptions fit;
};

/// One row of the fits' report: a fit and the tolerance it was held to.
struct ExportReportRow {
  const FitReport* fit = nullptr;
  double tolerance = 0;  ///< ExportOptions::rel_tol
};

const Method<ExportMethodOptions, ExportReportRow>& export_method();

}  // namespace ktc
