/// dermadyn material — lists the built-in parameter sets, prints one as a material file, or
/// writes it to a file that `dermadyn point --material FILE.yaml` reads back unchanged.
///
///   dermadyn material list
///   dermadyn material show skin-average-c
///   dermadyn material write skin-upper --out my-skin.yaml

#include "apps/commands.hpp"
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

int write_material(const std::string& which, const std::string& out) {
  const std::string text = io::material_yaml(io::resolve_material(which));
  if (out.empty()) {
    fmt::print("{}", text);
    return 0;
  }
  io::write_file(out, text);
  fmt::print("wrote {}\n", out);
  return 0;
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
}

} // namespace dermadyn::apps
