#pragma once
/// @file lsdyna_card.hpp
/// The skin law as LS-DYNA's user material 41 (lsdyna/umat_skin.f): its constants array, its
/// history count and its *MAT_USER_DEFINED_MATERIAL_MODELS card. One source for the layout the
/// Fortran reads (the comment at the top of umat_skin.f states it too; the harness test checks
/// them against each other).

#include "material/qlv_ogden_damage.hpp"

#include <array>
#include <string>
#include <vector>

namespace dermadyn::io {

/// Most Ogden and Prony terms the user material takes.
inline constexpr std::size_t kUmatOgdenTerms = 4;
inline constexpr std::size_t kUmatPronyTerms = 8;
/// Constants of the card (LMC <= 48).
inline constexpr std::size_t kUmatConstants = 36;

/// cm(1..36) of umat_skin.f for `law` in dermadyn's units (mm, ms, g, N, MPa; Prony rates
/// 1/ms). Throws std::invalid_argument for a law the user material does not cover: the
/// transversely isotropic skin (its normal would need the card's material axes), more than 4
/// Ogden or 8 Prony terms.
[[nodiscard]] std::vector<double> umat_constants(const material::QlvOgdenDamage& law);
/// NHV: 6 + 6 n_prony + 2 (elastic stress, Prony terms, largest stretch, damage).
[[nodiscard]] int umat_history_count(const material::QlvOgdenDamage& law);
/// A complete *MAT_USER_DEFINED_MATERIAL_MODELS card (fixed format, 10-character fields) with
/// material id `mid`: MT 41, LMC, NHV, IBULK 1, IG 2, IFAIL 1, IHYPER 1, then the constants,
/// with comment lines naming each and the unit system; `width` 20 for a long-format deck.
/// Throws as umat_constants.
[[nodiscard]] std::string lsdyna_user_material_card(const material::QlvOgdenDamage& law, int mid,
                                                    int width = 10);
/// LS-DYNA's code for a set of held translations (*NODE TC, *MAT_RIGID CON1): 0 none, 1 x,
/// 2 y, 3 z, 4 x and y, 5 y and z, 6 z and x, 7 all; held_translations is its inverse (code
/// 0 to 7).
[[nodiscard]] int translation_code(const std::array<bool, 3>& held);
[[nodiscard]] std::array<bool, 3> held_translations(int code);
/// `text` as comment lines ("$ ..."), wrapped at word boundaries to 80 characters.
[[nodiscard]] std::string lsdyna_comment(const std::string& text);
/// `value` in at most `width` characters (10: a fixed-format field; 16 or 20 for *NODE and
/// *DEFINE_CURVE) with as many significant digits as fit, always written as a real (with a
/// point or an exponent); throws std::invalid_argument if none fits.
[[nodiscard]] std::string lsdyna_field(double value, std::size_t width = 10);

} // namespace dermadyn::io
