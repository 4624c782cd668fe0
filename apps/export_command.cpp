/// dermadyn export lsdyna — writes a case's model as a complete LS-DYNA keyword deck (fixed
/// format, mm-ms-g-N-MPa): nodes, solids, parts, sections, hourglass, the skin as user
/// material 41 (lsdyna/umat_skin.f), the sub-tissues as *MAT_OGDEN_RUBBER, rigid bodies as
/// *MAT_RIGID shells with their mass or motion, node sets, SPCs, contacts, controls and
/// databases. The card-by-card mapping: docs/lsdyna-export.md.
///
///   dermadyn new indentation > di.yaml
///   dermadyn export lsdyna di.yaml --out di-deck
///   -> wrote di-deck/di.k: 1938 nodes, 1200 solids, 3 rigid bodies (...)

#include "apps/commands.hpp"
#include "cases/case_file.hpp"
#include "cases/lsdyna_deck.hpp"
#include "io/output_file.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <memory>

namespace dermadyn::apps {
namespace {

struct ExportArgs {
  std::string case_file;
  std::string out;
  bool long_format = false;
};

int export_lsdyna(const ExportArgs& a) {
  const cases::LoadedCase loaded = cases::load_case(a.case_file);
  const solver::Model& model = loaded.run.model;
  const std::filesystem::path stem = std::filesystem::path(a.case_file).stem();
  const cases::DeckSource source{fmt::format("dermadyn {}: {}", loaded.setup->name, stem.string()),
                                 a.case_file, loaded.common.field_interval_ms, a.long_format};
  const std::string deck = cases::lsdyna_deck(model, source);
  std::filesystem::create_directories(a.out);
  const std::filesystem::path path = std::filesystem::path(a.out) / (stem.string() + ".k");
  io::write_file(path, deck);
  fmt::print("wrote {}: {} nodes, {} solids, {} rigid bodies ({}; units mm, ms, g, N, MPa)\n",
             path.string(), model.mesh.node_count(), model.mesh.element_count(),
             model.bodies.size(), loaded.setup->name);
  return 0;
}

} // namespace

void add_export_command(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("export", "Write a case's model for another solver");
  cmd->require_subcommand(1);
  auto args = std::make_shared<ExportArgs>();
  CLI::App* lsdyna =
      cmd->add_subcommand("lsdyna", "Write a case as an LS-DYNA keyword deck (DIR/CASE.k)");
  lsdyna->add_option("case", args->case_file, "case file (.yaml)")->required();
  lsdyna->add_option("--out", args->out, "output folder")->required();
  lsdyna->add_flag("--long", args->long_format,
                   "long format (LONG=Y, 20-character fields): numbers keep their digits");
  lsdyna->callback([args, &action] { action = [args] { return export_lsdyna(*args); }; });
}

} // namespace dermadyn::apps
