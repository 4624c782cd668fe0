/// Built-in parameter sets: the three skin sets of the reference data (ch. 5, table 9) with
/// nu = 0.435 (ch. 6) and failure stretch = lam_UTS, and the same with the compression Ogden
/// pair of ch. 6, table 10 (suffix -c), and transversely isotropic with that pair's compression
/// term acting on the stretch along the skin's normal alone (suffix -ti, docs/theory.md). Published
/// Prony rates are in 1/s and are converted to the program's 1/ms here, once (x 1e-3). The
/// sub-tissues under the skin (ch. 7): `adipose` (provisional, from the literature survey
/// docs/notes/tissue-parameters.md) and `muscle` (the inverse-FE calibration of `dermadyn fit
/// muscle`, examples/sam/calibrate-muscle.sh).

#include "material/material.hpp"

#include <array>
#include <fmt/format.h>

namespace dermadyn::material {
namespace {

/// Skin density: about 1.1 g/cm^3 (1109 kg/m^3 in the IT'IS tissue properties database);
/// the source does not tabulate it. 1 g/cm^3 = 1e-3 g/mm^3.
constexpr double kSkinDensity_g_per_mm3 = 1.1e-3;
constexpr double kSkinPoisson = 0.435;
constexpr std::array<double, 5> kBeta_per_s{0.1, 1.0, 10.0, 100.0, 1000.0};
constexpr double kPerSecondToPerMs = 1.0e-3;

struct SkinRow {
  std::string_view bound;
  OgdenTerm tension;
  std::array<double, 5> g;
  StretchDamageParameters damage;
  OgdenTerm compression;
  /// The -ti sets' through-thickness term (mu_MPa, alpha): fitted by
  /// scripts/fit_through_thickness.py so that compression along N (1 /s, to 0.5) follows this
  /// row's -c set (table 10's compression response) and in-plane tension at 180 /s its table-9
  /// law; N-RMSE 0.82 / 1.81 / 0.24 % in compression and 6.06 / 8.06 / 4.60 % in tension
  /// (average / upper / lower, 2026-12-18).
  OgdenTerm through_thickness;
};

// ch. 5 table 9 (Ogden, Prony, damage) and ch. 6 table 10 (compression pair).
constexpr std::array<SkinRow, 3> kSkin{{
    {"average",
     {0.431, 10.700},
     {0.043, 0.314, 0.240, 0.277, 0.000},
     {3.189, 0.001, 1.47, 1.61},
     {-1.089, 1.872},
     {-3.78906, 0.775391}},
    {"upper",
     {0.699, 11.073},
     {0.028, 0.295, 0.334, 0.000, 0.211},
     {2.719, 2.482, 1.41, 1.57},
     {-1.431, 2.913},
     {-7.27344, 0.796875}},
    {"lower",
     {0.362, 10.447},
     {0.046, 0.033, 0.000, 0.489, 0.401},
     {3.389, 9.198e-4, 1.52, 1.66},
     {-0.995, 1.685},
     {-4.57031, 0.5}},
}};

/// The three skin forms of each set: table 9 alone, with table 10's pair as a second isotropic
/// Ogden term (-c), with it as the through-thickness term on lam_N (-ti).
enum class SkinForm { isotropic, compression_pair, transversely_isotropic };
constexpr std::array<SkinForm, 3> kSkinForms{SkinForm::isotropic, SkinForm::compression_pair,
                                             SkinForm::transversely_isotropic};

QlvOgdenDamageParameters skin_parameters(const SkinRow& row, SkinForm form) {
  QlvOgdenDamageParameters p;
  const std::string_view suffix = form == SkinForm::compression_pair         ? "-c"
                                  : form == SkinForm::transversely_isotropic ? "-ti"
                                                                             : "";
  const std::string_view added =
      form == SkinForm::compression_pair ? " + ch. 6 table 10 (compression term)"
      : form == SkinForm::transversely_isotropic
          ? " + a compression term on the through-thickness stretch lam_N only, fitted to the "
            "table-10 set's compression along N (transversely isotropic, "
            "scripts/fit_through_thickness.py, docs/theory.md 4a)"
          : "";
  p.name = fmt::format("skin-{}{}", row.bound, suffix);
  p.source = fmt::format("human skin, {} set: dissertation ch. 5 table 9 (Ogden, Prony, damage){}; "
                         "nu = 0.435 (ch. 6); failure stretch = lam_UTS; density 1.1 g/cm^3 "
                         "(IT'IS database, not in the source)",
                         row.bound, added);
  p.density_g_per_mm3 = kSkinDensity_g_per_mm3;
  p.ogden.poisson_ratio = kSkinPoisson;
  p.ogden.terms.push_back(row.tension);
  if (form == SkinForm::compression_pair) {
    p.ogden.terms.push_back(row.compression);
  }
  if (form == SkinForm::transversely_isotropic) {
    p.through_thickness =
        ThroughThicknessParameters{row.through_thickness.mu_MPa, row.through_thickness.alpha};
  }
  for (std::size_t i = 0; i < kBeta_per_s.size(); ++i) {
    p.prony.terms.push_back({row.g[i], kBeta_per_s[i] * kPerSecondToPerMs});
  }
  p.damage = row.damage;
  return p;
}

/// A sub-tissue of one or two Ogden terms (second: mu = 0 for none) at the decade Prony rates
/// 1000..0.1 /s (g in that order).
struct TissueRow {
  std::string_view name;
  std::string_view source;
  double density_g_per_mm3;
  double poisson_ratio;
  OgdenTerm ogden;
  OgdenTerm stiffening;    ///< a second term (mu_MPa 0: none)
  std::array<double, 5> g; ///< at 1000, 100, 10, 1, 0.1 /s
};

constexpr std::array<TissueRow, 2> kTissues{{
    {"adipose",
     "provisional subcutaneous adipose: no high-rate human QLV-Ogden values readable (Sun et al. "
     "2021 Acta Biomater 129:188, Comley & Fleck 2012: abstracts only); G_inf ~ 1 kPa from human "
     "in vivo data (Then et al.; MR elastography 2023), alpha from the MRE stiffening exponent, "
     "spectrum by judgement; density ICRP 0.92 g/cm^3; docs/notes/tissue-parameters.md",
     0.92e-3,
     0.4999,
     {0.004, 5.0},
     {0.0, 0.0},
     {0.4, 0.2, 0.15, 0.1, 0.05}},
    {"muscle",
     "skeletal muscle, two targets at once as the source (ch. 7): 0.06 MPa true stress at 50 % "
     "compression, 183 /s (Balaraman et al. 2006, reference data; met exactly) and the tube "
     "test's ~500 N peak at the modelled sample's 66 % travel (501.1 N, filtered, ramp + 1 ms "
     "hold, default sam-relaxation case: 1 mm mesh, flat indenter with a 2 mm edge rounding, "
     "stiffness hourglass form), by dermadyn fit muscle --stiffening-alpha -20 (2026-12-16, 5 "
     "FE runs, "
     "examples/sam/calibrate-muscle.sh): alpha 7 (judgement, docs/notes/tissue-parameters.md) "
     "plus a term of exponent -20 carrying 1.78 % of the point stress at 50 % (the source's "
     "sharp stiffening past 50 %); nu = 0.49999 (source ch. 7); density ICRP 1.04 g/cm^3",
     1.04e-3,
     0.49999,
     {0.006731791304214762, 7.0},
     {-1.0827446464912613e-09, -20.0},
     {0.45, 0.2, 0.15, 0.1, 0.05}},
}};

OgdenPronyParameters tissue_parameters(const TissueRow& row) {
  OgdenPronyParameters p;
  p.name = std::string(row.name);
  p.source = std::string(row.source);
  p.density_g_per_mm3 = row.density_g_per_mm3;
  p.ogden.poisson_ratio = row.poisson_ratio;
  p.ogden.terms.push_back(row.ogden);
  if (row.stiffening.mu_MPa != 0.0) {
    p.ogden.terms.push_back(row.stiffening);
  }
  p.volumetric = Volumetric::decoupled;
  for (std::size_t i = 0; i < row.g.size(); ++i) {
    p.prony.terms.push_back({row.g[i], kBeta_per_s[row.g.size() - 1 - i] * kPerSecondToPerMs});
  }
  return p;
}

} // namespace

std::vector<std::string> builtin_names() {
  std::vector<std::string> names;
  for (const SkinForm form : kSkinForms) {
    for (const SkinRow& row : kSkin) {
      names.push_back(skin_parameters(row, form).name);
    }
  }
  for (const TissueRow& row : kTissues) {
    names.emplace_back(row.name);
  }
  return names;
}

Material builtin(std::string_view name) {
  for (const SkinForm form : kSkinForms) {
    for (const SkinRow& row : kSkin) {
      QlvOgdenDamageParameters p = skin_parameters(row, form);
      if (p.name == name) {
        return QlvOgdenDamage(std::move(p));
      }
    }
  }
  for (const TissueRow& row : kTissues) {
    if (row.name == name) {
      return OgdenProny(tissue_parameters(row));
    }
  }
  throw std::out_of_range(fmt::format("unknown material '{}': expected a built-in set ({}) or a "
                                      "material file ending in .yaml",
                                      name, fmt::join(builtin_names(), ", ")));
}

} // namespace dermadyn::material
