#include "point/path.hpp"

#include <array>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::point {
namespace {

struct PathName {
  PathKind kind;
  std::string_view key;
};
constexpr std::array<PathName, 5> kPaths{{{PathKind::uniaxial, "uniaxial"},
                                          {PathKind::uniaxial_strain, "uniaxial-strain"},
                                          {PathKind::equibiaxial, "equibiaxial"},
                                          {PathKind::relaxation, "relaxation"},
                                          {PathKind::load_unload, "load-unload"}}};

/// Ramp duration at an engineering strain rate given in 1/s, in ms.
double ramp_ms(double from, double to, double rate_per_s) {
  return std::abs(to - from) / (rate_per_s * 1.0e-3);
}

} // namespace

std::string_view path_key(PathKind kind) {
  for (const PathName& p : kPaths) {
    if (p.kind == kind) {
      return p.key;
    }
  }
  return "unknown";
}

PathKind parse_path(std::string_view key) {
  for (const PathName& p : kPaths) {
    if (p.key == key) {
      return p.kind;
    }
  }
  throw std::invalid_argument(fmt::format(
      "unknown path '{}': expected uniaxial, uniaxial-strain, equibiaxial, relaxation or "
      "load-unload",
      key));
}

std::string_view direction_key(Direction direction) {
  return direction == Direction::in_plane ? "in-plane" : "through-thickness";
}

Direction parse_direction(std::string_view key) {
  for (const Direction d : {Direction::in_plane, Direction::through_thickness}) {
    if (key == direction_key(d)) {
      return d;
    }
  }
  throw std::invalid_argument(
      fmt::format("--direction: expected in-plane or through-thickness, found '{}'", key));
}

Lateral lateral_condition(PathKind kind) {
  switch (kind) {
  case PathKind::uniaxial_strain:
    return Lateral::fixed;
  case PathKind::equibiaxial:
    return Lateral::free_normal;
  default:
    return Lateral::free_uniaxial;
  }
}

bool is_tension(PathKind kind) {
  return kind == PathKind::uniaxial || kind == PathKind::uniaxial_strain ||
         kind == PathKind::equibiaxial;
}

void validate(const PathOptions& o) {
  if (!(o.rate_per_s > 0.0) || !std::isfinite(o.rate_per_s)) {
    throw std::invalid_argument(fmt::format(
        "--rate-per-s: expected a positive strain rate in 1/s, found {}", o.rate_per_s));
  }
  if (o.stretches.empty()) {
    throw std::invalid_argument("--stretch: expected at least one stretch level, found none");
  }
  for (double s : o.stretches) {
    if (!(s > 0.0) || !std::isfinite(s) || s == 1.0) {
      throw std::invalid_argument(
          fmt::format("--stretch: expected positive stretches other than 1, found {}", s));
    }
  }
  if (is_tension(o.kind) && o.stretches.size() != 1) {
    throw std::invalid_argument(fmt::format("--stretch: path {} takes one level, found {}",
                                            path_key(o.kind), o.stretches.size()));
  }
  if (!(o.hold_ms >= 0.0) || !std::isfinite(o.hold_ms)) {
    throw std::invalid_argument(
        fmt::format("--hold-ms: expected a hold time >= 0 ms, found {}", o.hold_ms));
  }
  if (o.kind == PathKind::relaxation && o.hold_ms == 0.0) {
    throw std::invalid_argument("--hold-ms: a relaxation path needs a hold time > 0 ms, found 0");
  }
  if (o.kind == PathKind::equibiaxial && o.direction == Direction::through_thickness) {
    throw std::invalid_argument("--direction: expected in-plane for the equibiaxial path (its "
                                "two stretched axes are the skin's plane), found "
                                "through-thickness");
  }
  if (o.steps < 1) {
    throw std::invalid_argument(fmt::format("--steps: expected >= 1, found {}", o.steps));
  }
  if (o.cycles < 1) {
    throw std::invalid_argument(fmt::format("--cycles: expected >= 1, found {}", o.cycles));
  }
  // Counted before anything is allocated: every row is kept in memory and written to the CSV.
  const double holds = o.hold_ms > 0.0 ? 1.0 : 0.0;
  const double levels = double(o.stretches.size());
  const double segment_count = o.kind == PathKind::load_unload  ? o.cycles * levels * (2.0 + holds)
                               : o.kind == PathKind::relaxation ? levels * (1.0 + holds)
                                                                : 1.0 + holds;
  if (const double rows = double(o.steps) * segment_count; rows > kMaxPathRows) {
    throw std::invalid_argument(fmt::format(
        "--steps, --cycles: expected at most {:g} rows in all, found {:g} ({} steps in each of "
        "{:g} ramps and holds)",
        kMaxPathRows, rows, o.steps, segment_count));
  }
}

std::vector<Segment> segments(const PathOptions& o) {
  std::vector<Segment> out;
  double at = 1.0;
  const auto ramp_to = [&](double target) {
    out.push_back({target, ramp_ms(at, target, o.rate_per_s), o.steps, false});
    at = target;
  };
  const auto hold = [&] {
    if (o.hold_ms > 0.0) {
      out.push_back({at, o.hold_ms, o.steps, true});
    }
  };
  switch (o.kind) {
  case PathKind::relaxation:
    for (double level : o.stretches) {
      ramp_to(level);
      hold();
    }
    break;
  case PathKind::load_unload:
    for (int c = 0; c < o.cycles; ++c) {
      for (double level : o.stretches) {
        ramp_to(level);
        ramp_to(1.0);
        hold();
      }
    }
    break;
  default:
    ramp_to(o.stretches.front());
    hold();
  }
  return out;
}

std::vector<double> increments(const Segment& s, double first_dt_ms) {
  const double uniform = s.duration_ms / s.steps;
  std::vector<double> dt(static_cast<std::size_t>(s.steps), uniform);
  if (!s.geometric || !(first_dt_ms < uniform)) {
    return dt;
  }
  // Ratio r with first_dt (r^n - 1) / (r - 1) = duration, by bisection on r in (1, 2^(64/n)).
  const double n = s.steps;
  const auto total = [&](double r) { return first_dt_ms * (std::pow(r, n) - 1.0) / (r - 1.0); };
  double lo = 1.0 + 1.0e-12;
  double hi = std::pow(2.0, 64.0 / n) + 1.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (total(mid) < s.duration_ms ? lo : hi) = mid;
  }
  double step = first_dt_ms;
  double sum = 0.0;
  for (double& d : dt) {
    d = step;
    sum += step;
    step *= lo;
  }
  dt.back() += s.duration_ms - sum; // close the segment exactly
  return dt;
}

} // namespace dermadyn::point
