#include "io/lsdyna_card.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <sstream>
#include <stdexcept>

namespace dermadyn::io {
namespace {

/// Names of cm(1..36), for the card's comments.
constexpr std::array<std::string_view, 5> kGroups{
    "cm(1-4): K, G, nu, n_ogden", "cm(5-12): mu_1, a_1, ..., mu_4, a_4",
    "cm(13-29): n_prony, g_1, beta_1, ..., g_8, beta_8 (beta in 1/ms)",
    "cm(30-33): d1, d2, initiation stretch, failure stretch",
    "cm(34-36): viscoelastic, damage, erosion (1 on, 0 off)"};

/// The translations each code holds, by code.
constexpr std::array<std::array<bool, 3>, 8> kHeldByCode{{{false, false, false},
                                                          {true, false, false},
                                                          {false, true, false},
                                                          {false, false, true},
                                                          {true, true, false},
                                                          {false, true, true},
                                                          {true, false, true},
                                                          {true, true, true}}};

} // namespace

int translation_code(const std::array<bool, 3>& held) {
  return static_cast<int>(std::find(kHeldByCode.begin(), kHeldByCode.end(), held) -
                          kHeldByCode.begin());
}

std::array<bool, 3> held_translations(int code) {
  return kHeldByCode[static_cast<std::size_t>(code)];
}

std::vector<double> umat_constants(const material::QlvOgdenDamage& law) {
  const material::QlvOgdenDamageParameters& p = law.parameters();
  if (p.through_thickness) {
    throw std::invalid_argument(fmt::format(
        "{}: expected an isotropic skin set for the LS-DYNA user material, found the "
        "transversely isotropic law (qlv-ogden-ti-damage), whose normal it does not take",
        p.name));
  }
  if (law.damage_law().regularised()) {
    throw std::invalid_argument(fmt::format(
        "{}: expected a skin set without a size regularisation for the LS-DYNA user material, "
        "found one (in LS-DYNA it is *MAT_ADD_EROSION's LCREGD curve on the element size)",
        p.name));
  }
  if (p.ogden.terms.size() > kUmatOgdenTerms || p.prony.terms.size() > kUmatPronyTerms) {
    throw std::invalid_argument(fmt::format(
        "{}: expected at most {} Ogden and {} Prony terms for the LS-DYNA user material, found "
        "{} and {}",
        p.name, kUmatOgdenTerms, kUmatPronyTerms, p.ogden.terms.size(), p.prony.terms.size()));
  }
  const material::OgdenHill& elastic = law.core().elastic();
  std::vector<double> cm(kUmatConstants, 0.0);
  cm[0] = elastic.bulk_modulus_MPa();
  cm[1] = elastic.shear_modulus_MPa();
  cm[2] = p.ogden.poisson_ratio;
  cm[3] = static_cast<double>(p.ogden.terms.size());
  for (std::size_t j = 0; j < p.ogden.terms.size(); ++j) {
    cm[4 + 2 * j] = p.ogden.terms[j].mu_MPa;
    cm[5 + 2 * j] = p.ogden.terms[j].alpha;
  }
  cm[12] = static_cast<double>(p.prony.terms.size());
  for (std::size_t i = 0; i < p.prony.terms.size(); ++i) {
    cm[13 + 2 * i] = p.prony.terms[i].g;
    cm[14 + 2 * i] = p.prony.terms[i].beta_per_ms;
  }
  cm[29] = p.damage.d1;
  cm[30] = p.damage.d2;
  cm[31] = p.damage.initiation_stretch;
  cm[32] = p.damage.failure_stretch;
  cm[33] = p.switches.viscoelastic ? 1.0 : 0.0;
  cm[34] = p.switches.damage ? 1.0 : 0.0;
  cm[35] = p.switches.erosion ? 1.0 : 0.0;
  return cm;
}

int umat_history_count(const material::QlvOgdenDamage& law) {
  return 6 + 6 * static_cast<int>(law.parameters().prony.terms.size()) + 2;
}

std::string lsdyna_field(double value, std::size_t width) {
  if (value == 0.0) {
    return "0.0";
  }
  const auto as_real = [](std::string text) {
    if (text.find_first_of(".e") == std::string::npos) {
      text += ".0"; // a real field, not an integer
    }
    return text;
  };
  // A wide field (a coordinate, a curve point) takes the shortest text that reads back as the
  // same double when it fits.
  if (width > 10) {
    const std::string shortest = as_real(fmt::format("{}", value));
    if (shortest.size() <= width) {
      return shortest;
    }
  }
  for (int digits = static_cast<int>(std::min<std::size_t>(width, 18)) - 1; digits >= 1; --digits) {
    const std::string text = as_real(fmt::format("{:.{}g}", value, digits));
    if (text.size() <= width) {
      return text;
    }
  }
  throw std::invalid_argument(fmt::format(
      "LS-DYNA field: expected a value that fits {} characters, found {}", width, value));
}

std::string lsdyna_comment(const std::string& text) {
  std::string out;
  std::string line(1, '$');
  std::istringstream words(text);
  std::string word;
  while (words >> word) {
    if (line.size() > 1 && line.size() + 1 + word.size() > 80) {
      out.append(line).append("\n");
      line.resize(1); // "$"; an assignment of "$" trips g++ 12's -Wrestrict
    }
    line.append(" ").append(word, 0, 78);
  }
  return out.append(line).append("\n");
}

std::string lsdyna_user_material_card(const material::QlvOgdenDamage& law, int mid, int width) {
  const std::vector<double> cm = umat_constants(law);
  const material::QlvOgdenDamageParameters& p = law.parameters();
  const auto field = [width](const std::string& s) { return fmt::format("{:>{}}", s, width); };
  std::string out;
  out += fmt::format("$ dermadyn skin set '{}' as user material 41 (lsdyna/umat_skin.f)\n", p.name);
  out += lsdyna_comment("source: " + p.source);
  out += "$ units: mm, ms, g, N, MPa (density g/mm^3, Prony rates 1/ms)\n";
  out += "*MAT_USER_DEFINED_MATERIAL_MODELS\n";
  out += "$      MID        RO        MT       LMC       NHV    IORTHO     IBULK        IG\n";
  out += field(std::to_string(mid)) +
         field(lsdyna_field(p.density_g_per_mm3, static_cast<std::size_t>(width))) + field("41") +
         field(std::to_string(cm.size())) + field(std::to_string(umat_history_count(law))) +
         field("0") + field("1") + field("2") + "\n";
  out += "$    IVECT     IFAIL    ITHERM    IHYPER      IEOS      LMCA\n";
  out += field("0") + field("1") + field("0") + field("1") + field("0") + field("0") + "\n";
  for (const std::string_view g : kGroups) {
    out += fmt::format("$ {}\n", g);
  }
  for (std::size_t i = 0; i < cm.size(); i += 8) {
    out += fmt::format("$ P{}-P{}\n", i + 1, std::min(i + 8, cm.size()));
    std::string line;
    for (std::size_t k = i; k < std::min(i + 8, cm.size()); ++k) {
      line += field(lsdyna_field(cm[k], static_cast<std::size_t>(width)));
    }
    out += line + "\n";
  }
  return out;
}

} // namespace dermadyn::io
