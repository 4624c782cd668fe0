/// dermadyn risk — the probability of open skin injury for an impact, from the merged risk
/// function a study's report wrote (risk.yaml; study/risk.hpp), with its 95 % interval and the
/// velocities for 10, 50 and 90 % risk; `--table` answers for the less-lethal munitions of the
/// source's table 13. Inputs outside what the study covered are answered with a warning.
///
///   dermadyn risk --function out/six/risk.yaml --mass-g 5 --radius-mm 8.636 --shape sphere
///                 --region pectoralis-major --velocity-m-s 60
///   -> P(open skin injury) = 0.62 (95 % 0.48-0.74) at 60 m/s (3.84 J/cm^2) ...

#include "apps/commands.hpp"
#include "setups/sam.hpp"
#include "study/risk.hpp"

#include <fmt/format.h>
#include <memory>

namespace dermadyn::apps {
namespace {

struct RiskArgs {
  std::string function;
  double mass_g = 0.0;
  double radius_mm = 0.0;
  std::string shape = "sphere";
  std::string region = "pectoralis-major";
  std::string base = "region";
  std::string skin = "skin-average";
  double velocity_m_s = 0.0;
  bool table = false;
};

std::string estimate(const study::Estimate& e, const char* unit, int digits) {
  return fmt::format("{:.{}f}{} (95 % {:.{}f}-{:.{}f})", e.value, digits, unit, e.lo, digits, e.hi,
                     digits);
}

study::Impact impact_of(const RiskArgs& a, double mass_g, double radius_mm, bool cylinder) {
  const bool held = setups::sam::base_held(a.base, setups::sam::body_region(a.region));
  return {mass_g, radius_mm, cylinder, a.region, !held, study::skin_uts_MPa(a.skin)};
}

void print_warnings(const study::RiskAnswer& r) {
  for (const std::string& w : r.warnings) {
    fmt::print("  WARNING: {}\n", w);
  }
}

int run_risk(const RiskArgs& a) {
  const study::RiskFunction f = study::read_risk_yaml(a.function);
  (void)setups::sam::body_region(a.region); // refuses an unknown region, listing the known
  if (a.table) {
    fmt::print("{} on {} ({}), skin {}:\n", a.function, a.region,
               a.base == "region" ? "its own base" : a.base + " base", a.skin);
    fmt::print("{:<32} {:>7} {:>8} {:>9}  {:<28} {}\n", "munition (table 13)", "mass_g", "r_mm",
               "v_m_s", "P(open skin injury)", "v50_m_s");
    for (const study::Munition& m : study::less_lethal_munitions()) {
      const study::RiskAnswer r =
          study::risk_at(f, impact_of(a, m.mass_g, m.radius_mm, false), m.velocity_m_s);
      fmt::print("{:<32} {:>7g} {:>8g} {:>9g}  {:<28} {}\n", m.name, m.mass_g, m.radius_mm,
                 m.velocity_m_s, estimate(r.probability, "", 3),
                 estimate(r.velocity_50_m_s, "", 1));
      print_warnings(r);
    }
    return 0;
  }
  if (!(a.mass_g > 0.0) || !(a.radius_mm > 0.0) || !(a.velocity_m_s > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "risk: expected --mass-g, --radius-mm and --velocity-m-s above 0 (or --table), found "
        "{:g} g, {:g} mm, {:g} m/s",
        a.mass_g, a.radius_mm, a.velocity_m_s));
  }
  const study::RiskAnswer r =
      study::risk_at(f, impact_of(a, a.mass_g, a.radius_mm, a.shape == "cylinder"), a.velocity_m_s);
  fmt::print("P(open skin injury) = {} at {:g} m/s ({:.3g} J/cm^2): {:g} g {} of radius {:g} mm "
             "on {}, skin {}\n",
             estimate(r.probability, "", 3), a.velocity_m_s, r.energy_density_J_cm2, a.mass_g,
             a.shape, a.radius_mm, a.region, a.skin);
  fmt::print("velocity for 10 % risk {}, 50 % {}, 90 % {}\n",
             estimate(r.velocity_10_m_s, " m/s", 1), estimate(r.velocity_50_m_s, " m/s", 1),
             estimate(r.velocity_90_m_s, " m/s", 1));
  print_warnings(r);
  return 0;
}

} // namespace

void add_risk_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<RiskArgs>();
  CLI::App* cmd = app.add_subcommand(
      "risk", "Probability of open skin injury from a study's risk function (risk.yaml)");
  cmd->add_option("--function", a->function, "risk.yaml written by dermadyn report")->required();
  cmd->add_option("--mass-g", a->mass_g, "impactor mass (g)");
  cmd->add_option("--radius-mm", a->radius_mm, "impactor radius (mm)");
  cmd->add_option("--shape", a->shape, "impactor shape")
      ->check(CLI::IsMember({"sphere", "cylinder"}))
      ->capture_default_str();
  cmd->add_option("--region", a->region, "body region (table 14)")
      ->check(CLI::IsMember({"pectoralis-major", "external-oblique", "rectus-abdominis"}))
      ->capture_default_str();
  cmd->add_option("--base", a->base, "the region's base: region (its own), held or free")
      ->check(CLI::IsMember({"region", "held", "free"}))
      ->capture_default_str();
  cmd->add_option("--skin", a->skin, "skin set (built-in or material file)")->capture_default_str();
  cmd->add_option("--velocity-m-s", a->velocity_m_s, "impact velocity (m/s)");
  cmd->add_flag("--table", a->table, "answer for the munitions of table 13");
  cmd->callback([a, &action] { action = [a] { return run_risk(*a); }; });
}

} // namespace dermadyn::apps
