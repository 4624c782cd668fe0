#pragma once
/// @file record_errors.hpp
/// The errors a record carries whole (its data::RecordScaleErrors: a gauge length or a section
/// measured once) as the residuals' first-order change, for the linearised intervals
/// (uncertainty.hpp): GUM's type-B evaluation (JCGM 100:2008 sec. 4.3, 5.1.2), each error
/// independent of the others and of the noise.

#include "fit/lab_curve.hpp"
#include "fit/uncertainty.hpp"
#include "material/material.hpp"

#include <vector>

namespace dermadyn::fit {

/// `curve` as it would read with error e of `kind` (lambda (1 + e), 1 + (lambda - 1)(1 + e),
/// or stress (1 + e)). Under a stretch error the stress is F lambda / A0 as read, so it scales
/// with the stretch (the first point stays at stretch 1).
enum class RecordErrorKind { stretch_scale, extension_scale, stress_scale };
[[nodiscard]] LabCurve with_record_error(const LabCurve& curve, RecordErrorKind kind, double e);

/// One SystematicError per declared error of each curve (the curves in the order of the
/// problem's residuals, model - data): dr/de by central differences of e = +-1e-4 through
/// `law`'s replay, times the error's SD, at the curve's own points and 0 elsewhere.
[[nodiscard]] std::vector<SystematicError>
record_systematic_errors(const material::Material& law, const std::vector<LabCurve>& curves);

} // namespace dermadyn::fit
