/// The material cards the importer takes, each the inverse of what lsdyna_deck.cpp writes:
/// *MAT_OGDEN_RUBBER (077_O) as the decoupled Ogden-Prony law, *MAT_USER_DEFINED_MATERIAL_MODELS
/// with MT 41 as the skin (lsdyna/umat_skin.f's constants), *MAT_VISCOELASTIC (006), *MAT_ELASTIC
/// (001) as the viscoelastic law without relaxation, *MAT_RIGID (020).

#include "cases/lsdyna_tables.hpp"
#include "io/lsdyna_card.hpp"
#include "io/lsdyna_tags.hpp"
#include "material/parameter.hpp"

#include <cmath>
#include <fmt/format.h>

namespace dermadyn::cases::deck {
namespace {

/// The card index after the title a *_TITLE keyword starts with.
std::size_t first_card(const io::DeckKeyword& k) {
  return k.name.ends_with("_TITLE") ? 1 : 0;
}

std::string title_or(const io::DeckKeyword& k, long mid) {
  if (first_card(k) == 1 && !k.cards.empty()) {
    return std::string(k.cards[0].text.substr(0, k.cards[0].text.find_last_not_of(' ') + 1));
  }
  return fmt::format("mid {}", mid);
}

/// The law's own check (material::InvalidParameter) as an io::InputError at the card.
template <typename Law, typename Parameters>
material::Material checked(const io::CardFields& f, Parameters p) {
  try {
    return Law(std::move(p));
  } catch (const std::exception& e) {
    f.fail(0, "MID", "parameters the law accepts", e.what());
  }
}

/// The exporter's dermadyn-law comment (the law's own parameters, which the card holds only
/// to rounding: g_inf mu_j, g_i G0 and PR), when it agrees with the card (`card`, read from
/// it) to 1e-5: nullopt when there is none or it does not.
std::optional<material::OgdenPronyParameters>
exact_law(const io::CardFields& f, const io::DeckKeyword& k,
          const material::OgdenPronyParameters& card) {
  std::optional<io::CommentTag> tag;
  try {
    tag = io::read_tag(k.comments, io::kLawTag);
  } catch (const std::invalid_argument& e) {
    f.fail(0, "dermadyn-law", "a tag that reads", e.what());
  }
  if (!tag || tag->kind != "decoupled-ogden-prony") {
    return std::nullopt;
  }
  const std::vector<double>& v = tag->values;
  material::OgdenPronyParameters p = card;
  p.ogden.terms.clear();
  p.prony.terms.clear();
  std::size_t i = 0;
  const auto next = [&] { return i < v.size() ? v[i++] : NAN; };
  p.ogden.poisson_ratio = next();
  for (double n = next(); n > 0.5 && i < v.size(); n -= 1.0) {
    p.ogden.terms.push_back({next(), next()});
  }
  for (double n = next(); n > 0.5 && i < v.size(); n -= 1.0) {
    p.prony.terms.push_back({next(), next()});
  }
  const auto close = [](double a, double b) {
    return std::abs(a - b) <= 1e-5 * std::max(std::abs(a), std::abs(b));
  };
  bool same = i == v.size() && p.ogden.terms.size() == card.ogden.terms.size() &&
              p.prony.terms.size() == card.prony.terms.size() &&
              close(p.ogden.poisson_ratio, card.ogden.poisson_ratio);
  for (std::size_t j = 0; same && j < p.ogden.terms.size(); ++j) {
    same = close(p.ogden.terms[j].mu_MPa, card.ogden.terms[j].mu_MPa) &&
           close(p.ogden.terms[j].alpha, card.ogden.terms[j].alpha);
  }
  for (std::size_t j = 0; same && j < p.prony.terms.size(); ++j) {
    same = close(p.prony.terms[j].g, card.prony.terms[j].g) &&
           close(p.prony.terms[j].beta_per_ms, card.prony.terms[j].beta_per_ms);
  }
  if (!same) {
    return std::nullopt;
  }
  return p;
}

/// A material card's first card (after a title), its MID and its RO in g/mm^3.
io::CardFields first_fields(const io::DeckText& deck, const io::DeckKeyword& k,
                            const io::DeckUnits& u, long& mid, double& ro) {
  io::CardFields f(deck, k, first_card(k), io::kTenWide);
  mid = f.integer(0, "MID");
  ro = f.real(1, "RO") * u.density();
  return f;
}

Material ogden_rubber(const io::DeckText& deck, const io::DeckKeyword& k, const io::DeckUnits& u,
                      long& mid) {
  const std::size_t c = first_card(k);
  double ro = 0.0;
  const io::CardFields f = first_fields(deck, k, u, mid, ro);
  const double pr = f.real(2, "PR");
  if (f.integer(3, "N", 0) != 0) {
    f.fail(3, "N", "0 (the constants given, not fitted to a curve)", f.text(3));
  }
  const long nv = f.integer(4, "NV", 0);
  if (f.real(5, "G", 0.0) != 0.0 || f.real(6, "SIGF", 0.0) != 0.0) {
    f.fail(5, "G", "0 (no frictional hysteresis)", f.text(5));
  }
  const io::CardFields mu(deck, k, c + 1, io::kTenWide);
  const io::CardFields alpha(deck, k, c + 2, io::kTenWide);
  std::vector<material::OgdenTerm> terms;
  double g_long = 0.0;
  for (std::size_t j = 0; j < 8; ++j) {
    const double m = mu.real(j, fmt::format("MU{}", j + 1), 0.0) * u.stress();
    const double a = alpha.real(j, fmt::format("ALPHA{}", j + 1), 0.0);
    if (m != 0.0) {
      terms.push_back({m, a});
      g_long += 0.5 * m * a;
    }
  }
  std::vector<material::PronyTerm> prony;
  double g_sum = 0.0;
  for (long i = 0; i < nv; ++i) {
    const io::CardFields p(deck, k, c + 3 + static_cast<std::size_t>(i), io::kTenWide);
    const double gi = p.real(0, "GI") * u.stress();
    prony.push_back({gi, p.real(1, "BETAI") * u.rate()});
    g_sum += gi;
  }
  const double g0 = g_long + g_sum;
  const double bulk = 2.0 * g_long * (1.0 + pr) / (3.0 * (1.0 - 2.0 * pr));
  const double g_inf = g_long / g0;
  for (material::OgdenTerm& t : terms) {
    t.mu_MPa /= g_inf;
  }
  for (material::PronyTerm& t : prony) {
    t.g /= g0;
  }
  const double nu = (3.0 * bulk - 2.0 * g0) / (2.0 * (3.0 * bulk + g0));
  material::OgdenPronyParameters p{
      title_or(k, mid), "LS-DYNA *MAT_OGDEN_RUBBER",    ro, {terms, nu},
      {prony},          material::Volumetric::decoupled};
  std::string note;
  if (std::optional<material::OgdenPronyParameters> exact = exact_law(f, k, p)) {
    p = std::move(*exact);
  } else if (io::read_tag(k.comments, io::kLawTag)) {
    note = fmt::format("*MAT_OGDEN_RUBBER {}: its dermadyn-law comment disagrees with the card "
                       "(edited?): the card's values taken",
                       mid);
  }
  return {checked<material::OgdenProny>(f, std::move(p)), k.name, {k.file, k.line}, note};
}

Material user_skin(const io::DeckText& deck, const io::DeckKeyword& k, const io::DeckUnits& u,
                   long& mid) {
  const std::size_t c = first_card(k);
  double ro = 0.0;
  const io::CardFields f = first_fields(deck, k, u, mid, ro);
  if (f.integer(2, "MT") != 41) {
    f.fail(2, "MT", "41 (dermadyn's skin, lsdyna/umat_skin.f)", f.text(2));
  }
  if (f.integer(3, "LMC") != static_cast<long>(io::kUmatConstants)) {
    f.fail(3, "LMC", fmt::format("{} constants", io::kUmatConstants), f.text(3));
  }
  if (f.integer(5, "IORTHO", 0) != 0) {
    f.fail(5, "IORTHO", "0 (the isotropic skin)", f.text(5));
  }
  std::vector<double> cm;
  for (std::size_t card = c + 2; cm.size() < io::kUmatConstants; ++card) {
    const io::CardFields p(deck, k, card, io::kTenWide);
    for (std::size_t i = 0; i < 8 && cm.size() < io::kUmatConstants; ++i) {
      cm.push_back(p.real(i, fmt::format("P{}", cm.size() + 1), 0.0));
    }
  }
  const auto count = [&](std::size_t i, std::size_t most) {
    const double n = cm[i];
    if (n < 0.0 || n > static_cast<double>(most) ||
        n != static_cast<double>(static_cast<long>(n))) {
      f.fail(0, fmt::format("P{}", i + 1), fmt::format("a term count 0 to {}", most),
             fmt::format("{}", n));
    }
    return static_cast<std::size_t>(n);
  };
  material::OgdenHillParameters ogden{{}, cm[2]};
  for (std::size_t j = 0; j < count(3, io::kUmatOgdenTerms); ++j) {
    ogden.terms.push_back({cm[4 + 2 * j] * u.stress(), cm[5 + 2 * j]});
  }
  material::PronyParameters prony;
  for (std::size_t i = 0; i < count(12, io::kUmatPronyTerms); ++i) {
    prony.terms.push_back({cm[13 + 2 * i], cm[14 + 2 * i] * u.rate()});
  }
  const material::QlvSwitches on{cm[33] != 0.0, cm[34] != 0.0, cm[35] != 0.0};
  const std::string name = title_or(k, mid);
  if (on.viscoelastic && !on.damage && !on.erosion) { // the Hill-form sub-tissue
    material::OgdenPronyParameters p{
        name, "LS-DYNA user material 41, damage off", ro, ogden, prony, material::Volumetric::hill};
    return {checked<material::OgdenProny>(f, std::move(p)), k.name, {k.file, k.line}};
  }
  material::QlvOgdenDamageParameters p{name,  "LS-DYNA user material 41",       ro, ogden,
                                       prony, {cm[29], cm[30], cm[31], cm[32]}, on};
  return {checked<material::QlvOgdenDamage>(f, std::move(p)), k.name, {k.file, k.line}};
}

Material viscoelastic(const io::DeckText& deck, const io::DeckKeyword& k, const io::DeckUnits& u,
                      long& mid) {
  const io::CardFields f(deck, k, first_card(k), io::kTenWide);
  mid = f.integer(0, "MID");
  material::LinearViscoelasticParameters p{title_or(k, mid),
                                           "LS-DYNA *MAT_VISCOELASTIC",
                                           f.real(1, "RO") * u.density(),
                                           f.real(2, "BULK") * u.stress(),
                                           f.real(3, "G0") * u.stress(),
                                           f.real(4, "GI") * u.stress(),
                                           f.real(5, "BETA") * u.rate()};
  return {checked<material::LinearViscoelastic>(f, std::move(p)), k.name, {k.file, k.line}};
}

/// Hypoelastic in LS-DYNA; here the viscoelastic law with G0 = G_inf (no relaxation), the same
/// at small strain.
Material elastic(const io::DeckText& deck, const io::DeckKeyword& k, const io::DeckUnits& u,
                 long& mid) {
  const io::CardFields f(deck, k, first_card(k), io::kTenWide);
  mid = f.integer(0, "MID");
  const double e = f.real(2, "E") * u.stress();
  const double pr = f.real(3, "PR", 0.0);
  const double g = e / (2.0 * (1.0 + pr));
  material::LinearViscoelasticParameters p{title_or(k, mid),
                                           "LS-DYNA *MAT_ELASTIC (no relaxation)",
                                           f.real(1, "RO") * u.density(),
                                           e / (3.0 * (1.0 - 2.0 * pr)),
                                           g,
                                           g,
                                           1.0};
  return {checked<material::LinearViscoelastic>(f, std::move(p)), k.name, {k.file, k.line}};
}

Material rigid(const io::DeckText& deck, const io::DeckKeyword& k, const io::DeckUnits& u,
               long& mid) {
  const std::size_t c = first_card(k);
  const io::CardFields f(deck, k, c, io::kTenWide);
  mid = f.integer(0, "MID");
  Rigid r{f.real(1, "RO") * u.density(), 0, 0, k.comments};
  if (k.cards.size() > c + 1) {
    const io::CardFields g(deck, k, c + 1, io::kTenWide);
    const double cmo = g.real(0, "CMO", 0.0);
    if (cmo != 0.0 && cmo != 1.0) {
      g.fail(0, "CMO", "0 or 1 (constraints in the global axes)", g.text(0));
    }
    if (cmo == 1.0) {
      r.con1 = static_cast<int>(g.integer(1, "CON1", 0));
      r.con2 = static_cast<int>(g.integer(2, "CON2", 0));
      if (r.con1 < 0 || r.con1 > 7) {
        g.fail(1, "CON1", "a translation code 0 to 7", g.text(1));
      }
    }
  }
  return {r, k.name, {k.file, k.line}};
}

} // namespace

std::optional<Material> read_material(const io::DeckText& deck, const io::DeckKeyword& k,
                                      const io::DeckUnits& units, long& mid) {
  std::string name = k.name;
  if (name.ends_with("_TITLE")) {
    name.resize(name.size() - 6);
  }
  if (name == "MAT_OGDEN_RUBBER" || name == "MAT_077_O") {
    return ogden_rubber(deck, k, units, mid);
  }
  if (name == "MAT_USER_DEFINED_MATERIAL_MODELS" || name == "MAT_041-050") {
    return user_skin(deck, k, units, mid);
  }
  if (name == "MAT_VISCOELASTIC" || name == "MAT_006") {
    return viscoelastic(deck, k, units, mid);
  }
  if (name == "MAT_ELASTIC" || name == "MAT_001") {
    return elastic(deck, k, units, mid);
  }
  if (name == "MAT_RIGID" || name == "MAT_020") {
    return rigid(deck, k, units, mid);
  }
  return std::nullopt;
}

} // namespace dermadyn::cases::deck
