#pragma once
/// @file lsdyna_import.hpp
/// An LS-DYNA keyword deck as a solver model: the keyword subset of solid impact models
/// (docs/lsdyna-import.md lists each keyword and field it reads and what it refuses), in a
/// declared unit system converted to dermadyn's mm, ms, g, N, MPa.
///
///   const cases::ImportedDeck d = cases::import_lsdyna("region.k",
///   io::deck_units("mm-s-t-N-MPa")); cases::refuse_unsupported(d);  // keywords that change the
///   mechanics stop here
///
/// Deformable parts become element blocks (one per *PART, in deck order, named by its title);
/// rigid parts (*MAT_RIGID) become rigid bodies with an analytic surface: the exporter's
/// `dermadyn-shape` comment, or else a sphere or a plane fitted to the part's nodes.

#include "cases/lsdyna_tables.hpp"
#include "solver/model.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace dermadyn::cases {

struct ImportedDeck {
  solver::Model model;
  std::string title;
  double field_interval_ms = 0.0; ///< *DATABASE_BINARY_D3PLOT's DT (0: none)
  std::vector<std::string> files; ///< the deck and its includes
  /// Keywords read past: `mechanical` ones stop refuse_unsupported.
  std::vector<deck::Keyword> unsupported;
  /// How the deck was taken where a choice was made (a default, a fitted shape).
  std::vector<std::string> notes;
};

/// Reads and assembles the deck. Throws io::InputError (file, line, keyword and field) for a bad
/// card, an unknown id, a mesh the solver cannot take.
[[nodiscard]] ImportedDeck import_lsdyna(const std::filesystem::path& path,
                                         const io::DeckUnits& units);

/// One line per unsupported keyword: "*NAME: COUNT, first at FILE:LINE (ignored: no mechanics)"
/// or "(refused: changes the mechanics)".
[[nodiscard]] std::vector<std::string> unsupported_lines(const ImportedDeck& deck);

/// Throws io::InputError at the first unsupported keyword that changes the mechanics, the message
/// listing every one.
void refuse_unsupported(const ImportedDeck& deck);

} // namespace dermadyn::cases
