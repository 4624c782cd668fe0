#include "solver/explicit_solver.hpp"

#include "material/law_lanes.hpp"
#include "solver/chunked_sum.hpp"
#include "tensor/fast_math.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <omp.h>
#include <stdexcept>

namespace dermadyn::solver {
namespace {

/// Refuses a formulation block name that is not a block of the mesh.
void check_formulation_blocks(const Model& model) {
  const mesh::Mesh& m = model.mesh;
  for (const std::string& name : model.controls.formulation_blocks) {
    if (std::none_of(m.blocks.begin(), m.blocks.end(),
                     [&](const mesh::ElementBlock& b) { return b.name == name; })) {
      std::vector<std::string> names;
      for (const mesh::ElementBlock& b : m.blocks) {
        names.push_back(b.name);
      }
      throw std::invalid_argument(
          fmt::format("element formulation blocks: expected one of {}, found '{}'",
                      fmt::join(names, ", "), name));
    }
  }
}

} // namespace

namespace {

using tensor::Mat3;
using tensor::Vec3;

} // namespace

double Energy::scale() const {
  return std::max({std::abs(kinetic), std::abs(internal), std::abs(hourglass),
                   std::abs(bulk_viscous), std::abs(external_work), std::abs(eroded),
                   std::abs(contact), std::abs(friction), 1.0e-30});
}

double Energy::balance_error() const {
  return std::abs(kinetic + internal + hourglass + bulk_viscous + eroded + contact + friction -
                  external_work) /
         scale();
}

ExplicitSolver::ExplicitSolver(Model model) : model_(std::move(model)) {
  model_.mesh.validate();
  check_formulation_blocks(model_);
  start_nodes();
  bodies_ = RigidBodies(model_);
  elements_ = ElementSet(model_, mass_);
  conditions_ = BoundaryConditions(model_);
  subcycling_ = Subcycling(model_);
}

void ExplicitSolver::start_nodes() {
  const mesh::Mesh& m = model_.mesh;
  const auto nodes = static_cast<std::size_t>(m.node_count());
  x_ = m.coordinates_mm;
  u_.assign(nodes, Vec3::Zero());
  v_.assign(nodes, Vec3::Zero());
  mass_.assign(nodes, 0.0);
  force_.assign(nodes, Vec3::Zero());
  reaction_.assign(nodes, Vec3::Zero());
  for (const InitialVelocity& iv : model_.initial_velocities) {
    for (const int n : m.node_set(iv.node_set).nodes) {
      v_[static_cast<std::size_t>(n)] = iv.velocity_mm_per_ms;
    }
  }
}

HistoryRow ExplicitSolver::history_row() const {
  const Booked booked = at_interval_start_.value_or(Booked{energy_, element_work_});
  HistoryRow row{t_, dt_, cycle_, booked.energy, {}, 0, 0.0, {}, {}, {}};
  // Work of the element forces, less what hourglass control, bulk viscosity and eroded
  // elements took.
  row.energy.internal = booked.element_work - booked.energy.hourglass - booked.energy.bulk_viscous -
                        booked.energy.eroded;
  row.reaction_N = conditions_.reaction_sums(reaction_);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    row.bodies.push_back(
        {bodies_.displacement_mm(b), bodies_.velocity_mm_per_ms(b), bodies_.force_N(b)});
  }
  for (const PairResult& p : bodies_.pair_results()) {
    row.contact_force_N.push_back(-p.force_on_nodes_N);
    row.contact_nodes.push_back(p.nodes_in_contact);
  }
  const std::vector<std::uint8_t>& eroded = elements_.eroded();
  const std::vector<double>& damage = elements_.damage();
  for (std::size_t e = 0; e < eroded.size(); ++e) {
    row.eroded_elements += eroded[e];
    row.max_damage = std::max(row.max_damage, damage[e]);
  }
  return row;
}

std::optional<RunEnd::Reason> ExplicitSolver::body_end() const {
  const Controls::BodyEnd& end = model_.controls.end_at_body;
  if (end.when == Controls::BodyEnd::When::never) {
    return std::nullopt;
  }
  const auto b = static_cast<std::size_t>(end.body);
  const double along =
      bodies_.velocity_mm_per_ms(b).dot(model_.bodies[b].initial_velocity_mm_per_ms);
  if (!(along <= 0.0)) {
    return std::nullopt;
  }
  if (end.when == Controls::BodyEnd::When::stops) {
    return RunEnd::Reason::body_stopped;
  }
  return bodies_.touching(b) ? std::nullopt : std::optional(RunEnd::Reason::body_left);
}

double ExplicitSolver::element_forces(double step_ms, double slot_ms, int phase) {
  const double stable = elements_.forces(x_, v_, model_.mesh.coordinates_mm, t_, step_ms, slot_ms,
                                         phase, energy_.eroded);
  if (elements_.failure()) {
    failure_ = elements_.failure();
    return 0.0;
  }
  elements_.advance_states();
  elements_.gather(force_);
  return stable;
}

std::vector<BlockStep> ExplicitSolver::block_steps() const {
  std::vector<BlockStep> steps = elements_.block_steps();
  for (BlockStep& b : steps) {
    b.stable_ms *= model_.controls.time_step_safety;
  }
  return steps;
}

bool ExplicitSolver::start_run(Stepping& s) {
  const Controls& c = model_.controls;
  const double stable = element_forces(0.0, 0.0, 0);
  if (failure_) {
    return false;
  }
  s.dt_half = c.time_step_safety * stable;
  dt_ = s.dt_half;
  first_block_steps_ = block_steps();
  s.step_cap = bodies_.set_stiffness(mass_, s.dt_half, c.time_step_safety);
  bodies_.contact_forces(x_, v_, 0.0);
  energy_.contact += bodies_.spring_energy_mJ();
  const std::vector<Vec3>& contact_force = bodies_.contact_force_N();
  for (std::size_t n = 0; n < force_.size(); ++n) { // at rest: R = f_int - f_contact - m g
    reaction_[n] = Vec3::Zero();
    for (int d = 0; d < 3; ++d) {
      if (conditions_.held(n, d)) {
        reaction_[n](d) = force_[n](d) - contact_force[n](d) - mass_[n] * c.gravity_mm_per_ms2(d);
      }
    }
  }
  for (std::size_t n = 0; n < v_.size(); ++n) {
    energy_.kinetic += 0.5 * mass_[n] * v_[n].squaredNorm();
  }
  bodies_.add_kinetic_energy(energy_.kinetic);
  energy_.external_work = energy_.kinetic; // the initial kinetic energy counts as work done
  s.next_history = c.history_interval_ms;
  s.v_before.resize(v_.size());
  node_dt_.assign(subcycling_.enabled() ? v_.size() : 0, 0.0);
  return true;
}

bool ExplicitSolver::plain_interval(Stepping& s) const {
  // The run's last steps (its end time or cycle within the largest interval) are plain
  // cycles, so the last one can be shortened to land on the end time. So are the next
  // kCooldown intervals after one in which an element's step fell below a subcycled node's
  // interval (an overstep: a violent impact's crushing that the multiples' margin did not
  // cover).
  constexpr int kCooldown = 16;
  const Controls& c = model_.controls;
  if (elements_.oversteps() > s.oversteps) {
    s.oversteps = elements_.oversteps();
    s.plain_intervals = kCooldown;
  }
  const bool cooling = s.plain_intervals > 0;
  s.plain_intervals -= cooling ? 1 : 0;
  const int most = c.subcycle_max;
  return cooling || t_ + most * s.dt_half >= c.end_time_ms * (1.0 - 1.0e-12) ||
         (c.end_cycle != 0 && cycle_ + most > c.end_cycle);
}

void ExplicitSolver::start_interval(Stepping& s) {
  const Controls& c = model_.controls;
  s.eroded_at_start = elements_.eroded_count();
  if (!subcycling_.enabled()) {
    return;
  }
  const bool plain = plain_interval(s);
  // The contact nodes that may touch a body within twice the interval, and the nodes of the
  // two rings of elements around them, step h; the others' elements allow the step they would
  // have if struck at twice the closing speed (a penalty-contact node's rebound).
  near_contact_.resize(v_.size(), 0);
  double closing = 0.0;
  if (!plain) {
    closing = bodies_.mark_near(x_, v_, 2.0 * c.subcycle_max * s.dt_half, near_contact_);
    elements_.spread_to_elements(near_contact_);
    elements_.spread_to_elements(near_contact_);
  }
  // An element may take m steps where m h stays below 0.9 of its own step times the safety
  // factor: room for its stiffening within the interval.
  s.interval =
      subcycling_.start_interval(elements_, s.dt_half, 0.9 * c.time_step_safety, plain,
                                 cycle_ == 0 ? 0.0 : s.dt_previous, near_contact_, 2.0 * closing);
  s.slot_step = s.dt_half;
  s.slot_left = s.dt_half;
  if (subcycling_.uniform()) {
    at_interval_start_.reset();
  }
}

void ExplicitSolver::advance_velocities(double dt_n, Stepping& s) {
  const auto node_count = static_cast<std::ptrdiff_t>(v_.size());
  const Vec3 gravity = model_.controls.gravity_mm_per_ms2;
  const std::vector<Vec3>& contact_force = bodies_.contact_force_N();
  std::vector<Vec3>& v_before = s.v_before;
  bodies_.advance(t_, dt_n, s.dt_half, gravity);
  const bool own_steps = !subcycling_.uniform();
#pragma omp parallel for schedule(static) if (node_count >= kParallelMinimum)
  for (std::ptrdiff_t i = 0; i < node_count; ++i) {
    const auto n = static_cast<std::size_t>(i);
    double dt = dt_n;
    if (own_steps) {
      if (!subcycling_.due(n, s.slot, s.boundary)) {
        continue; // moves on at its half-step velocity
      }
      dt = subcycling_.node_step(n, s.dt_half, s.slot_step);
      node_dt_[n] = dt;
    }
    v_before[n] = v_[n];
    v_[n] += (dt / mass_[n]) * (contact_force[n] - force_[n]) + dt * gravity;
    conditions_.hold(n, v_[n]);
  }
  conditions_.drive(t_, s.dt_half, u_, v_);
}

void ExplicitSolver::book_reaction(std::size_t n, double dt_n, const Vec3& v_before) {
  const Vec3 gravity = model_.controls.gravity_mm_per_ms2;
  const std::vector<Vec3>& contact_force = bodies_.contact_force_N();
  reaction_[n] = Vec3::Zero();
  for (int d = 0; d < 3; ++d) {
    if (conditions_.held(n, d)) {
      reaction_[n](d) = mass_[n] * ((v_[n](d) - v_before(d)) / dt_n - gravity(d)) + force_[n](d) -
                        contact_force[n](d);
    }
  }
}

void ExplicitSolver::book_energies(double dt_n, const std::vector<Vec3>& v_before) {
  const auto node_count = static_cast<std::ptrdiff_t>(v_.size());
  const Vec3 gravity = model_.controls.gravity_mm_per_ms2;
  const std::array<double, 3> node_sums =
      chunked_sum<3>(node_count, [&](std::size_t n, std::array<double, 3>& sum) {
        book_reaction(n, dt_n, v_before[n]);
        const Vec3 v_mean = 0.5 * (v_before[n] + v_[n]);
        sum[0] += 0.5 * mass_[n] * v_mean.squaredNorm();
        sum[1] += force_[n].dot(v_mean);
        sum[2] += (reaction_[n] + mass_[n] * gravity).dot(v_mean);
      });
  double kinetic = node_sums[0];
  const double internal_power = node_sums[1];
  double external_power = node_sums[2];
  bodies_.add_step_energy(gravity, kinetic, external_power);
  const std::array<double, 2> element_sums = elements_.step_powers(dt_n);
  energy_.kinetic = kinetic;
  energy_.contact = bodies_.spring_energy_mJ(); // at t(n), with the kinetic energy
  const double friction_power = bodies_.friction_power_W(v_before, v_);
  energy_.friction -= dt_n * friction_power; // dissipated (and held in the slip springs)
  element_work_ += dt_n * internal_power;
  energy_.external_work += dt_n * external_power;
  energy_.hourglass += dt_n * element_sums[0];
  energy_.bulk_viscous += dt_n * element_sums[1];
}

void ExplicitSolver::book_subcycled_energies(double dt_n, const Stepping& s) {
  const auto node_count = static_cast<std::ptrdiff_t>(v_.size());
  const Vec3 gravity = model_.controls.gravity_mm_per_ms2;
  const std::vector<Vec3>& v_before = s.v_before;
  // Each node updated now, over its own step (book_energies' terms).
  const std::array<double, 3> node_sums =
      chunked_sum<3>(node_count, [&](std::size_t n, std::array<double, 3>& sum) {
        if (!subcycling_.due(n, s.slot, s.boundary)) {
          return;
        }
        const double dt = node_dt_[n];
        book_reaction(n, dt, v_before[n]);
        const Vec3 v_mean = 0.5 * (v_before[n] + v_[n]);
        sum[0] += 0.5 * mass_[n] * v_mean.squaredNorm();
        sum[1] += dt * force_[n].dot(v_mean);
        sum[2] += dt * (reaction_[n] + mass_[n] * gravity).dot(v_mean);
      });
  double kinetic = node_sums[0];
  double body_power = 0.0;
  bodies_.add_step_energy(gravity, kinetic, body_power);
  const std::array<double, 2> element_energies =
      elements_.subcycled_step_energies(s.dt_half, s.slot_step);
  energy_.contact = bodies_.spring_energy_mJ();
  energy_.friction -= dt_n * bodies_.friction_power_W(v_before, v_);
  element_work_ += node_sums[1];
  energy_.external_work += node_sums[2] + dt_n * body_power;
  energy_.hourglass += element_energies[0];
  energy_.bulk_viscous += element_energies[1];
  if (s.interval_start()) { // every node has updated: the balance holds at one time
    energy_.kinetic = kinetic;
    at_interval_start_ = Booked{energy_, element_work_};
  }
}

void ExplicitSolver::advance_positions(double dt_half) {
  const auto node_count = static_cast<std::ptrdiff_t>(v_.size());
#pragma omp parallel for schedule(static) if (node_count >= kParallelMinimum)
  for (std::ptrdiff_t i = 0; i < node_count; ++i) {
    const auto n = static_cast<std::size_t>(i);
    u_[n] += dt_half * v_[n];
    x_[n] = model_.mesh.coordinates_mm[n] + u_[n];
  }
  bodies_.move(dt_half);
  t_ += dt_half;
  ++cycle_;
}

bool ExplicitSolver::next_forces(Stepping& s) {
  s.slot_left -= s.dt_half; // 0 exactly at the slot's end: its last cycle takes what is left
  const bool slot_end = !(s.slot_left > 0.0);
  const double stable = element_forces(s.dt_half, s.slot_step, slot_end ? s.slot + 1 : 1);
  if (failure_) {
    return false;
  }
  bodies_.contact_forces(x_, v_, s.dt_half);
  s.dt_previous = s.dt_half;
  const double wanted = std::min(model_.controls.time_step_safety * stable, s.step_cap);
  s.boundary = slot_end;
  if (slot_end && ++s.slot == s.interval) { // every element updated: the next interval's step
    s.slot = 0;
    s.dt_half = wanted;
  } else { // within the interval: the slot's step, or equal shorter cycles where it exceeds
    // the stable step itself (not only its safety factor's share)
    s.slot_left = slot_end ? s.slot_step : s.slot_left;
    const double safety = model_.controls.time_step_safety;
    s.dt_half = wanted >= safety * s.slot_left ? s.slot_left
                                               : s.slot_left / std::ceil(s.slot_left / wanted);
  }
  dt_ = s.dt_half;
  return true;
}

std::optional<RunEnd>
ExplicitSolver::after_cycle(Stepping& s, long eroded_before,
                            const std::function<void(const HistoryRow&)>& on_history,
                            const std::atomic<bool>* stop) {
  const Controls& c = model_.controls;
  s.emitted = false;
  if (t_ >= s.next_history * (1.0 - 1.0e-12)) {
    on_history(history_row());
    s.emitted = true;
    while (s.next_history <= t_ * (1.0 + 1.0e-12)) {
      s.next_history += c.history_interval_ms;
    }
  }
  std::optional<RunEnd> end;
  if (c.end_at_first_erosion && elements_.eroded_count() > eroded_before) {
    end = RunEnd{RunEnd::Reason::first_erosion, {}};
  } else if (const auto reason = body_end(); reason) {
    end = RunEnd{*reason, {}};
  } else if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
    end = RunEnd{RunEnd::Reason::interrupted,
                 fmt::format("interrupted at t = {:.6g} ms (cycle {})", t_, cycle_)};
  }
  if (end && !s.emitted) {
    on_history(history_row());
  }
  return end;
}

RunEnd ExplicitSolver::run(const std::function<void(const HistoryRow&)>& on_history,
                           const std::atomic<bool>* stop) {
  const Controls& c = model_.controls;
  const auto fail = [&] { return RunEnd{RunEnd::Reason::failed, *failure_}; };
  Stepping s;
  // 0. Forces, contact, reactions and energies at t = 0, and the first stable step.
  if (!start_run(s)) {
    return fail();
  }
  on_history(history_row());
  // With subcycling, the end cycle is met at an interval's end (every node at one time).
  while (t_ < c.end_time_ms * (1.0 - 1.0e-12) &&
         (c.end_cycle == 0 || cycle_ < c.end_cycle || !s.interval_start())) {
    if (!(s.dt_half >= c.min_time_step_ms)) {
      failure_ = fmt::format("stable time step {:.3g} ms below the floor {:.3g} ms at t = {:.6g} "
                             "ms (cycle {}); hint: a badly distorted or nearly failed element",
                             s.dt_half, c.min_time_step_ms, t_, cycle_);
      on_history(history_row());
      return fail();
    }
    // 0a. A subcycling interval's multiples, at its start (every cycle without subcycling).
    if (s.interval_start()) {
      start_interval(s);
    }
    if (s.interval == 1) {
      s.dt_half = std::min(s.dt_half, c.end_time_ms - t_);
      s.slot_step = s.dt_half;
      s.slot_left = s.dt_half;
    }
    const double dt_n = cycle_ == 0 ? 0.5 * s.dt_half : 0.5 * (s.dt_previous + s.dt_half);
    // 1. v(n+1/2) = v(n-1/2) + dt(n) (f_contact - f_int + m g) / m, then the boundary
    //    conditions; the rigid bodies likewise.
    advance_velocities(dt_n, s);
    // 2. Reactions R = m a + f_int on held dofs; energies at t(n) with v(n) the mean of the
    //    two half-step velocities (trapezoidal work, second order). Chunked sums: one order
    //    whatever the thread count.
    if (subcycling_.uniform()) {
      book_energies(dt_n, s.v_before);
    } else {
      book_subcycled_energies(dt_n, s);
    }
    // 3. x(n+1) = x(n) + dt(n+1/2) v(n+1/2); t(n+1).
    advance_positions(s.dt_half);
    // 4. Forces at t(n+1) and, at the interval's end, the next stable step.
    if (!next_forces(s)) {
      on_history(history_row());
      return fail();
    }
    // 5. At the interval's end: history rows, and the ends: first erosion, the body's end, a
    //    stop request.
    if (!s.interval_start()) {
      continue;
    }
    if (std::optional<RunEnd> end = after_cycle(s, s.eroded_at_start, on_history, stop)) {
      return *end;
    }
  }
  if (!s.emitted) {
    on_history(history_row());
  }
  return {RunEnd::Reason::end_time, {}};
}

} // namespace dermadyn::solver
