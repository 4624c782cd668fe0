#pragma once
/// @file lsdyna_deck.hpp
/// A solver model as a complete LS-DYNA keyword deck in fixed format (10-character fields;
/// *NODE 8/16/16/16/8/8; *ELEMENT_SOLID and *ELEMENT_SHELL 8-character fields; *DEFINE_CURVE
/// points 20/20), in dermadyn's consistent units mm, ms, g, N, MPa. docs/lsdyna-export.md maps
/// each piece of the model to its card and field and lists what has no LS-DYNA equivalent.
///
///   dermadyn export lsdyna di.yaml --out di-deck   ->  di-deck/di.k
///
/// The skin is user material 41 (lsdyna/umat_skin.f, compiled into the LS-DYNA user build);
/// the decoupled sub-tissues *MAT_OGDEN_RUBBER; rigid bodies *MAT_RIGID shell parts
/// (lsdyna_rigid_shells.hpp) with *PART_INERTIA or prescribed motion.

#include "solver/model.hpp"

#include <string>

namespace dermadyn::cases {

/// Where the model came from, for the deck's title and header.
struct DeckSource {
  std::string title;     ///< *TITLE (at most 80 characters are kept)
  std::string case_file; ///< the case file it was built from
  /// *DATABASE_BINARY_D3PLOT's interval (ms); 0: a fiftieth of the end time.
  double field_interval_ms = 0.0;
  /// LONG=Y: every field 20 characters, so that numbers keep (nearly) all their digits: the
  /// form `dermadyn import` reads back to within 1e-15 of the model.
  bool long_format = false;
};

/// Thickness of the rigid bodies' shells (mm); their mid-surface lies half of it inside the
/// body, so the contact surface is dermadyn's.
inline constexpr double kRigidShellThickness = 0.1;

/// The keyword deck of `model`, *KEYWORD to *END. Throws std::invalid_argument naming the
/// material for a law LS-DYNA cannot take (the transversely isotropic skin; a skin with more
/// terms than the user material holds).
[[nodiscard]] std::string lsdyna_deck(const solver::Model& model, const DeckSource& source);

} // namespace dermadyn::cases
