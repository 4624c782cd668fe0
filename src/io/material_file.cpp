#include "io/material_file.hpp"

#include "io/yaml_reader.hpp"

#include <fmt/format.h>
#include <sstream>

namespace dermadyn::io {
namespace {

using namespace dermadyn::material;

constexpr double kPerSecondToPerMs = 1.0e-3;

/// The two equally long lists `first` and `second` of the map `name` (the Ogden or Prony
/// terms), as (first[i], second[i]) pairs.
std::vector<std::pair<double, double>> paired_lists(const YamlMap& root, std::string_view name,
                                                    const ParamSpec& first,
                                                    const ParamSpec& second) {
  const YamlMap map = root.map(name);
  map.allow_only({first.leaf(), second.leaf()});
  const std::vector<double> a = map.numbers(first.leaf());
  const std::vector<double> b = map.numbers(second.leaf());
  if (a.size() != b.size()) {
    throw InvalidParameter(std::string(second.key),
                           fmt::format("as many entries as {} ({})", first.key, a.size()),
                           fmt::format("{}", b.size()));
  }
  std::vector<std::pair<double, double>> pairs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    pairs.emplace_back(a[i], b[i]);
  }
  return pairs;
}

OgdenHillParameters read_ogden(const YamlMap& root) {
  OgdenHillParameters p{{}, root.number(ogden_spec::poisson.key)};
  for (const auto& [mu, alpha] : paired_lists(root, "ogden", ogden_spec::mu, ogden_spec::alpha)) {
    p.terms.push_back({mu, alpha});
  }
  return p;
}

PronyParameters read_prony(const YamlMap& root) {
  PronyParameters p;
  for (const auto& [g, beta] : paired_lists(root, "prony", prony_spec::g, prony_spec::beta)) {
    p.terms.push_back({g, beta * kPerSecondToPerMs});
  }
  return p;
}

/// The optional record of how a file was made (written by `dermadyn fit`): a map, not read
/// into the law.
void check_provenance(const YamlMap& root) {
  if (root.has("provenance")) {
    (void)root.map("provenance");
  }
}

/// The skin law; `transversely_isotropic` (law qlv-ogden-ti-damage) requires the
/// through_thickness map, the isotropic law refuses it.
Material read_skin(const YamlMap& root, bool transversely_isotropic) {
  if (transversely_isotropic) {
    root.allow_only({"law", "name", "source", "density_g_per_mm3", "poisson_ratio", "ogden",
                     "prony", "damage", "switches", "through_thickness", "provenance"});
  } else {
    root.allow_only({"law", "name", "source", "density_g_per_mm3", "poisson_ratio", "ogden",
                     "prony", "damage", "switches", "provenance"});
  }
  check_provenance(root);
  const YamlMap damage = root.map("damage");
  damage.allow_only({damage_spec::d1.leaf(), damage_spec::d2.leaf(), damage_spec::initiation.leaf(),
                     damage_spec::failure.leaf(), "size_regularisation"});
  const YamlMap switches = root.map("switches");
  switches.allow_only({"viscoelastic", "damage", "erosion"});
  QlvOgdenDamageParameters p;
  p.name = root.text("name");
  p.source = root.text("source");
  p.density_g_per_mm3 = root.number(density_spec::density.key);
  p.ogden = read_ogden(root);
  p.prony = read_prony(root);
  p.damage = {damage.number(damage_spec::d1.leaf()), damage.number(damage_spec::d2.leaf()),
              damage.number(damage_spec::initiation.leaf()),
              damage.number(damage_spec::failure.leaf())};
  if (damage.has("size_regularisation")) {
    for (const auto& [size, factor] :
         paired_lists(damage, "size_regularisation", damage_spec::size, damage_spec::factor)) {
      p.damage.size_regularisation.element_size_mm.push_back(size);
      p.damage.size_regularisation.factor.push_back(factor);
    }
  }
  p.switches = {switches.boolean("viscoelastic"), switches.boolean("damage"),
                switches.boolean("erosion")};
  if (transversely_isotropic) {
    const YamlMap normal = root.map("through_thickness");
    normal.allow_only({through_thickness_spec::mu.leaf(), through_thickness_spec::alpha.leaf()});
    p.through_thickness =
        ThroughThicknessParameters{normal.number(through_thickness_spec::mu.leaf()),
                                   normal.number(through_thickness_spec::alpha.leaf())};
  }
  return QlvOgdenDamage(std::move(p));
}

Material read_ogden_prony(const YamlMap& root) {
  root.allow_only({"law", "name", "source", "density_g_per_mm3", "poisson_ratio", "volumetric",
                   "ogden", "prony", "provenance"});
  check_provenance(root);
  OgdenPronyParameters p;
  if (root.has("volumetric")) { // optional: files before the decoupled form are Hill's
    const std::string form = root.text("volumetric");
    if (form != "hill" && form != "decoupled") {
      root.fail("volumetric", "hill or decoupled", "'" + form + "'");
    }
    p.volumetric = form == "decoupled" ? Volumetric::decoupled : Volumetric::hill;
  }
  p.name = root.text("name");
  p.source = root.text("source");
  p.density_g_per_mm3 = root.number(density_spec::density.key);
  p.ogden = read_ogden(root);
  p.prony = read_prony(root);
  return OgdenProny(std::move(p));
}

Material read_linear_viscoelastic(const YamlMap& root) {
  root.allow_only({"law", "name", "source", "density_g_per_mm3", lve_spec::bulk.key,
                   lve_spec::g0.key, lve_spec::ginf.key, lve_spec::beta.key});
  LinearViscoelasticParameters p;
  p.name = root.text("name");
  p.source = root.text("source");
  p.density_g_per_mm3 = root.number(density_spec::density.key);
  p.bulk_modulus_MPa = root.number(lve_spec::bulk.key);
  p.short_time_shear_modulus_MPa = root.number(lve_spec::g0.key);
  p.long_time_shear_modulus_MPa = root.number(lve_spec::ginf.key);
  p.decay_per_ms = root.number(lve_spec::beta.key) * kPerSecondToPerMs;
  return LinearViscoelastic(std::move(p));
}

/// YAML double-quoted scalar.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out + "\"";
}

std::string list(const std::vector<double>& values) {
  std::vector<std::string> text;
  for (double v : values) {
    text.push_back(format_number(v));
  }
  return fmt::format("[{}]", fmt::join(text, ", "));
}

std::string comment(const ParamSpec& spec) {
  return fmt::format("  # {}; {}", spec.meaning, spec.range_text());
}

void write_header(std::ostringstream& out, const Material& m, const std::string& source,
                  double density) {
  out << "# dermadyn material file (units: mm, ms, g, N, MPa; rates as published in 1/s)\n"
      << "law: " << law_key(m) << "\n"
      << "name: " << quoted(name(m)) << "\n"
      << "source: " << quoted(source) << "\n"
      << "density_g_per_mm3: " << format_number(density) << comment(density_spec::density) << "\n";
}

void write_ogden_prony(std::ostringstream& out, const OgdenHillParameters& o,
                       const PronyParameters& pr) {
  std::vector<double> mu;
  std::vector<double> alpha;
  for (const OgdenTerm& t : o.terms) {
    mu.push_back(t.mu_MPa);
    alpha.push_back(t.alpha);
  }
  std::vector<double> g;
  std::vector<double> beta;
  for (const PronyTerm& t : pr.terms) {
    g.push_back(t.g);
    beta.push_back(t.beta_per_ms / kPerSecondToPerMs);
  }
  out << "poisson_ratio: " << format_number(o.poisson_ratio) << comment(ogden_spec::poisson) << "\n"
      << "ogden:  # W = sum mu_j/a_j (l1^a_j + l2^a_j + l3^a_j - 3 + (J^(-m a_j) - 1)/m)\n"
      << "  " << ogden_spec::mu.leaf() << ": " << list(mu) << comment(ogden_spec::mu) << "\n"
      << "  " << ogden_spec::alpha.leaf() << ": " << list(alpha) << comment(ogden_spec::alpha)
      << "\n"
      << "prony:  # G(t) = G_inf + sum G_i exp(-beta_i t), G_inf = 1 - sum G_i\n"
      << "  " << prony_spec::g.leaf() << ": " << list(g) << comment(prony_spec::g) << "\n"
      << "  " << prony_spec::beta.leaf() << ": " << list(beta) << comment(prony_spec::beta) << "\n";
}

} // namespace

Material read_material_file(const std::string& path) {
  const YamlFile file(path);
  const YamlMap root = file.root();
  try {
    const std::string law = root.text("law");
    if (law == "qlv-ogden-damage" || law == "qlv-ogden-ti-damage") {
      return read_skin(root, law == "qlv-ogden-ti-damage");
    }
    if (law == "ogden-prony") {
      return read_ogden_prony(root);
    }
    if (law == "linear-viscoelastic") {
      return read_linear_viscoelastic(root);
    }
    throw InputError(path, file.line_of("law"), "law",
                     "qlv-ogden-damage, qlv-ogden-ti-damage, ogden-prony or linear-viscoelastic",
                     "'" + law + "'");
  } catch (const InvalidParameter& e) {
    throw InputError(path, file.line_of(e.key()), e.key(), e.expected(), e.found());
  }
}

Material resolve_material(const std::string& name_or_file) {
  const auto ends_with = [&](std::string_view suffix) {
    return name_or_file.size() >= suffix.size() &&
           name_or_file.compare(name_or_file.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".yaml") || ends_with(".yml")) {
    return read_material_file(name_or_file);
  }
  try {
    return builtin(name_or_file);
  } catch (const std::out_of_range& e) {
    throw InputError(
        "--material", 0, "",
        fmt::format("a built-in set ({}) or a .yaml file", fmt::join(builtin_names(), ", ")),
        "'" + name_or_file + "'");
  }
}

/// The damage map's size_regularisation (LS-DYNA's LCREGD), when there is one.
void write_size_regularisation(std::ostringstream& out, const SizeRegularisation& r) {
  if (r.factor.empty()) {
    return;
  }
  out << "  size_regularisation:  # an element of size h fails at 1 + (lam_f - 1) f(h)\n"
      << "    " << damage_spec::size.leaf() << ": " << list(r.element_size_mm)
      << comment(damage_spec::size) << "\n"
      << "    " << damage_spec::factor.leaf() << ": " << list(r.factor)
      << comment(damage_spec::factor) << "\n";
}

std::string material_yaml(const Material& m) {
  std::ostringstream out;
  if (const auto* skin = std::get_if<QlvOgdenDamage>(&m)) {
    const QlvOgdenDamageParameters& p = skin->parameters();
    write_header(out, m, p.source, p.density_g_per_mm3);
    write_ogden_prony(out, p.ogden, p.prony);
    out << "damage:  # D = d1 (lam - lam*) + d2 (lam - lam*)^2 on the largest stretch so far\n"
        << "  " << damage_spec::d1.leaf() << ": " << format_number(p.damage.d1)
        << comment(damage_spec::d1) << "\n"
        << "  " << damage_spec::d2.leaf() << ": " << format_number(p.damage.d2)
        << comment(damage_spec::d2) << "\n"
        << "  " << damage_spec::initiation.leaf() << ": "
        << format_number(p.damage.initiation_stretch) << comment(damage_spec::initiation) << "\n"
        << "  " << damage_spec::failure.leaf() << ": " << format_number(p.damage.failure_stretch)
        << comment(damage_spec::failure) << "\n";
    write_size_regularisation(out, p.damage.size_regularisation);
    out << "switches:  # as in the published user material\n"
        << "  viscoelastic: " << (p.switches.viscoelastic ? "true" : "false") << "\n"
        << "  damage: " << (p.switches.damage ? "true" : "false") << "\n"
        << "  erosion: " << (p.switches.erosion ? "true" : "false") << "\n";
    if (p.through_thickness) {
      out << "through_thickness:  # W_N = mu/a (lam_N^a - 1) - mu ln lam_N for lam_N = |F N| < 1 "
             "(N: the skin's normal, set by the set-up)\n"
          << "  " << through_thickness_spec::mu.leaf() << ": "
          << format_number(p.through_thickness->mu_MPa) << comment(through_thickness_spec::mu)
          << "\n"
          << "  " << through_thickness_spec::alpha.leaf() << ": "
          << format_number(p.through_thickness->alpha) << comment(through_thickness_spec::alpha)
          << "\n";
    }
  } else if (const auto* sub = std::get_if<OgdenProny>(&m)) {
    const OgdenPronyParameters& p = sub->parameters();
    write_header(out, m, p.source, p.density_g_per_mm3);
    out << "volumetric: " << (p.volumetric == Volumetric::decoupled ? "decoupled" : "hill")
        << "  # hill: the skin law's compressible Ogden; decoupled: isochoric Ogden + K (J - 1 - "
           "ln J), Prony on the deviator (LS-DYNA MAT_077_O)\n";
    write_ogden_prony(out, p.ogden, p.prony);
  } else {
    const LinearViscoelasticParameters& p = std::get<LinearViscoelastic>(m).parameters();
    write_header(out, m, p.source, p.density_g_per_mm3);
    out << lve_spec::bulk.key << ": " << format_number(p.bulk_modulus_MPa)
        << comment(lve_spec::bulk) << "\n"
        << lve_spec::g0.key << ": " << format_number(p.short_time_shear_modulus_MPa)
        << comment(lve_spec::g0) << "\n"
        << lve_spec::ginf.key << ": " << format_number(p.long_time_shear_modulus_MPa)
        << comment(lve_spec::ginf) << "\n"
        << lve_spec::beta.key << ": " << format_number(p.decay_per_ms / kPerSecondToPerMs)
        << comment(lve_spec::beta) << "\n";
  }
  return out.str();
}

} // namespace dermadyn::io
