#pragma once
/// @file path.hpp
/// Loading paths of the material-point driver: piecewise-linear histories of the axial
/// stretch at a constant engineering strain rate, with holds.

#include <string>
#include <string_view>
#include <vector>

namespace dermadyn::point {

/// Kinds of loading path.
enum class PathKind {
  uniaxial,        ///< axial stretch prescribed, lateral stresses solved to zero
  uniaxial_strain, ///< axial stretch prescribed, lateral stretches held at 1
  equibiaxial,     ///< two in-plane stretches prescribed, the normal stress solved to zero
  relaxation,      ///< uniaxial step-holds to each level in turn
  load_unload,     ///< uniaxial load to each level and back to 1, repeated for cycles
};

/// Which lateral condition a path imposes.
enum class Lateral { free_uniaxial, fixed, free_normal };

/// How a path loads a law with a material normal N (the transversely isotropic skin): the axial
/// stretch in the skin's plane (N normal to it: the lateral stretches in the plane and along N
/// are solved separately) or along N (through the thickness). A law without a normal responds
/// the same either way.
enum class Direction { in_plane, through_thickness };

[[nodiscard]] std::string_view direction_key(Direction direction);
/// Parses "in-plane" or "through-thickness"; throws std::invalid_argument naming both.
[[nodiscard]] Direction parse_direction(std::string_view key);

[[nodiscard]] std::string_view path_key(PathKind kind);
/// Parses "uniaxial", "uniaxial-strain", ...; throws std::invalid_argument listing the keys.
[[nodiscard]] PathKind parse_path(std::string_view key);
[[nodiscard]] Lateral lateral_condition(PathKind kind);
/// True for the monotonic tension paths that report UTS and failure.
[[nodiscard]] bool is_tension(PathKind kind);

/// Everything that defines a path. Units: rate in 1/s (engineering strain rate), time ms.
struct PathOptions {
  PathKind kind = PathKind::uniaxial;
  double rate_per_s = 180.0;
  std::vector<double> stretches{1.7}; ///< target levels (one for monotonic paths)
  double hold_ms = 0.0;               ///< hold after each level (relaxation) or cycle
  int steps = 1000;                   ///< increments per ramp and per hold
  int cycles = 1;                     ///< repeats of the level list (load-unload)
  Direction direction = Direction::in_plane;
};

/// One straight piece of the history: the axial stretch goes linearly to `stretch` over
/// `duration_ms` in `steps` increments, uniformly (ramps) or geometrically growing (holds, so
/// that the fast Prony terms are resolved at the start of the hold).
struct Segment {
  double stretch;
  double duration_ms;
  int steps;
  bool geometric;
};

/// The most rows a path may have (about 1 GB of CSV): more is refused by validate().
inline constexpr double kMaxPathRows = 1.0e7;

/// Throws std::invalid_argument for a non-positive rate or stretch, negative hold, fewer than
/// one step, a path whose level count does not fit its kind, or an equibiaxial path through the
/// thickness (its two stretched axes lie in the skin's plane).
void validate(const PathOptions& options);
/// The segments of a validated path, starting from stretch 1 at t = 0.
[[nodiscard]] std::vector<Segment> segments(const PathOptions& options);
/// The time increments of a segment (sum = duration); the first one of a geometric segment
/// equals `first_dt_ms`.
[[nodiscard]] std::vector<double> increments(const Segment& s, double first_dt_ms);

} // namespace dermadyn::point
