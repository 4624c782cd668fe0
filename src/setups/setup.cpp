#include "setups/setup.hpp"

#include "setups/dogbone.hpp"
#include "setups/indentation.hpp"
#include "setups/key_table.hpp"
#include "setups/sam_impact.hpp"
#include "setups/sam_relaxation.hpp"
#include "setups/single_element.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::setups {
namespace {

/// The choices of an enum-valued key, the case text of each value.
template <class Enum> struct Choice {
  std::string_view text;
  Enum value;
};
constexpr std::array<Choice<solver::HourglassForm>, 2> kHourglassForms{
    {{"viscous", solver::HourglassForm::viscous}, {"stiffness", solver::HourglassForm::stiffness}}};
constexpr std::array<Choice<solver::ElementFormulation>, 2> kFormulations{
    {{"one-point", solver::ElementFormulation::one_point},
     {"selective-reduced", solver::ElementFormulation::selective_reduced}}};

template <class Enum, std::size_t N>
std::string_view text_of(const std::array<Choice<Enum>, N>& choices, Enum value) {
  for (const Choice<Enum>& c : choices) {
    if (c.value == value) {
      return c.text;
    }
  }
  throw std::logic_error("an enum value without its case text");
}

template <class Enum, std::size_t N>
Enum value_of(const std::array<Choice<Enum>, N>& choices, std::string_view text) {
  for (const Choice<Enum>& c : choices) {
    if (c.text == text) {
      return c.value;
    }
  }
  throw std::logic_error(fmt::format("'{}' is not a checked choice", text));
}

/// "a|b" of an enum-valued key.
template <class Enum, std::size_t N>
std::string choices_of(const std::array<Choice<Enum>, N>& choices) {
  std::vector<std::string_view> texts;
  for (const Choice<Enum>& c : choices) {
    texts.push_back(c.text);
  }
  return fmt::format("{}", fmt::join(texts, "|"));
}

/// The defaults of the common keys, formatted once from case_controls(), and the choices of
/// the enum-valued ones (the keys keep views of them).
struct CommonDefaults {
  std::string time_step_safety, hourglass_coefficient, bulk_viscosity_linear,
      bulk_viscosity_quadratic, history_interval_ms, hourglass_forms, formulations;
  std::string_view hourglass_form, element_formulation, end_at_first_erosion;
};

const CommonDefaults& common_defaults() {
  static const CommonDefaults d = [] {
    const solver::Controls c = case_controls();
    const auto number = [](double x) { return fmt::format("{}", x); };
    return CommonDefaults{number(c.time_step_safety),
                          number(c.hourglass_coefficient),
                          number(c.bulk_viscosity_linear),
                          number(c.bulk_viscosity_quadratic),
                          number(c.history_interval_ms),
                          choices_of(kHourglassForms),
                          choices_of(kFormulations),
                          text_of(kHourglassForms, c.hourglass_form),
                          text_of(kFormulations, c.element_formulation),
                          c.end_at_first_erosion ? "true" : "false"};
  }();
  return d;
}

const KeyTable<CommonKeys>& common_table() {
  const CommonDefaults& d = common_defaults();
  using K = CommonKeys;
  static const KeyTable<CommonKeys> table({
      {{"time_step_safety", KeyKind::number, d.time_step_safety, "-",
        "factor on the stable time step of the stiffest element", 0.01, 1.0},
       &K::time_step_safety},
      {{"hourglass_form", KeyKind::choice, d.hourglass_form, "-",
        "Flanagan-Belytschko hourglass control form", 0, 0, d.hourglass_forms},
       &K::hourglass_form},
      {{"element_formulation", KeyKind::choice, d.element_formulation, "-",
        "hex8 formulation: one-point with hourglass control (LS-DYNA ELFORM 1) or fully "
        "integrated, selectively reduced (ELFORM 2: 2x2x2 points, F-bar, no hourglass modes)",
        0, 0, d.formulations},
       &K::element_formulation},
      {{"formulation_blocks", KeyKind::text, "all", "-",
        "element blocks that take element_formulation, comma-separated (all: every block); "
        "the others are one-point"},
       &K::formulation_blocks},
      {{"hourglass_coefficient", KeyKind::number, d.hourglass_coefficient, "-",
        "hourglass coefficient (LS-DYNA default 0.1)", 0.0, 1.0},
       &K::hourglass_coefficient},
      {{"bulk_viscosity_linear", KeyKind::number, d.bulk_viscosity_linear, "-",
        "linear bulk viscosity coefficient", 0.0, 1.0},
       &K::bulk_viscosity_linear},
      {{"bulk_viscosity_quadratic", KeyKind::number, d.bulk_viscosity_quadratic, "-",
        "quadratic bulk viscosity coefficient", 0.0, 10.0},
       &K::bulk_viscosity_quadratic},
      {{"end_at_first_erosion", KeyKind::boolean, d.end_at_first_erosion, "-",
        "end the run when the first element erodes"},
       &K::end_at_first_erosion},
      {{"history_interval_ms", KeyKind::number, d.history_interval_ms, "ms",
        "time between history rows", 1e-6, 1e6},
       &K::history_interval_ms},
      {{"subcycle_max", KeyKind::integer, "1", "-",
        "time-step subcycling (LS-DYNA *CONTROL_SUBCYCLE): the largest multiple of the run's "
        "step an element group may take, 1 (off), 2 or 4",
        1, 4},
       &K::subcycle_max},
      {{"field_interval_ms", KeyKind::number, "0.2", "ms",
        "time between VTU field frames (0: none)", 0.0, 1e6},
       &K::field_interval_ms},
      {{"material_normal", KeyKind::text, "layer", "-",
        "the skin's normal N for a transversely isotropic set (-ti): layer (each element's "
        "layer normal, the skin surface's) or x,y,z (one direction for every element)"},
       &K::material_normal},
  });
  return table;
}

} // namespace

const std::vector<Setup>& setups() {
  static const std::vector<Setup> all{single_element_setup(), dogbone_setup(), indentation_setup(),
                                      sam_relaxation_setup(), sam_impact_setup()};
  return all;
}

const Setup& find_setup(std::string_view name) {
  std::vector<std::string_view> names;
  for (const Setup& s : setups()) {
    if (s.name == name) {
      return s;
    }
    names.push_back(s.name);
  }
  throw std::invalid_argument(
      fmt::format("unknown set-up '{}': expected one of {}", name, fmt::join(names, ", ")));
}

std::vector<CaseKey> all_keys(const Setup& setup) {
  std::vector<CaseKey> keys{
      {"setup", KeyKind::text, setup.name, "-", setup.description},
      {"material", KeyKind::text, "skin-average", "-",
       "built-in set (dermadyn material list) or a material file, relative to the case file"}};
  keys.insert(keys.end(), setup.keys.begin(), setup.keys.end());
  for (CaseKey k : common_table().keys()) {
    for (const auto& [name, value] : setup.common_defaults) {
      if (k.key == name) {
        k.default_value = value; // static storage: a literal of the set-up
      }
    }
    keys.push_back(std::move(k));
  }
  return keys;
}

std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    std::string name = list.substr(start, comma - start);
    const auto first = name.find_first_not_of(' ');
    const auto last = name.find_last_not_of(' ');
    names.push_back(first == std::string::npos ? std::string()
                                               : name.substr(first, last - first + 1));
    start = comma + 1;
  }
  return names;
}

namespace {

std::vector<tensor::Vec3> material_normals_from(const std::string& text) {
  if (text == "layer") {
    return {};
  }
  const std::vector<std::string> parts = split_names(text);
  std::array<double, 3> n{};
  bool ok = parts.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    char* end = nullptr;
    n[i] = std::strtod(parts[i].c_str(), &end);
    ok = !parts[i].empty() && end == parts[i].c_str() + parts[i].size() && std::isfinite(n[i]);
  }
  const tensor::Vec3 normal(n[0], n[1], n[2]);
  if (!ok || !(normal.norm() > 0.0)) {
    throw material::InvalidParameter("material_normal",
                                     "layer, or three numbers x,y,z of a nonzero direction",
                                     fmt::format("'{}'", text));
  }
  return {normal};
}

solver::Controls controls_from(const CommonKeys& k) {
  solver::Controls c = case_controls();
  c.time_step_safety = k.time_step_safety;
  c.hourglass_form = value_of(kHourglassForms, k.hourglass_form);
  c.element_formulation = value_of(kFormulations, k.element_formulation);
  if (k.formulation_blocks != "all") {
    c.formulation_blocks = split_names(k.formulation_blocks);
  }
  c.hourglass_coefficient = k.hourglass_coefficient;
  c.bulk_viscosity_linear = k.bulk_viscosity_linear;
  c.bulk_viscosity_quadratic = k.bulk_viscosity_quadratic;
  c.end_at_first_erosion = k.end_at_first_erosion;
  c.history_interval_ms = k.history_interval_ms;
  if (k.subcycle_max == 3) {
    throw material::InvalidParameter("subcycle_max", "1 (off), 2 or 4", "3");
  }
  c.subcycle_max = static_cast<int>(k.subcycle_max);
  return c;
}

} // namespace

solver::Controls case_controls() {
  solver::Controls c;
  c.end_at_first_erosion = true;
  return c;
}

CommonKeys common_keys(const CaseValues& values) {
  return common_table().read(values);
}

void apply_common_keys(const CaseValues& v, solver::Model& model) {
  const CommonKeys k = common_keys(v);
  model.controls = controls_from(k);
  model.material_normals = material_normals_from(k.material_normal);
}

void check_block_names(const mesh::Mesh& mesh, const std::string& key,
                       const std::vector<std::string>& listed, const std::string& keyword) {
  std::vector<std::string> names;
  for (const mesh::ElementBlock& b : mesh.blocks) {
    names.push_back(b.name);
  }
  for (const std::string& name : listed) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw material::InvalidParameter(
          key,
          fmt::format("{}, or block names of this set-up separated by commas ({})", keyword,
                      fmt::join(names, ", ")),
          fmt::format("'{}'", name));
    }
  }
}

void check_controls(const solver::Model& model) {
  check_block_names(model.mesh, "formulation_blocks", model.controls.formulation_blocks, "all");
}

} // namespace dermadyn::setups
