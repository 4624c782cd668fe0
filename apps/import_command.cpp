/// dermadyn import lsdyna — reads an LS-DYNA keyword deck in a declared unit system and writes
/// what dermadyn makes of it: DIR/import.md (parts as blocks with their laws and formulation,
/// rigid bodies with their surfaces and masses, sets, conditions, contacts, controls, the
/// choices made and every unsupported keyword) and, with --write-deck, DIR/STEM.k, the model in
/// dermadyn's units (long format). A deck whose unsupported keywords change the mechanics is
/// refused after the report is written. `dermadyn run DECK.k --units U` runs a deck directly.
///
///   dermadyn import lsdyna region.k --units mm-s-t-N-MPa --out region
///   dermadyn run region.k --units mm-s-t-N-MPa --out region-run

#include "apps/commands.hpp"
#include "cases/lsdyna_deck.hpp"
#include "cases/lsdyna_import.hpp"
#include "io/output_file.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <memory>

namespace dermadyn::apps {
namespace {

struct ImportArgs {
  std::string deck;
  std::string units;
  std::string out;
  bool write_deck = false;
};

std::string report(const cases::ImportedDeck& d, const ImportArgs& a) {
  const solver::Model& m = d.model;
  std::string r = fmt::format("# dermadyn import lsdyna: {}\n\n", a.deck);
  r += fmt::format("Title: {}\n\nUnits: {} converted to mm, ms, g, N, MPa.\n\n", d.title, a.units);
  r += "Files read:\n";
  for (const std::string& f : d.files) {
    r += fmt::format("- {}\n", f);
  }
  r += fmt::format("\n{} nodes, {} solids in {} block(s), {} rigid bod(ies), {} node set(s)\n\n",
                   m.mesh.node_count(), m.mesh.element_count(), m.mesh.blocks.size(),
                   m.bodies.size(), m.mesh.node_sets.size());
  r += "| block | elements | material (law) | formulation |\n|---|---|---|---|\n";
  for (const mesh::ElementBlock& b : m.mesh.blocks) {
    const material::Material& law = m.materials[static_cast<std::size_t>(b.material)];
    r += fmt::format("| {} | {} | {} ({}) | {} |\n", b.name, b.elements.size(), material::name(law),
                     material::law_key(law),
                     m.controls.selective(b.name) ? "selectively reduced" : "one-point");
  }
  r += "\n| rigid body | surface | mass (g) | initial velocity (mm/ms) | motions |\n"
       "|---|---|---|---|---|\n";
  for (const solver::RigidBody& b : m.bodies) {
    const tensor::Vec3& v = b.initial_velocity_mm_per_ms;
    r += fmt::format("| {} | {} | {:.6g} | {:.6g}, {:.6g}, {:.6g} | {} |\n", b.name,
                     solver::shape_kind(b.shape), b.mass_g, v(0), v(1), v(2), b.motions.size());
  }
  r += fmt::format("\n{} fixed, {} velocity, {} displacement condition(s), {} initial "
                   "velocit(ies), {} contact(s); end time {:g} ms, history every {:g} ms\n",
                   m.fixed.size(), m.velocities.size(), m.displacements.size(),
                   m.initial_velocities.size(), m.contacts.size(), m.controls.end_time_ms,
                   m.controls.history_interval_ms);
  r += "\n## Choices made\n\n";
  for (const std::string& n : d.notes) {
    r += fmt::format("- {}\n", n);
  }
  r += "\n## Unsupported keywords\n\n";
  for (const std::string& l : cases::unsupported_lines(d)) {
    r += fmt::format("- {}\n", l);
  }
  return r;
}

int import_lsdyna(const ImportArgs& a) {
  const cases::ImportedDeck d = cases::import_lsdyna(a.deck, io::deck_units(a.units));
  std::filesystem::create_directories(a.out);
  const std::filesystem::path stem = std::filesystem::path(a.deck).stem();
  io::write_file(std::filesystem::path(a.out) / "import.md", report(d, a));
  cases::refuse_unsupported(d);
  std::string wrote = fmt::format("{}/import.md", a.out);
  if (a.write_deck) {
    const std::filesystem::path deck = std::filesystem::path(a.out) / (stem.string() + ".k");
    const cases::DeckSource source{fmt::format("{} (imported)", d.title.substr(0, 60)), a.deck,
                                   d.field_interval_ms, true};
    io::write_file(deck, cases::lsdyna_deck(d.model, source));
    wrote += fmt::format(" and {} (mm-ms-g-N-MPa)", deck.string());
  }
  fmt::print("imported {} ({}): {} nodes, {} solids, {} block(s), {} rigid bod(ies); wrote {}\n",
             a.deck, a.units, d.model.mesh.node_count(), d.model.mesh.element_count(),
             d.model.mesh.blocks.size(), d.model.bodies.size(), wrote);
  return 0;
}

} // namespace

void add_import_command(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("import", "Read another solver's model");
  cmd->require_subcommand(1);
  auto args = std::make_shared<ImportArgs>();
  CLI::App* lsdyna = cmd->add_subcommand(
      "lsdyna",
      "Read an LS-DYNA keyword deck and report what dermadyn makes of it (DIR/import.md)");
  lsdyna->add_option("deck", args->deck, "keyword deck (.k)")->required();
  lsdyna->add_option("--units", args->units, "the deck's unit system: " + io::deck_unit_names())
      ->required();
  lsdyna->add_option("--out", args->out, "output folder")->required();
  lsdyna->add_flag("--write-deck", args->write_deck,
                   "also write DIR/STEM.k: the model in dermadyn's units (long format)");
  lsdyna->callback([args, &action] { action = [args] { return import_lsdyna(*args); }; });
}

} // namespace dermadyn::apps
