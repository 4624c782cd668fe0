#pragma once
/// @file deck_case.hpp
/// An LS-DYNA keyword deck as a case `run_case` runs (`dermadyn run DECK.k --units U`): the
/// imported model with no set-up probes, so its history.csv holds the columns every run has
/// (energies, reactions, rigid bodies, contact forces) under the deck's set and part titles.

#include "cases/case_file.hpp"
#include "cases/lsdyna_import.hpp"

#include <filesystem>
#include <string>

namespace dermadyn::cases {

/// Whether `path` names a keyword deck (.k, .key, .dyn, .kw) rather than a case file.
[[nodiscard]] bool is_keyword_deck(const std::filesystem::path& path);

/// The set-up a deck's case names: "lsdyna-deck", with no keys of its own.
[[nodiscard]] const setups::Setup& deck_setup();

/// Imports `path` (io::InputError as import_lsdyna; refused as refuse_unsupported) and wraps it.
[[nodiscard]] LoadedCase load_deck_case(const std::string& path, const io::DeckUnits& units);

} // namespace dermadyn::cases
