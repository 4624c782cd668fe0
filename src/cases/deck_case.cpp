#include "cases/deck_case.hpp"

#include <algorithm>
#include <cctype>

namespace dermadyn::cases {

bool is_keyword_deck(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".k" || ext == ".key" || ext == ".dyn" || ext == ".kw";
}

const setups::Setup& deck_setup() {
  static const setups::Setup kDeck{"lsdyna-deck",
                                   "an LS-DYNA keyword deck (dermadyn import lsdyna)",
                                   "docs/lsdyna-import.md",
                                   {},
                                   nullptr};
  return kDeck;
}

LoadedCase load_deck_case(const std::string& path, const io::DeckUnits& units) {
  ImportedDeck imported = import_lsdyna(path, units);
  refuse_unsupported(imported);
  LoadedCase loaded;
  loaded.path = path;
  loaded.setup = &deck_setup();
  loaded.common.field_interval_ms = imported.field_interval_ms; // what the runner reads
  std::string names;
  for (const material::Material& m : imported.model.materials) {
    names += (names.empty() ? "" : ", ") + material::name(m);
  }
  loaded.material_name = names;
  loaded.run.model = std::move(imported.model);
  loaded.run.probe = {{}, [](const solver::ExplicitSolver&, const solver::HistoryRow&) {
                        return std::vector<double>{};
                      }};
  loaded.run.summary = [](const std::vector<double>&, const std::vector<std::vector<double>>&) {
    return setups::SummaryEntries{};
  };
  return loaded;
}

} // namespace dermadyn::cases
