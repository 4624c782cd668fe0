#include "setups/setup.hpp"

#include "setups/dogbone.hpp"
#include "setups/indentation.hpp"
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

const std::vector<CaseKey>& common_keys() {
  static const std::vector<CaseKey> keys{
      {"time_step_safety", KeyKind::number, "0.9", "-",
       "factor on the stable time step of the stiffest element", 0.01, 1.0},
      {"hourglass_form", KeyKind::choice, "viscous", "-",
       "Flanagan-Belytschko hourglass control form", 0, 0, "viscous|stiffness"},
      {"element_formulation", KeyKind::choice, "one-point", "-",
       "hex8 formulation: one-point with hourglass control (LS-DYNA ELFORM 1) or fully "
       "integrated, selectively reduced (ELFORM 2: 2x2x2 points, F-bar, no hourglass modes)",
       0, 0, "one-point|selective-reduced"},
      {"formulation_blocks", KeyKind::text, "all", "-",
       "element blocks that take element_formulation, comma-separated (all: every block); "
       "the others are one-point"},
      {"hourglass_coefficient", KeyKind::number, "0.1", "-",
       "hourglass coefficient (LS-DYNA default 0.1)", 0.0, 1.0},
      {"bulk_viscosity_linear", KeyKind::number, "0.06", "-", "linear bulk viscosity coefficient",
       0.0, 1.0},
      {"bulk_viscosity_quadratic", KeyKind::number, "1.5", "-",
       "quadratic bulk viscosity coefficient", 0.0, 10.0},
      {"end_at_first_erosion", KeyKind::boolean, "true", "-",
       "end the run when the first element erodes"},
      {"history_interval_ms", KeyKind::number, "0.01", "ms", "time between history rows", 1e-6,
       1e6},
      {"field_interval_ms", KeyKind::number, "0.2", "ms", "time between VTU field frames (0: none)",
       0.0, 1e6},
      {"material_normal", KeyKind::text, "layer", "-",
       "the skin's normal N for a transversely isotropic set (-ti): layer (each element's layer "
       "normal, the skin surface's) or x,y,z (one direction for every element)"},
  };
  return keys;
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
  for (CaseKey k : common_keys()) {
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

std::vector<tensor::Vec3> material_normals_from(const CaseValues& v) {
  const std::string& text = v.text("material_normal");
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

solver::Controls controls_from(const CaseValues& v) {
  solver::Controls c;
  c.time_step_safety = v.number("time_step_safety");
  c.hourglass_form = v.text("hourglass_form") == "stiffness" ? solver::HourglassForm::stiffness
                                                             : solver::HourglassForm::viscous;
  c.element_formulation = v.text("element_formulation") == "selective-reduced"
                              ? solver::ElementFormulation::selective_reduced
                              : solver::ElementFormulation::one_point;
  if (const std::string& blocks = v.text("formulation_blocks"); blocks != "all") {
    c.formulation_blocks = split_names(blocks);
  }
  c.hourglass_coefficient = v.number("hourglass_coefficient");
  c.bulk_viscosity_linear = v.number("bulk_viscosity_linear");
  c.bulk_viscosity_quadratic = v.number("bulk_viscosity_quadratic");
  c.end_at_first_erosion = v.boolean("end_at_first_erosion");
  c.history_interval_ms = v.number("history_interval_ms");
  return c;
}

} // namespace

void apply_common_keys(const CaseValues& v, solver::Model& model) {
  model.controls = controls_from(v);
  model.material_normals = material_normals_from(v);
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
