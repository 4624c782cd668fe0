#include "fit/record_errors.hpp"

#include <filesystem>
#include <fmt/format.h>

namespace dermadyn::fit {

LabCurve with_record_error(const LabCurve& curve, RecordErrorKind kind, double e) {
  LabCurve c = curve;
  for (std::size_t i = 0; i < c.stretch.size(); ++i) {
    const double lambda = curve.stretch[i];
    switch (kind) {
    case RecordErrorKind::stretch_scale:
      c.stretch[i] = i == 0 ? 1.0 : lambda * (1.0 + e);
      break;
    case RecordErrorKind::extension_scale:
      c.stretch[i] = 1.0 + (lambda - 1.0) * (1.0 + e);
      break;
    case RecordErrorKind::stress_scale:
      c.true_stress_MPa[i] *= 1.0 + e;
      continue;
    }
    c.true_stress_MPa[i] *= c.stretch[i] / lambda;
  }
  return c;
}

std::vector<SystematicError> record_systematic_errors(const material::Material& law,
                                                      const std::vector<LabCurve>& curves) {
  std::size_t total = 0;
  for (const LabCurve& c : curves) {
    total += c.time_ms.size();
  }
  constexpr double h = 1e-4;
  std::vector<SystematicError> out;
  std::size_t offset = 0;
  for (const LabCurve& c : curves) {
    const std::string name = std::filesystem::path(c.path).stem().string();
    const std::pair<RecordErrorKind, double> declared[] = {
        {RecordErrorKind::stretch_scale, c.errors.stretch_scale_sd},
        {RecordErrorKind::extension_scale, c.errors.extension_scale_sd},
        {RecordErrorKind::stress_scale, c.errors.stress_scale_sd}};
    for (const auto& [kind, sd] : declared) {
      if (!(sd > 0.0)) {
        continue;
      }
      const LabCurve up = with_record_error(c, kind, h);
      const LabCurve down = with_record_error(c, kind, -h);
      const std::vector<double> model_up = replay(law, up);
      const std::vector<double> model_down = replay(law, down);
      SystematicError e{
          fmt::format("{}: {} ({:.3g} %)", name,
                      kind == RecordErrorKind::stress_scale ? "section" : "gauge length",
                      100.0 * sd),
          std::vector<double>(total, 0.0)};
      for (std::size_t i = 0; i < c.time_ms.size(); ++i) {
        const bool followed = i < model_up.size() && i < model_down.size();
        const double r_up = (followed ? model_up[i] : 0.0) - up.true_stress_MPa[i];
        const double r_down = (followed ? model_down[i] : 0.0) - down.true_stress_MPa[i];
        e.residual_step[offset + i] = sd * (r_up - r_down) / (2.0 * h);
      }
      out.push_back(std::move(e));
    }
    offset += c.time_ms.size();
  }
  return out;
}

} // namespace dermadyn::fit
