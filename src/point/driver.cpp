#include "point/driver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::point {
namespace {

using material::Material;
using material::Response;
using tensor::Mat3;

/// Deformation gradient of the path's lateral condition at axial stretch `a`, lateral `x` and,
/// for the uniaxial condition, the third stretch `z` (= x unless a material normal along z
/// splits them).
Mat3 deformation(Lateral lateral, double a, double x, double z) {
  switch (lateral) {
  case Lateral::fixed:
    return Eigen::Vector3d(a, 1.0, 1.0).asDiagonal();
  case Lateral::free_normal:
    return Eigen::Vector3d(a, a, x).asDiagonal();
  default:
    return Eigen::Vector3d(a, x, z).asDiagonal();
  }
}

/// The skin's normal in the driver's frame (axial x; equibiaxial x and y): z in the plane, x
/// through the thickness.
tensor::Vec3 loading_normal(Direction direction) {
  return direction == Direction::in_plane ? tensor::Vec3(0, 0, 1) : tensor::Vec3(1, 0, 0);
}

double lateral_stress(Lateral lateral, const Response& r) {
  return lateral == Lateral::free_normal ? r.cauchy_MPa(2, 2) : r.cauchy_MPa(1, 1);
}

/// Newton along an equilibrium branch on which the residual `f` rises, from `x` where it is
/// `fx`: a central-difference slope, steps of at most 10 % of x, halved until |f| decreases
/// (the volumetric term of a nearly incompressible law is exponential in ln J). Converged at
/// |f| <= 1e-12 scale, at a step below 1e-14 x, or at round-off (no descent left and |f| <= 1e-8
/// scale). `f(x)` is nullopt where it cannot be evaluated. nullopt when the branch ends: the
/// slope vanishes or turns negative (a fold), no step reduces |f|, or 100 iterations pass.
template <class Residual>
std::optional<double> newton_on_branch(Residual&& f, double x, double fx, double scale) {
  const double tol = 1.0e-12 * scale;
  for (int it = 0; it < 100; ++it) {
    if (std::abs(fx) <= tol) {
      return x;
    }
    const double h = 1.0e-7 * x;
    const std::optional<double> up = f(x + h);
    const std::optional<double> down = f(x - h);
    if (!up || !down) {
      return std::nullopt;
    }
    const double slope = (*up - *down) / (2.0 * h);
    if (!(slope > 0.0)) {
      return std::nullopt;
    }
    double step = std::clamp(-fx / slope, -0.1 * x, 0.1 * x);
    double next = x + step;
    std::optional<double> f_next = f(next);
    for (int halving = 0; halving < 60 && !(f_next && std::abs(*f_next) < std::abs(fx));
         ++halving) {
      step *= 0.5;
      next = x + step;
      f_next = f(next);
    }
    if (!(f_next && std::abs(*f_next) < std::abs(fx))) {
      // No descent left: converged to round-off if the residual is negligible.
      return std::abs(fx) <= 1.0e-8 * scale ? std::optional<double>(x) : std::nullopt;
    }
    x = next;
    fx = *f_next;
    if (std::abs(step) <= 1.0e-14 * x) {
      return x;
    }
  }
  return std::nullopt;
}

/// One increment: finds the lateral stretch that zeroes the lateral stress (Newton with a
/// bracketing fallback) and leaves the law's state at the end of the step in `state_new`.
class Increment {
public:
  /// `z`: the stretch along z when a material normal there splits the uniaxial lateral
  /// stretches (nullptr: z = the lateral stretch).
  Increment(const Material& m, Lateral lateral, std::span<const double> state_old,
            std::span<double> state_new, const double* z = nullptr)
      : m_(m), lateral_(lateral), old_(state_old), new_(state_new), z_(z) {}

  Response at(double axial, double x, double dt) {
    return material::update(m_, deformation(lateral_, axial, x, z_ != nullptr ? *z_ : x), dt, old_,
                            new_);
  }

  /// Lateral stretch on the equilibrium branch through the previous lateral stretch `x0`,
  /// starting from the predictor `guess` (newton_on_branch on sigma_lateral); nullopt when the
  /// branch ends.
  std::optional<double> solve(double axial, double x0, double guess, double dt) {
    if (lateral_ == Lateral::fixed) {
      return 1.0;
    }
    double x = guess;
    double fx = lateral_stress_at(axial, x, dt);
    if (!std::isfinite(fx)) {
      x = x0;
      fx = lateral_stress_at(axial, x, dt);
    }
    // Residual tolerance: 1e-12 of the axial stress at the start point, or 1e-12 MPa below
    // 1 MPa. (Not at the previous lateral stretch: with the new axial stretch, J is off there,
    // and for nu near 0.5 the volumetric stress, and with it the tolerance, explodes.)
    const double scale = std::max(1.0, std::abs(at(axial, x, dt).cauchy_MPa(0, 0)));
    return newton_on_branch(
        [&](double trial) { return std::optional<double>(lateral_stress_at(axial, trial, dt)); }, x,
        fx, scale);
  }

  /// The root of the lateral stress nearest to `x0` in [0.05, 20] on either side (the other
  /// branch a fold would snap to), for the message; nullopt when there is none.
  std::optional<double> nearest_other_root(double axial, double x0, double dt) {
    constexpr double kGrow = 1.001;
    const bool positive = lateral_stress_at(axial, x0, dt) > 0.0;
    for (double up = x0 * kGrow, down = x0 / kGrow; up < 20.0 || down > 0.05;
         up *= kGrow, down /= kGrow) {
      for (const double x : {down, up}) {
        if (x >= 0.05 && x <= 20.0 && (lateral_stress_at(axial, x, dt) > 0.0) != positive) {
          return x;
        }
      }
    }
    return std::nullopt;
  }

private:
  double lateral_stress_at(double axial, double x, double dt) {
    return lateral_stress(lateral_, at(axial, x, dt));
  }

  const Material& m_;
  Lateral lateral_;
  std::span<const double> old_;
  std::span<double> new_;
  const double* z_;
};

PointRow make_row(Lateral lateral, const tensor::Vec3& normal, double t, double axial, double x,
                  double z, const Response& r) {
  const Mat3 F = deformation(lateral, axial, x, z);
  const double J = F.determinant();
  return {t,
          axial,
          r.cauchy_MPa(0, 0),
          r.cauchy_MPa(0, 0) * J / axial,
          r.damage,
          r.max_stretch,
          r.failed,
          lateral == Lateral::free_normal ? F(2, 2) : F(1, 1),
          J,
          r.drucker_stable,
          lateral == Lateral::fixed ? 0.0 : lateral_stress(lateral, r),
          r.wave_speed_mm_per_ms,
          (F * normal).norm()};
}

void update_summary(TensionSummary& s, const PointRow& row) {
  if (row.eng_stress_MPa > s.uts_eng_MPa) {
    s.uts_eng_MPa = row.eng_stress_MPa;
    s.stretch_at_uts = row.stretch;
  }
  if (row.failed && !s.failure_stretch) {
    s.failure_stretch = row.stretch;
    s.failure_time_ms = row.time_ms;
  }
}

/// Advances one material point increment by increment, solving the lateral condition, and
/// collects the rows; shared by the segment paths and the prescribed histories.
class Stepper {
public:
  Stepper(const Material& material, Lateral lateral, Direction direction)
      : material_(material), lateral_(lateral), erodes_(material::erodes(material)),
        state_(material::state_layout(material).initial_state()),
        normal_(loading_normal(direction)),
        // In the plane the normal along z makes the two uniaxial lateral stretches differ.
        split_(material::normal_offset(material) != material::kNoNormal &&
               direction == Direction::in_plane && lateral == Lateral::free_uniaxial),
        // Incompressible start: l_2 = l^-1/2 (uniaxial), l_3 = l^-2 (equibiaxial).
        lateral_exponent_(lateral == Lateral::free_normal ? 2.0 : 0.5),
        normal_exponent_(lateral_exponent_) {
    if (const std::size_t at = material::normal_offset(material); at != material::kNoNormal) {
      std::copy_n(normal_.data(), 3, state_.begin() + static_cast<std::ptrdiff_t>(at));
    }
    next_ = state_;
    out_.summary = {0.0, 1.0, std::nullopt, std::nullopt};
    Increment first(material_, lateral_, state_, next_, split_ ? &z_ : nullptr);
    out_.rows.push_back(
        make_row(lateral_, normal_, t_, axial_, x_, z(), first.at(axial_, x_, 0.0)));
  }

  /// One increment to axial stretch `target` over dt; false when the run must stop (an error,
  /// recorded in the result, or erosion).
  bool step(double target, double dt) {
    const double z_old = z_;
    Increment inc(material_, lateral_, state_, next_, split_ ? &z_ : nullptr);
    std::optional<double> lateral_stretch;
    // Predictor: the lateral stretch follows the axial one with the exponent of the last
    // increment (l_lat ~ l^-nu), so that J starts near its converged value.
    const double guess = x_ * std::pow(target / axial_, -lateral_exponent_);
    try {
      lateral_stretch =
          split_ ? solve_split(inc, target, guess, dt) : inc.solve(target, x_, guess, dt);
    } catch (const std::domain_error& e) {
      out_.error = fmt::format("t = {:.6g} ms, stretch {:.6g}: {}", t_ + dt, target, e.what());
      return false;
    }
    if (!lateral_stretch) {
      const std::optional<double> other = inc.nearest_other_root(target, x_, dt);
      out_.error = fmt::format(
          "t = {:.6g} ms, stretch {:.6g}: the lateral equilibrium branch from lateral stretch "
          "{:.6g} ends here (fold: d sigma_lateral / d lambda_lateral <= 0); {}. The law "
          "cannot follow this path stably (docs/theory.md, 'Stability of the compression "
          "terms')",
          t_ + dt, target, x_,
          other ? fmt::format("the nearest other zero of the lateral stress, at lateral "
                              "stretch {:.4g}, lies on an unstable branch or across a snap",
                              *other)
                : std::string("no other lateral stretch in [0.05, 20] zeroes it"));
      return false;
    }
    if (std::abs(std::log(target / axial_)) > 1.0e-12) {
      lateral_exponent_ =
          std::clamp(-std::log(*lateral_stretch / x_) / std::log(target / axial_), 0.0, 5.0);
      normal_exponent_ = std::clamp(-std::log(z_ / z_old) / std::log(target / axial_), 0.0, 5.0);
    }
    x_ = *lateral_stretch;
    const Response r = inc.at(target, x_, dt); // leaves the converged state in `next_`
    t_ += dt;
    axial_ = target;
    state_.swap(next_);
    out_.rows.push_back(make_row(lateral_, normal_, t_, axial_, x_, z(), r));
    update_summary(out_.summary, out_.rows.back());
    if (!r.drucker_stable && !out_.first_unstable_stretch) {
      out_.first_unstable_stretch = axial_;
    }
    if (r.failed && erodes_) {
      out_.eroded = true;
      return false;
    }
    return true;
  }

  [[nodiscard]] double axial() const { return axial_; }
  [[nodiscard]] PointRun& result() { return out_; }

private:
  /// The stretch along z: its own unknown when split, else the lateral one.
  [[nodiscard]] double z() const { return split_ ? z_ : x_; }

  /// Both lateral stretches of an in-plane uniaxial step of a law with a normal along z: the
  /// stretch along y zeroes sigma_yy for each trial z (Increment::solve, from the last y found),
  /// and newton_on_branch finds the z at which sigma_zz vanishes too. Leaves z_ at the solution;
  /// nullopt when either branch ends.
  std::optional<double> solve_split(Increment& inc, double target, double guess, double dt) {
    std::optional<double> y;
    double y_guess = guess;
    // sigma_zz at z with y solved, or nullopt.
    const auto residual = [&](double z) -> std::optional<double> {
      z_ = z;
      y = inc.solve(target, x_, y_guess, dt);
      if (!y) {
        return std::nullopt;
      }
      y_guess = *y;
      return inc.at(target, *y, dt).cauchy_MPa(2, 2);
    };
    const double z0 = z_ * std::pow(target / axial_, -normal_exponent_);
    const std::optional<double> f0 = residual(z0);
    if (!f0) {
      return std::nullopt;
    }
    const double scale = std::max(1.0, std::abs(inc.at(target, *y, dt).cauchy_MPa(0, 0)));
    const std::optional<double> z = newton_on_branch(residual, z0, *f0, scale);
    // y and z_ at the accepted z.
    return z && residual(*z) ? y : std::nullopt;
  }

  const Material& material_;
  Lateral lateral_;
  bool erodes_;
  std::vector<double> state_;
  std::vector<double> next_;
  tensor::Vec3 normal_;
  bool split_;
  double lateral_exponent_;
  double normal_exponent_;
  double z_ = 1.0;
  double t_ = 0.0;
  double axial_ = 1.0;
  double x_ = 1.0;
  PointRun out_;
};

} // namespace

PointRun run(const Material& material, const PathOptions& options) {
  validate(options);
  Stepper stepper(material, lateral_condition(options.kind), options.direction);
  double last_dt = 0.0;
  for (const Segment& seg : segments(options)) {
    if (seg.duration_ms <= 0.0) {
      continue; // a level equal to the previous one: nothing to ramp
    }
    const double from = stepper.axial();
    const std::vector<double> dts = increments(seg, last_dt);
    for (std::size_t k = 0; k < dts.size(); ++k) {
      // Ramps are uniform in time, so the stretch follows the increment count; the last
      // increment lands exactly on the level.
      const double target =
          seg.geometric || k + 1 == dts.size()
              ? seg.stretch
              : from + (seg.stretch - from) * static_cast<double>(k + 1) / seg.steps;
      if (!stepper.step(target, dts[k])) {
        return std::move(stepper.result());
      }
      last_dt = seg.geometric ? last_dt : dts[k];
    }
  }
  return std::move(stepper.result());
}

PointRun run_history(const Material& material, Lateral lateral, const std::vector<double>& time_ms,
                     const std::vector<double>& stretch, double max_stretch_increment) {
  if (time_ms.size() != stretch.size() || time_ms.empty() || time_ms.front() != 0.0 ||
      stretch.front() != 1.0 || !(max_stretch_increment > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "prescribed history: expected equal-length time and stretch lists starting at t = 0, "
        "stretch 1, and a positive stretch increment, found {} times (first {}), {} stretches "
        "(first {}), increment {}",
        time_ms.size(), time_ms.empty() ? NAN : time_ms.front(), stretch.size(),
        stretch.empty() ? NAN : stretch.front(), max_stretch_increment));
  }
  Stepper stepper(material, lateral, Direction::in_plane);
  std::vector<std::size_t> row_of_point{0};
  // One row per prescribed point reached (a run stopped inside a ramp drops its partial rows).
  const auto result = [&] {
    PointRun& out = stepper.result();
    std::vector<PointRow> rows;
    for (const std::size_t r : row_of_point) {
      rows.push_back(out.rows[r]);
    }
    out.rows = std::move(rows);
    return std::move(out);
  };
  for (std::size_t i = 1; i < time_ms.size(); ++i) {
    const double dt = time_ms[i] - time_ms[i - 1];
    if (!(dt > 0.0) || !(stretch[i] > 0.0)) {
      throw std::invalid_argument(fmt::format(
          "prescribed history: point {}: expected a later time and a positive stretch, found "
          "t = {} ms after {} ms, stretch {}",
          i, time_ms[i], time_ms[i - 1], stretch[i]));
    }
    // Linear ramps between the points, split so the elastic stress is nearly linear in each
    // increment (the Prony recurrence is exact for that); a hold is one exact increment.
    const double from = stepper.axial();
    const int pieces = std::max(
        1, static_cast<int>(std::ceil(std::abs(stretch[i] - from) / max_stretch_increment)));
    for (int k = 1; k <= pieces; ++k) {
      const double target = k == pieces ? stretch[i] : from + (stretch[i] - from) * k / pieces;
      if (!stepper.step(target, dt / pieces)) {
        return result();
      }
    }
    row_of_point.push_back(stepper.result().rows.size() - 1);
  }
  return result();
}

std::string stability_warning(const Material& material, const PointRun& run) {
  if (!run.first_unstable_stretch) {
    return {};
  }
  return fmt::format("warning: {} is not Drucker-stable from stretch {:.4g} on (rows with "
                     "drucker_stable = 0): the tangent of Kirchhoff stress against logarithmic "
                     "strain is not positive definite, so the response there is unreliable "
                     "(docs/theory.md, 'Stability of the compression terms')",
                     material::name(material), *run.first_unstable_stretch);
}

std::string summary_line(const Material& material, const PathOptions& options,
                         const PointRun& run) {
  const TensionSummary& s = run.summary;
  std::string line = fmt::format("{} {} at {:g} /s: engineering UTS {:.4g} MPa at stretch {:.4g}",
                                 material::name(material), path_key(options.kind),
                                 options.rate_per_s, s.uts_eng_MPa, s.stretch_at_uts);
  if (s.failure_stretch) {
    line += fmt::format("; failure at stretch {:.4g} (t = {:.4g} ms){}", *s.failure_stretch,
                        *s.failure_time_ms, run.eroded ? ", eroded" : "");
  } else {
    line += "; no failure";
  }
  return line;
}

} // namespace dermadyn::point
