#include "study/scheduler.hpp"

#include "study/search_bracket.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <fmt/format.h>
#include <functional>
#include <stdexcept>

namespace dermadyn::study {
namespace {

/// The midpoints of the brackets `open` and of their halves that a search may want next,
/// whichever way the pending cases come out, breadth first; known results prune the halves
/// they rule out. The same arithmetic as bisect, so the velocities are the ones it will ask
/// for. Upper halves first: a case that fails stops at the erosion, one that does not runs
/// until the impactor stops, so a wrong guess above costs less.
std::vector<double> speculate(const StudyDefinition& study,
                              std::deque<std::pair<double, double>> open,
                              const std::function<const CaseResult*(double)>& at) {
  std::vector<double> out;
  while (!open.empty() && out.size() < kSpeculativeCases) {
    const auto [a, c] = open.front();
    open.pop_front();
    if (!still_open(study, a, c)) {
      continue;
    }
    const double m = 0.5 * (a + c);
    const CaseResult* r = at(m);
    if (r == nullptr) {
      out.push_back(m);
      open.emplace_back(m, c);
      open.emplace_back(a, m);
    } else if (r->ok) {
      open.push_back(r->failed ? std::pair{a, m} : std::pair{m, c});
    }
  }
  return out;
}

} // namespace

ThresholdSearch search(const StudyDefinition& study, int configuration, double mass_g,
                       const ResultLookup& lookup) {
  return study.search == SearchMethod::secant ? secant_search(study, configuration, mass_g, lookup)
                                              : bisect(study, configuration, mass_g, lookup);
}

ThresholdSearch bisect(const StudyDefinition& study, int configuration, double mass_g,
                       const ResultLookup& lookup) {
  ThresholdSearch b{{}, NAN, NAN, false, {}, {}};
  const VelocityLookup at = [&](double v) { return lookup(CaseSpec{configuration, mass_g, v}); };
  const double v_min = study.velocity_min_m_s;
  const double v_max = study.velocity_max_m_s;
  if (start_at_upper_bound(study, at, b) == nullptr) {
    // While the upper bound is pending: the first midpoints, as if it fails (none once the
    // first is known).
    if (!b.wanted.empty() && !at(0.5 * (v_min + v_max))) {
      b.speculative = speculate(study, {{v_min, v_max}}, at);
    }
    return b;
  }
  while (still_open(study, b.lo_m_s, b.hi_m_s)) {
    const double mid = 0.5 * (b.lo_m_s + b.hi_m_s);
    const CaseResult* r = step_at(at, mid, b);
    if (!r) {
      if (!b.wanted.empty()) {
        b.speculative = speculate(study, {{mid, b.hi_m_s}, {b.lo_m_s, mid}}, at);
      }
      return b;
    }
    (r->failed ? b.hi_m_s : b.lo_m_s) = mid;
  }
  end_at_lower_bound(study, at, b);
  return b;
}

double expected_case_cost(double seconds_per_ms, double mass_g, double velocity_m_s) {
  return seconds_per_ms * std::pow(mass_g, 0.4) * std::pow(velocity_m_s, -0.2);
}

Scheduler::Scheduler(const StudyDefinition& study, std::map<std::string, CaseResult> known,
                     std::vector<double> seconds_per_ms)
    : study_(study), results_(std::move(known)), seconds_per_ms_(std::move(seconds_per_ms)) {
  if (!seconds_per_ms_.empty() && seconds_per_ms_.size() != study_.configurations.size()) {
    throw std::logic_error(fmt::format("scheduler: {} costs for {} configurations",
                                       seconds_per_ms_.size(), study_.configurations.size()));
  }
}

const CaseResult* Scheduler::find(const CaseSpec& c) const {
  const auto it = results_.find(case_id(study_, c));
  return it == results_.end() ? nullptr : &it->second;
}

const std::vector<CaseSpec>& Scheduler::wanted() const {
  if (wanted_) {
    return *wanted_;
  }
  std::vector<CaseSpec> out;
  std::vector<std::vector<CaseSpec>> speculative; // per search
  const auto lookup = [this](const CaseSpec& c) { return find(c); };
  // The heaviest masses first: their cases run longest (a no-failure case lasts until the
  // impactor stops) and their searches are the longest chains, so starting them last left
  // one worker running the 40 g search alone at the end. The order changes no result.
  std::vector<double> masses = study_.masses_g;
  std::stable_sort(masses.begin(), masses.end(), std::greater<>());
  for (int k = 0; k < int(study_.configurations.size()); ++k) {
    for (const double m : masses) {
      if (study_.mode == Mode::matrix) {
        for (const double v : study_.velocities_m_s()) {
          if (!find({k, m, v})) {
            out.push_back({k, m, v});
          }
        }
      } else {
        const ThresholdSearch b = search(study_, k, m, lookup);
        for (const double v : b.wanted) {
          out.push_back({k, m, v});
        }
        std::vector<CaseSpec>& more = speculative.emplace_back();
        for (const double v : b.speculative) {
          more.push_back({k, m, v});
        }
      }
    }
  }
  if (study_.mode == Mode::matrix) {
    // Longest expected first across every configuration (ties: the order above), each
    // case's cost computed once.
    std::vector<std::pair<double, CaseSpec>> by_cost;
    for (const CaseSpec& c : out) {
      by_cost.emplace_back(expected_cost(c), c);
    }
    std::stable_sort(by_cost.begin(), by_cost.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i] = by_cost[i].second;
    }
  }
  needed_ = out.size();
  // The searches' speculative cases in turn, nearest first.
  for (std::size_t rank = 0; rank < kSpeculativeCases; ++rank) {
    for (const std::vector<CaseSpec>& more : speculative) {
      if (rank < more.size()) {
        out.push_back(more[rank]);
      }
    }
  }
  wanted_ = std::move(out);
  return *wanted_;
}

std::optional<CaseSpec> Scheduler::next() {
  for (const CaseSpec& c : wanted()) {
    if (in_flight_.insert(case_id(study_, c)).second) {
      return c;
    }
  }
  return std::nullopt;
}

void Scheduler::record(const CaseSpec& c, const CaseResult& r) {
  const std::string id = case_id(study_, c);
  in_flight_.erase(id);
  results_.insert_or_assign(id, r);
  wanted_.reset();
}

bool Scheduler::finished() const {
  (void)wanted(); // sets needed_
  return in_flight_.empty() && needed_ == 0;
}

double Scheduler::expected_cost(const CaseSpec& c) const {
  const double per_ms =
      seconds_per_ms_.empty() ? 1.0 : seconds_per_ms_[std::size_t(c.configuration)];
  return expected_case_cost(per_ms, c.mass_g, c.velocity_m_s);
}

double Scheduler::expected_cost_left() const {
  if (study_.mode != Mode::matrix) {
    return NAN;
  }
  double left = 0.0;
  for (const CaseSpec& c : wanted()) { // not recorded yet: to run or in flight
    left += expected_cost(c);
  }
  return left;
}

int Scheduler::planned() const {
  const int chains = int(study_.configurations.size() * study_.masses_g.size());
  if (study_.mode == Mode::matrix) {
    return chains * int(study_.velocities_m_s().size());
  }
  const double span = study_.velocity_max_m_s - study_.velocity_min_m_s;
  const int halvings =
      span > study_.tolerance_m_s ? int(std::ceil(std::log2(span / study_.tolerance_m_s))) : 0;
  // The secant's guarantee: a bisection step whenever two steps did not halve the bracket.
  return chains * (2 + (study_.search == SearchMethod::secant ? 2 : 1) * halvings);
}

} // namespace dermadyn::study
