#include "data/corridor.hpp"

#include "data/interpolate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dermadyn::data {
namespace {

struct Scale {
  double x = 1.0;
  double y = 1.0;
};

std::size_t uts_index(const XyCurve& c) {
  return static_cast<std::size_t>(std::max_element(c.y.begin(), c.y.end()) - c.y.begin());
}

/// Mean x and y extents (max - min) over the curves; 1 where an extent is zero.
Scale mean_extents(const std::vector<XyCurve>& curves) {
  Scale s{0.0, 0.0};
  for (const XyCurve& c : curves) {
    const auto [xmin, xmax] = std::minmax_element(c.x.begin(), c.x.end());
    const auto [ymin, ymax] = std::minmax_element(c.y.begin(), c.y.end());
    s.x += *xmax - *xmin;
    s.y += *ymax - *ymin;
  }
  const auto n = static_cast<double>(curves.size());
  s.x = s.x > 0.0 ? s.x / n : 1.0;
  s.y = s.y > 0.0 ? s.y / n : 1.0;
  return s;
}

/// Points first..last of `c` resampled at `count` equal steps of normalised scaled arc length
/// (equal steps of point index where the part has zero length).
XyCurve resample_part(const XyCurve& c, std::size_t first, std::size_t last, std::size_t count,
                      Scale s) {
  const bool carried = !c.t.empty();
  if (first == last) {
    return {std::vector<double>(count, c.x[first]), std::vector<double>(count, c.y[first]),
            carried ? std::vector<double>(count, c.t[first]) : std::vector<double>()};
  }
  std::vector<double> arc{0.0};
  for (std::size_t i = first + 1; i <= last; ++i) {
    arc.push_back(arc.back() +
                  std::hypot((c.x[i] - c.x[i - 1]) / s.x, (c.y[i] - c.y[i - 1]) / s.y));
  }
  const double length = arc.back();
  for (std::size_t i = 0; i < arc.size(); ++i) {
    arc[i] = length > 0.0 ? arc[i] / length
                          : static_cast<double>(i) / static_cast<double>(arc.size() - 1);
  }
  // Repeated points give equal arc values; keep the first of each so arc is strictly increasing.
  std::vector<double> a;
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> t;
  for (std::size_t i = 0; i < arc.size(); ++i) {
    if (a.empty() || arc[i] > a.back()) {
      a.push_back(arc[i]);
      x.push_back(c.x[first + i]);
      y.push_back(c.y[first + i]);
      if (carried) {
        t.push_back(c.t[first + i]);
      }
    }
  }
  const std::vector<double> q = linspace(0.0, 1.0, count);
  return {interpolate_all(a, x, q), interpolate_all(a, y, q),
          carried ? interpolate_all(a, t, q) : std::vector<double>()};
}

/// Appends to `out` the mean, SD and bounds of the resampled parts, skipping the first
/// `skip` points.
void accumulate(const std::vector<XyCurve>& parts, std::size_t skip, Corridor& out) {
  const auto n = static_cast<double>(parts.size());
  for (std::size_t k = skip; k < parts.front().x.size(); ++k) {
    double mx = 0.0;
    double my = 0.0;
    double mt = 0.0;
    for (const XyCurve& p : parts) {
      mx += p.x[k] / n;
      my += p.y[k] / n;
      mt += p.t.empty() ? 0.0 : p.t[k] / n;
    }
    double vx = 0.0;
    double vy = 0.0;
    for (const XyCurve& p : parts) {
      vx += (p.x[k] - mx) * (p.x[k] - mx);
      vy += (p.y[k] - my) * (p.y[k] - my);
    }
    const double sx = parts.size() > 1 ? std::sqrt(vx / (n - 1.0)) : 0.0;
    const double sy = parts.size() > 1 ? std::sqrt(vy / (n - 1.0)) : 0.0;
    out.average.x.push_back(mx);
    out.average.y.push_back(my);
    out.upper.x.push_back(mx - sx);
    out.upper.y.push_back(my + sy);
    out.lower.x.push_back(mx + sx);
    out.lower.y.push_back(my - sy);
    out.sd_x.push_back(sx);
    out.sd_y.push_back(sy);
    if (!parts.front().t.empty()) {
      for (XyCurve* c : {&out.average, &out.upper, &out.lower}) {
        c->t.push_back(mt);
      }
    }
  }
}

} // namespace

Corridor arc_length_corridor(const std::vector<XyCurve>& curves, std::size_t points_per_part) {
  if (curves.empty() || points_per_part < 2) {
    throw std::invalid_argument("corridor: expected at least one curve and two points per part");
  }
  for (const XyCurve& c : curves) {
    if (c.x.size() < 2 || c.y.size() != c.x.size()) {
      throw std::invalid_argument("corridor: expected curves of at least two points");
    }
    if (c.t.empty() != curves.front().t.empty() || (!c.t.empty() && c.t.size() != c.x.size())) {
      throw std::invalid_argument("corridor: expected a carried channel on every curve or none, "
                                  "one value per point");
    }
  }
  const Scale s = mean_extents(curves);
  Corridor out;
  out.post_uts = std::all_of(curves.begin(), curves.end(),
                             [](const XyCurve& c) { return uts_index(c) + 1 < c.x.size(); });
  std::vector<XyCurve> loading;
  std::vector<XyCurve> after;
  for (const XyCurve& c : curves) {
    const std::size_t i_uts = uts_index(c);
    loading.push_back(resample_part(c, 0, i_uts, points_per_part, s));
    if (out.post_uts) {
      after.push_back(resample_part(c, i_uts, c.x.size() - 1, points_per_part, s));
    }
  }
  accumulate(loading, 0, out);
  if (out.post_uts) {
    accumulate(after, 1, out);
  }
  return out;
}

} // namespace dermadyn::data
