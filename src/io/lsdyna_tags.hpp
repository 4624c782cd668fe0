#pragma once
/// @file lsdyna_tags.hpp
/// Exact values in a deck's comments: what LS-DYNA's cards cannot carry bit for bit (an
/// analytic rigid surface, the decoupled Ogden-Prony law's own parameters, the block a part
/// belongs to) written as '$' lines under 80 characters that LS-DYNA skips and
/// `dermadyn import` reads back:
///
///   $ dermadyn-shape: sphere          (the tag's name and kind)
///   $ dermadyn-shape+ 0 0 12.5        (its numbers, 17 digits, three to a line)
///   $ dermadyn-shape+ 5

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dermadyn::io {

/// The tags the exporter writes: a rigid part's surface, a *MAT_OGDEN_RUBBER's dermadyn
/// parameters (Poisson ratio, n, mu_j alpha_j..., n, g_i beta_i... in mm, ms, g, N, MPa), the
/// block of a solid part.
inline constexpr std::string_view kShapeTag = "dermadyn-shape";
inline constexpr std::string_view kLawTag = "dermadyn-law";
inline constexpr std::string_view kBlockTag = "dermadyn-block";

struct CommentTag {
  std::string kind;
  std::vector<double> values;
};

/// The comment lines (text after the '$') of tag `name` ("dermadyn-shape").
[[nodiscard]] std::vector<std::string> tag_lines(std::string_view name, std::string_view kind,
                                                 std::span<const double> values);
/// Tag `name` among a keyword's comments; nullopt when there is none. Throws
/// std::invalid_argument for numbers that do not read.
[[nodiscard]] std::optional<CommentTag> read_tag(std::span<const std::string_view> comments,
                                                 std::string_view name);

} // namespace dermadyn::io
