/// dermadyn material — lists the built-in parameter sets, prints one as a material file, or
/// writes it to a file that `dermadyn point --material FILE.yaml` reads back unchanged.
///
///   dermadyn material list
///   dermadyn material show skin-average-c
///   dermadyn material write skin-upper --out my-skin.yaml
///   dermadyn material export-lsdyna skin-average --mid 1 --out skin.k
///     (the set as LS-DYNA user material 41, lsdyna/umat_skin.f)

#include "apps/commands.hpp"
#include "io/lsdyna_card.hpp"
#include "io/material_file.hpp"
#include "io/output_file.hpp"

#include <fmt/format.h>
#include <fstream>
#include <memory>

namespace dermadyn::apps {
namespace {

int list_materials() {
  for (const std::string& n : material::builtin_names()) {
    const material::Material m = material::builtin(n);
    if (const auto* tissue = std::get_if<material::OgdenProny>(&m)) {
      const material::OgdenPronyParameters& p = tissue->parameters();
      const material::OgdenHill elastic(p.ogden);
      fmt::print("{:<16} {:<18} G = {:.4g} MPa, nu = {:g}, K = {:.4g} MPa ({})\n", n,
                 material::law_key(m), elastic.shear_modulus_MPa(), p.ogden.poisson_ratio,
                 elastic.bulk_modulus_MPa(),
                 p.volumetric == material::Volumetric::decoupled ? "decoupled" : "hill");
      continue;
    }
    const auto& skin = std::get<material::QlvOgdenDamage>(m);
    fmt::print("{:<16} {:<18} G = {:.4g} MPa, nu = {:g}, lam* = {:g}, lam_f = {:g}\n", n,
               material::law_key(m), skin.core().elastic().shear_modulus_MPa(),
               skin.parameters().ogden.poisson_ratio, skin.parameters().damage.initiation_stretch,
               skin.parameters().damage.failure_stretch);
  }
  return 0;
}

/// Prints `text`, or writes it whole to `out` when one is given.
int print_or_write(const std::string& text, const std::string& out) {
  if (out.empty()) {
    fmt::print("{}", text);
    return 0;
  }
  io::write_file(out, text);
  fmt::print("wrote {}\n", out);
  return 0;
}

int write_material(const std::string& which, const std::string& out) {
  return print_or_write(io::material_yaml(io::resolve_material(which)), out);
}

int export_lsdyna(const std::string& which, int mid, const std::string& out) {
  const material::Material m = io::resolve_material(which);
  const auto* skin = std::get_if<material::QlvOgdenDamage>(&m);
  if (skin == nullptr) {
    throw std::invalid_argument(fmt::format(
        "{}: expected a skin set (qlv-ogden-damage) for the LS-DYNA user material, found {}; the "
        "sub-tissues' decoupled Ogden is LS-DYNA's *MAT_OGDEN_RUBBER",
        which, material::law_key(m)));
  }
  return print_or_write("*KEYWORD\n" + io::lsdyna_user_material_card(*skin, mid) + "*END\n", out);
}

} // namespace

void add_material_command(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("material", "Built-in material sets and material files");
  cmd->require_subcommand(1);
  cmd->add_subcommand("list", "List the built-in sets")->callback([&action] {
    action = [] { return list_materials(); };
  });
  auto which = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* show = cmd->add_subcommand("show", "Print a set or file as a material file");
  show->add_option("material", *which, "built-in set or FILE.yaml")->required();
  show->callback([which, &action] { action = [which] { return write_material(*which, ""); }; });
  CLI::App* write = cmd->add_subcommand("write", "Write a set to a material file");
  write->add_option("material", *which, "built-in set or FILE.yaml")->required();
  write->add_option("--out", *out, "output .yaml file")->required();
  write->callback(
      [which, out, &action] { action = [which, out] { return write_material(*which, *out); }; });
  auto mid = std::make_shared<int>(1);
  CLI::App* lsdyna = cmd->add_subcommand(
      "export-lsdyna", "Write a skin set as an LS-DYNA *MAT_USER_DEFINED_MATERIAL_MODELS card "
                       "(user material 41: lsdyna/umat_skin.f)");
  lsdyna->add_option("material", *which, "built-in skin set or FILE.yaml")->required();
  lsdyna->add_option("--mid", *mid, "material id of the card")
      ->capture_default_str()
      ->check(CLI::Range(1, 99999999));
  lsdyna->add_option("--out", *out, "output keyword file (default: print it)");
  lsdyna->callback([which, mid, out, &action] {
    action = [which, mid, out] { return export_lsdyna(*which, *mid, *out); };
  });
}

} // namespace dermadyn::apps
