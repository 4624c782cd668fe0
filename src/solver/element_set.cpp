#include "solver/element_set.hpp"

#include "material/law_lanes.hpp"
#include "solver/chunked_sum.hpp"
#include "solver/element_physics.hpp"
#include "tensor/fast_math.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <fmt/format.h>
#include <omp.h>
#include <stdexcept>

namespace dermadyn::solver {
namespace {

using tensor::Mat3;
using tensor::Vec3;

/// sum |b_a|^2 of a gradient, node by node.
double gradient_squares(const Hex8Gradient& g) {
  double bb = 0.0;
  for (const Vec3& b : g.b) {
    bb += b.squaredNorm();
  }
  return bb;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

/// True when a law of the model has a material normal (the transversely isotropic skin).
bool needs_normals(const Model& model) {
  return std::any_of(model.materials.begin(), model.materials.end(), [](const auto& m) {
    return material::normal_offset(m) != material::kNoNormal;
  });
}

/// The model's given material normals (one for every element, or one each), unit and checked.
std::vector<tensor::Vec3> given_normals(const Model& model) {
  const auto ne = static_cast<std::size_t>(model.mesh.element_count());
  const bool uniform = model.material_normals.size() == 1;
  if (!uniform && model.material_normals.size() != ne) {
    throw std::invalid_argument(fmt::format("material normals: expected one, or one per "
                                            "element ({}), found {}",
                                            ne, model.material_normals.size()));
  }
  std::vector<tensor::Vec3> unit;
  for (std::size_t e = 0; e < ne; ++e) {
    const tensor::Vec3& n = model.material_normals[uniform ? 0 : e];
    if (!(n.allFinite() && n.norm() > 0.0)) {
      throw std::invalid_argument(
          fmt::format("material normal{}: expected a finite nonzero vector, found ({}, {}, {})",
                      uniform ? "" : fmt::format(" of element {}", e + 1), n(0), n(1), n(2)));
    }
    unit.push_back(n.normalized());
  }
  return unit;
}

} // namespace

ElementSet::ElementSet(const Model& model, std::vector<double>& nodal_mass_g)
    : materials_(model.materials), controls_(model.controls) {
  for (const mesh::ElementBlock& b : model.mesh.blocks) {
    block_names_.push_back(b.name);
  }
  list_elements(model);
  start_elements();
  reference_geometry(model, nodal_mass_g);
  start_states(model);
  build_incidence(model);
}

double ElementSet::forces(const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                          const std::vector<Vec3>& x0, double t_ms, double step_ms, double slot_ms,
                          int phase, double& eroded_mJ) {
  x_ = &x;
  x0_ = &x0;
  v_ = &v;
  t_ = t_ms;
  eroded_mJ_ = &eroded_mJ;
  return element_forces(step_ms, slot_ms, phase);
}

std::array<double, 2> ElementSet::step_powers(double dt_n) {
  return chunked_sum<2>(static_cast<std::ptrdiff_t>(elements_.size()),
                        [&](std::size_t e, std::array<double, 2>& sum) {
                          sum[0] += element_hourglass_power_[e];
                          sum[1] += element_bulk_power_[e];
                          element_hourglass_energy_[e] += dt_n * element_hourglass_power_[e];
                        });
}

std::array<double, 2> ElementSet::subcycled_step_energies(double step_ms, double slot_ms) {
  return chunked_sum<2>(static_cast<std::ptrdiff_t>(elements_.size()),
                        [&](std::size_t e, std::array<double, 2>& sum) {
                          if (element_elapsed_[e] < 0.0) { // not updated in the last forces()
                            return;
                          }
                          const double next = level_step(element_level_[e], step_ms, slot_ms);
                          const double dt = 0.5 * (element_elapsed_[e] + next);
                          element_elapsed_[e] = -1.0;
                          sum[0] += dt * element_hourglass_power_[e];
                          sum[1] += dt * element_bulk_power_[e];
                          element_hourglass_energy_[e] += dt * element_hourglass_power_[e];
                        });
}

void ElementSet::node_multiples(double h_ms, double limit, int max_multiple, double strike_speed,
                                std::vector<std::uint8_t>& out) const {
  // Each element's largest multiple, then each node's: the smallest of its elements'.
  std::vector<std::uint8_t> allowed(elements_.size());
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    double step = element_step_[e];
    if (strike_speed > 0.0 && std::isfinite(step)) {
      const double wave = reference_length_[e] / step;
      const double q = controls_.bulk_viscosity_linear +
                       controls_.bulk_viscosity_quadratic * strike_speed / wave;
      step /= q + std::sqrt(q * q + 1.0);
    }
    int m = max_multiple;
    while (m > 1 && !(static_cast<double>(m) * h_ms <= limit * step)) {
      m /= 2;
    }
    allowed[e] = static_cast<std::uint8_t>(m);
  }
  // A node of no live element takes 1: nothing to gain, and a run whose live elements all
  // allow 1 stays the plain central difference.
  const std::size_t nodes = incidence_start_.size() - 1;
  out.assign(nodes, static_cast<std::uint8_t>(max_multiple));
  for (std::size_t n = 0; n < nodes; ++n) {
    bool live = false;
    for (int k = incidence_start_[n]; k < incidence_start_[n + 1]; ++k) {
      const auto e = static_cast<std::size_t>(incidence_[static_cast<std::size_t>(k)].first);
      out[n] = std::min(out[n], allowed[e]);
      live = live || std::isfinite(element_step_[e]);
    }
    out[n] = live ? out[n] : std::uint8_t{1};
  }
}

void ElementSet::spread_to_elements(std::vector<std::uint8_t>& marked) const {
  const std::vector<std::uint8_t> seeds = marked;
  for (const ElementRef& e : elements_) {
    if (std::any_of(e.nodes.begin(), e.nodes.end(),
                    [&](int n) { return seeds[static_cast<std::size_t>(n)] != 0; })) {
      for (const int n : e.nodes) {
        marked[static_cast<std::size_t>(n)] = 1;
      }
    }
  }
}

void ElementSet::set_multiples(const std::vector<std::uint8_t>& node_multiple) {
  const std::vector<ElementStates::WorkItem>& work = states_.work();
  max_level_ = 0;
  for (std::size_t i = 0; i < work.size(); ++i) {
    // The smallest and the largest multiple of the item's nodes.
    int m = 255;
    int span = 1;
    const std::size_t last = work[i].first + (work[i].packed ? tensor::kLanes : 1);
    for (std::size_t e = work[i].first; e < last; ++e) {
      for (const int n : elements_[e].nodes) {
        const int node = node_multiple[static_cast<std::size_t>(n)];
        m = std::min(m, node);
        span = std::max(span, node);
      }
    }
    int level = 0;
    while ((2 << level) <= m) {
      ++level;
    }
    item_level_[i] = static_cast<std::uint8_t>(level);
    item_span_[i] = static_cast<std::uint8_t>(span);
    std::fill(element_level_.begin() + static_cast<std::ptrdiff_t>(work[i].first),
              element_level_.begin() + static_cast<std::ptrdiff_t>(last),
              static_cast<std::uint8_t>(level));
    max_level_ = std::max(max_level_, level);
  }
  due_cost_start_.assign(static_cast<std::size_t>(max_level_ > 0 ? max_level_ + 1 : 0), {0});
  for (std::size_t level = 0; level < due_cost_start_.size(); ++level) {
    std::vector<long>& start = due_cost_start_[level];
    for (std::size_t i = 0; i < work.size(); ++i) {
      start.push_back(start.back() +
                      (item_due(i, static_cast<int>(level)) ? states_.work_cost(i) : 0));
    }
  }
}

int ElementSet::level_due(int phase) const {
  if (phase == 0) {
    return max_level_;
  }
  return std::min(std::countr_zero(static_cast<unsigned>(phase)), max_level_);
}

std::size_t ElementSet::work_begin(int thread, int threads, int level) const {
  if (due_cost_start_.empty()) {
    return states_.work_begin(thread, threads);
  }
  if (thread == threads) { // the last thread's end: every item, the trailing ones not due too
    return states_.work().size();
  }
  const std::vector<long>& start = due_cost_start_[static_cast<std::size_t>(level)];
  const long target = start.back() * thread / threads;
  return static_cast<std::size_t>(std::lower_bound(start.begin(), start.end() - 1, target) -
                                  start.begin());
}

void ElementSet::list_elements(const Model& model) {
  const mesh::Mesh& m = model.mesh;
  for (std::size_t b = 0; b < m.blocks.size(); ++b) {
    const mesh::ElementBlock& block = m.blocks[b];
    if (block.material < 0 || block.material >= static_cast<int>(model.materials.size())) {
      throw std::invalid_argument(fmt::format("block {}: material index {} out of range [0, {})",
                                              block.name, block.material, model.materials.size()));
    }
    for (const mesh::Hex8& e : block.elements) {
      elements_.push_back({static_cast<int>(b), block.material, e});
    }
  }
  for (const std::size_t e : model.controls.one_point_elements) {
    if (e >= elements_.size()) {
      throw std::invalid_argument(fmt::format(
          "one-point elements: expected element indices below {}, found {}", elements_.size(), e));
    }
  }
}

void ElementSet::start_elements() {
  const std::size_t ne = elements_.size();
  element_force_.resize(ne);
  element_hourglass_power_.assign(ne, 0.0);
  element_hourglass_energy_.assign(ne, 0.0);
  element_bulk_power_.assign(ne, 0.0);
  element_energy_.assign(ne, 0.0);
  element_step_.assign(ne, kInf);
  element_level_.assign(ne, 0);
  element_elapsed_.assign(ne, -1.0);
  hourglass_stress_.assign(ne, {});
  stress_.assign(ne, Mat3::Zero());
  damage_.assign(ne, 0.0);
  max_stretch_.assign(ne, 1.0);
  eroded_.assign(ne, 0);
}

void ElementSet::reference_geometry(const Model& model, std::vector<double>& mass) {
  // Reference gradients, lumped mass (an eighth of the element mass per node), the Gauss
  // points of the selective elements, and the layer normals when a law needs a normal and the
  // model gives none.
  const mesh::Mesh& m = model.mesh;
  const Controls& controls = model.controls;
  std::vector<bool> one_point(elements_.size(), false);
  for (const std::size_t e : controls.one_point_elements) {
    one_point[e] = true;
  }
  const bool layer_normals = needs_normals(model) && model.material_normals.empty();
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const material::Material& mat =
        model.materials[static_cast<std::size_t>(elements_[e].material)];
    const std::string& block = m.blocks[static_cast<std::size_t>(elements_[e].block)].name;
    Nodes8 x;
    for (std::size_t a = 0; a < 8; ++a) {
      x[a] = model.mesh.coordinates_mm[static_cast<std::size_t>(elements_[e].nodes[a])];
    }
    reference_.push_back(hex8_gradient(x));
    reference_length_.push_back(
        step_length(reference_.back().volume_mm3, gradient_squares(reference_.back())));
    if (layer_normals) {
      const Vec3 n = layer_normal(x);
      if (n == Vec3::Zero()) {
        throw std::invalid_argument(
            fmt::format("element {} (block {}): expected a hex8 whose mid-surface has a normal "
                        "(for the skin's material normal), found parallel tangents",
                        e + 1, block));
      }
      normals_.push_back(n.normalized());
    }
    density_.push_back(material::density_g_per_mm3(mat));
    erosion_stretch_.push_back(material::erosion_stretch(mat, std::cbrt(reference_[e].volume_mm3)));
    for (const int n : elements_[e].nodes) {
      mass[static_cast<std::size_t>(n)] += 0.125 * density_[e] * reference_[e].volume_mm3;
    }
    if (controls.selective(block) && !one_point[e]) {
      add_quadrature(e, x, block);
    }
  }
}

void ElementSet::add_quadrature(std::size_t e, const Nodes8& x, const std::string& block) {
  elements_[e].quadrature = static_cast<int>(quadrature_.size());
  quadrature_.push_back(hex8_quadrature(x));
  LaneQuadrature& lanes = quadrature_lanes_.emplace_back();
  for (std::size_t p = 0; p < 8; ++p) {
    for (std::size_t a = 0; a < 8; ++a) {
      for (std::size_t j = 0; j < 3; ++j) {
        lanes.dN_dX[a][j][p] = quadrature_.back().dN_dX[p][a](static_cast<int>(j));
      }
    }
    lanes.volume_mm3[p] = quadrature_.back().volume_mm3[p];
  }
  for (const double w : quadrature_.back().volume_mm3) {
    if (!(w > 0.0)) {
      throw std::invalid_argument(fmt::format(
          "element {} (block {}): inverted at a Gauss point of the reference mesh", e, block));
    }
  }
}

void ElementSet::start_states(const Model& model) {
  std::vector<ElementStates::Element> layout;
  for (const ElementRef& e : elements_) {
    const material::Material& law = model.materials[static_cast<std::size_t>(e.material)];
    layout.push_back({material::state_layout(law).size(), e.quadrature >= 0 ? 8 : 1, e.block,
                      material::has_lanes(law)});
  }
  states_ = ElementStates(layout, model.controls.packed_elements);
  if (needs_normals(model) && !model.material_normals.empty()) {
    normals_ = given_normals(model);
  }
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const material::Material& law =
        model.materials[static_cast<std::size_t>(elements_[e].material)];
    const auto& state = material::state_layout(law);
    std::vector<double> initial(state.size());
    state.initialise(initial);
    if (const std::size_t at = material::normal_offset(law); at != material::kNoNormal) {
      std::copy_n(normals_[e].data(), 3, initial.begin() + static_cast<std::ptrdiff_t>(at));
    }
    for (int p = 0; p < (elements_[e].quadrature >= 0 ? 8 : 1); ++p) {
      states_.initialise(e, p, initial);
    }
  }
  item_level_.assign(states_.work().size(), 0);
  item_span_.assign(states_.work().size(), 1);
}

void ElementSet::build_incidence(const Model& model) {
  // Node-to-element incidence in element order: the fixed order of the force gather.
  const int nodes = model.mesh.node_count();
  std::vector<int> count(static_cast<std::size_t>(nodes) + 1, 0);
  for (const ElementRef& e : elements_) {
    for (const int n : e.nodes) {
      ++count[static_cast<std::size_t>(n) + 1];
    }
  }
  for (int n = 0; n < nodes; ++n) {
    count[static_cast<std::size_t>(n) + 1] += count[static_cast<std::size_t>(n)];
  }
  incidence_start_ = count;
  incidence_.resize(static_cast<std::size_t>(count.back()));
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    for (int a = 0; a < 8; ++a) {
      const auto n = static_cast<std::size_t>(elements_[e].nodes[static_cast<std::size_t>(a)]);
      incidence_[static_cast<std::size_t>(fill[n]++)] = {static_cast<int>(e), a};
    }
  }
}

double ElementSet::element_forces(double step_ms, double slot_ms, int phase) {
  const auto count = static_cast<std::ptrdiff_t>(elements_.size());
  double stable = kInf;
  std::ptrdiff_t first_bad = count;
  std::string message;
  // The items of level 0 step step_ms, those of level L 2^L times slot_ms.
  const int due = level_due(phase);
  last_due_ = due;
  std::array<double, 8> level_dt{};
  step_factors_.clear();
  for (int level = 0; level <= max_level_; ++level) {
    level_dt[static_cast<std::size_t>(level)] = level_step(level, step_ms, slot_ms);
    for (const material::Material& m : materials_) {
      step_factors_.push_back(material::step_factors(m, level_dt[static_cast<std::size_t>(level)]));
    }
  }
  // Every element writes only its own entries; the lowest failing element is reported. The
  // work items are fixed at construction, so each element's arithmetic is the same on any
  // number of threads. Each thread takes one contiguous run of items of about equal cost: the
  // nodes of its elements are then mostly those the static node loops give it, so positions,
  // velocities and element forces stay in its own cache.
  long packed = 0;
  long updates = 0;
  long oversteps = 0;
#pragma omp parallel reduction(min : stable) reduction(+ : packed, updates, oversteps) if (count >= kParallelMinimum)
  {
    SelectiveLanes run;  // the selective elements' run being worked through
    PackedLanes batches; // the packed batches' run being worked through
    for (std::size_t i = work_begin(omp_get_thread_num(), omp_get_num_threads(), due),
                     end = work_begin(omp_get_thread_num() + 1, omp_get_num_threads(), due);
         i < end; ++i) {
      const ElementStates::WorkItem& item = states_.work()[i];
      if (!item_due(i, due)) { // a subcycled item between its updates
        continue;
      }
      const double item_dt = level_dt[item_level_[i]];
      const std::size_t last = item.first + (item.packed ? tensor::kLanes : 1);
      updates += static_cast<long>(last - item.first);
      std::fill(element_elapsed_.begin() + static_cast<std::ptrdiff_t>(item.first),
                element_elapsed_.begin() + static_cast<std::ptrdiff_t>(last), item_dt);
      double item_stable = kInf;
      if (item.packed && !batches.holds(i)) {
        prepare_packed(i, packed_run(i, end, due), batches);
      }
      if (item.packed &&
          packed_forces(item.first, batches, i - batches.first_item, item_dt, item_stable)) {
        stable = std::min(stable, item_stable);
        packed += static_cast<long>(tensor::kLanes);
        oversteps += overstepped(i, slot_ms, item_stable) ? 1 : 0;
        continue;
      }
      // A run of selective elements is prepared in lanes (SelectiveLanes).
      const SelectiveLanes* prepared = nullptr;
      if (!item.packed && elements_[item.first].quadrature >= 0) {
        if (!run.holds(item.first)) {
          prepare_selective(item.first, selective_run(i, end, due), run);
        }
        prepared = &run;
      }
      for (std::size_t e = item.first; e < last; ++e) {
        double element_stable = kInf;
        std::optional<std::string> error =
            element_force(e, item_dt, element_stable, packed, prepared);
        if (error) {
#pragma omp critical(dermadyn_element_error)
          if (static_cast<std::ptrdiff_t>(e) < first_bad) {
            first_bad = static_cast<std::ptrdiff_t>(e);
            message = std::move(*error);
          }
        }
        element_step_[e] = element_stable; // infinity: eroded, now or before
        oversteps += overstepped(i, slot_ms, element_stable) ? 1 : 0;
        stable = std::min(stable, element_stable);
      }
    }
  }
  packed_element_cycles_ += packed;
  element_updates_ += updates;
  oversteps_ += oversteps;
  if (first_bad < count) {
    failure_ = message;
    return 0.0;
  }
  // Energy of the elements that eroded in this cycle, summed in element order.
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    if (eroded_[e] == 2) {
      eroded_[e] = 1;
      *eroded_mJ_ += element_energy_[e];
      first_eroded_ = first_eroded_ < 0 ? static_cast<long>(e) : first_eroded_;
    }
  }
  return stable;
}

void ElementSet::advance_states() {
  for (std::size_t i = 0; i < item_level_.size(); ++i) {
    if (item_due(i, last_due_)) {
      states_.advance(i);
    }
  }
}

std::vector<double> ElementSet::point_state(std::size_t e, int point) const {
  const material::Material& mat = materials_[static_cast<std::size_t>(elements_.at(e).material)];
  if (point < 0 || point >= (elements_[e].quadrature >= 0 ? 8 : 1)) {
    throw std::out_of_range(fmt::format("element {} has no point {}", e, point));
  }
  std::vector<double> out(material::state_layout(mat).size());
  states_.get(states_.start_of(e), e, elements_[e].quadrature >= 0 ? point : -1, out);
  return out;
}

std::optional<std::string> ElementSet::law_update(std::size_t e, int point, const Mat3& F,
                                                  material::Response& r) {
  const ElementRef& ref = elements_[e];
  const material::Material& mat = materials_[static_cast<std::size_t>(ref.material)];
  const std::size_t size = material::state_layout(mat).size();
  // Formatted only on an error: this runs for every element (point) every cycle.
  const auto where = [&] {
    return point < 0 ? fmt::format("element {}", e) : fmt::format("element {} point {}", e, point);
  };
  try {
    const material::StepFactors& factors = step_factors_[element_level_[e] * materials_.size() +
                                                         static_cast<std::size_t>(ref.material)];
    if (states_.storage(e) == ElementStates::Storage::own) {
      const std::size_t at = ElementStates::own_point_offset(point, size);
      r = material::update(mat, F, factors, std::span<const double>(states_.start_of(e) + at, size),
                           std::span<double>(states_.step_of(e) + at, size));
    } else { // a lane of an interleaved group: through copies (the packed law's fallback)
      thread_local std::vector<double> old_state;
      thread_local std::vector<double> new_state;
      old_state.resize(size);
      new_state.resize(size);
      states_.get(states_.start_of(e), e, point, old_state);
      states_.get(states_.step_of(e), e, point, new_state);
      r = material::update(mat, F, factors, old_state, new_state);
      states_.set(states_.step_of(e), e, point, new_state);
    }
  } catch (const std::domain_error& err) {
    return fmt::format("{}: {} at t = {:.6g} ms", where(), err.what(), t_);
  }
  if (!r.cauchy_MPa.allFinite()) {
    return fmt::format("{}: non-finite stress at t = {:.6g} ms; hint: the time step may be too "
                       "large for this material",
                       where(), t_);
  }
  return std::nullopt;
}

std::optional<std::string> ElementSet::one_point_stress(std::size_t e, const Nodes8& x,
                                                        const Hex8Gradient& g, StressForces& out) {
  material::Response r;
  if (std::optional<std::string> error =
          law_update(e, -1, deformation_gradient(x, reference_[e]), r)) {
    return error;
  }
  for (std::size_t a = 0; a < 8; ++a) {
    out.force[a] = r.cauchy_MPa * g.b[a];
  }
  out.cauchy_MPa = r.cauchy_MPa;
  out.damage = r.damage;
  out.max_stretch = r.max_stretch;
  out.failed = r.failed;
  out.wave_speed_mm_per_ms = r.wave_speed_mm_per_ms;
  out.hourglass_wave_speed_mm_per_ms = r.hourglass_wave_speed_mm_per_ms;
  return std::nullopt;
}

std::optional<std::string> ElementSet::selective_stress(std::size_t e, const Nodes8& x,
                                                        const Hex8Gradient& g,
                                                        const SelectiveLanes* run,
                                                        StressForces& out) {
  if (states_.storage(e) == ElementStates::Storage::point_lanes) {
    if (run == nullptr || !run->holds(e)) {
      return selective_alone(e, x, g, out);
    }
    if (packed_selective(e, g, *run, out)) {
      return std::nullopt;
    }
  }
  const ElementRef& ref = elements_[e];
  const Hex8Quadrature& quadrature = quadrature_[static_cast<std::size_t>(ref.quadrature)];
  // F-bar (hex8.hpp, selective_forces): each point keeps its isochoric part and takes the
  // element's mean dilatation J_bar = V / V0.
  const double j_bar = g.volume_mm3 / reference_[e].volume_mm3;
  const std::array<Mat3, 8> F = point_deformation_gradients(x, quadrature);
  std::array<Mat3, 8> cauchy;
  out.cauchy_MPa = Mat3::Zero();
  out.damage = 0.0;
  out.max_stretch = 0.0;
  out.failed = false;
  out.wave_speed_mm_per_ms = 0.0;
  out.hourglass_wave_speed_mm_per_ms = 0.0;
  std::array<Mat3, 8> F_bar;
  for (std::size_t p = 0; p < 8; ++p) {
    const double J = F[p].determinant();
    if (!(J > 0.0)) {
      return fmt::format("element {} (block {}) inverted at Gauss point {} (det F {:.3g}) at "
                         "t = {:.6g} ms; hint: refine the mesh or lower the time-step safety "
                         "factor",
                         e, block_names_[static_cast<std::size_t>(ref.block)], p, J, t_);
    }
    F_bar[p] = tensor::fast_cbrt(j_bar / J) * F[p];
  }
  out.packed = false;
  for (std::size_t p = 0; p < 8; ++p) {
    material::Response r;
    if (std::optional<std::string> error = law_update(e, static_cast<int>(p), F_bar[p], r)) {
      return error;
    }
    cauchy[p] = r.cauchy_MPa;
    out.damage = std::max(out.damage, r.damage);
    out.max_stretch = std::max(out.max_stretch, r.max_stretch);
    out.failed = out.failed || r.failed;
    out.wave_speed_mm_per_ms = std::max(out.wave_speed_mm_per_ms, r.wave_speed_mm_per_ms);
  }
  for (std::size_t p = 0; p < 8; ++p) {
    out.cauchy_MPa += quadrature.volume_mm3[p] * cauchy[p];
  }
  out.cauchy_MPa /= reference_[e].volume_mm3;
  out.force = selective_forces(F, cauchy, quadrature, g, j_bar);
  return std::nullopt;
}

std::optional<std::string> ElementSet::element_force(std::size_t e, double material_dt_ms,
                                                     double& stable, long& packed,
                                                     const SelectiveLanes* run) {
  const Controls& c = controls_;
  element_hourglass_power_[e] = 0.0;
  element_bulk_power_[e] = 0.0;
  if (eroded_[e] != 0) {
    return std::nullopt;
  }
  const ElementRef& ref = elements_[e];
  Nodes8 x;
  Nodes8 v;
  for (std::size_t a = 0; a < 8; ++a) {
    x[a] = x_->data()[ref.nodes[a]];
    v[a] = v_->data()[ref.nodes[a]];
  }
  const Hex8Gradient g = SelectiveLanes::gradient(run, e, x);
  if (!(g.volume_mm3 > 0.0)) {
    return fmt::format("element {} (block {}) inverted (volume {:.3g} mm^3) at t = {:.6g} ms; "
                       "hint: refine the mesh, raise the hourglass coefficient or lower the "
                       "time-step safety factor",
                       e, block_names_[static_cast<std::size_t>(ref.block)], g.volume_mm3, t_);
  }
  StressForces r;
  if (std::optional<std::string> error =
          ref.quadrature >= 0 ? selective_stress(e, x, g, run, r) : one_point_stress(e, x, g, r)) {
    return error;
  }
  packed += r.packed ? 1 : 0;
  // Linear + quadratic bulk viscosity on compression (LS-DYNA theory manual, section 18).
  double divergence = 0.0;
  for (std::size_t a = 0; a < 8; ++a) {
    divergence += v[a].dot(g.b[a]);
  }
  divergence /= g.volume_mm3;
  const double bb = gradient_squares(g);
  const double wave = r.wave_speed_mm_per_ms;
  const bool compressing = compressing_beyond_rest(divergence, wave, g.volume_mm3, bb);
  const double length = compressing ? characteristic_length(x, g.volume_mm3) : 0.0;
  const double rho = density_[e] * reference_[e].volume_mm3 / g.volume_mm3;
  const BulkViscosity bulk = bulk_viscosity(compressing, rho, length, divergence, wave,
                                            c.bulk_viscosity_linear, c.bulk_viscosity_quadratic);
  const double q = bulk.q;
  // Forces accumulate in registers and are stored once (the element's entries alias).
  std::array<Vec3, 8> force;
  double stress_power = 0.0;
  for (std::size_t a = 0; a < 8; ++a) {
    stress_power += v[a].dot(r.force[a]);
    force[a] = r.force[a] - q * g.b[a];
  }
  element_bulk_power_[e] = q * -divergence * g.volume_mm3;

  // Flanagan-Belytschko hourglass control on the modal velocities q_alpha = v . gamma_alpha
  // (the fully integrated element has no hourglass modes).
  if (ref.quadrature < 0) {
    const std::array<Nodal8, 4> gamma = hourglass_shapes(x, g);
    const bool viscous_form = c.hourglass_form == HourglassForm::viscous;
    const double coefficient = hourglass_coefficient(
        viscous_form, c.hourglass_coefficient, rho, r.hourglass_wave_speed_mm_per_ms, wave,
        std::cbrt(g.volume_mm3 * g.volume_mm3), bb, g.volume_mm3, material_dt_ms);
    double hourglass_power = 0.0;
    for (std::size_t m = 0; m < 4; ++m) {
      Vec3 modal = Vec3::Zero();
      for (std::size_t a = 0; a < 8; ++a) {
        modal += gamma[m][a] * v[a];
      }
      Vec3 resisting;
      if (viscous_form) {
        resisting = coefficient * modal;
      } else {
        for (int d = 0; d < 3; ++d) {
          double& h = hourglass_stress_[e][3 * m + static_cast<std::size_t>(d)];
          h += coefficient * modal(d);
          resisting(d) = h;
        }
      }
      // sum_a v_a . gamma_a resisting = modal . resisting
      hourglass_power += modal.dot(resisting);
      for (std::size_t a = 0; a < 8; ++a) {
        force[a] += gamma[m][a] * resisting;
      }
    }
    element_hourglass_power_[e] = hourglass_power;
  }
  element_force_[e] = force;
  element_energy_[e] += material_dt_ms * stress_power;
  stress_[e] = r.cauchy_MPa;
  damage_[e] = r.damage;
  max_stretch_[e] = r.max_stretch;
  if (r.max_stretch >= erosion_stretch_[e]) { // the law's failure test at the element's size
    eroded_[e] = 2; // eroded in this cycle: its energy is booked after the loop
    element_force_[e].fill(Vec3::Zero());
    return std::nullopt;
  }
  stable = stable_step(g.volume_mm3, bb, bulk.speed, wave); // element_physics.hpp
  return std::nullopt;
}

std::optional<std::string> ElementSet::selective_alone(std::size_t e, const Nodes8& x,
                                                       const Hex8Gradient& g, StressForces& out) {
  SelectiveLanes own;
  prepare_selective(e, 1, own);
  return selective_stress(e, x, g, &own, out);
}

std::size_t ElementSet::packed_run(std::size_t i, std::size_t end, int level) const {
  std::size_t n = 0;
  while (n < tensor::kLaneGroups && i + n < end && states_.work()[i + n].packed &&
         item_due(i + n, level)) {
    ++n;
  }
  return n;
}

std::size_t ElementSet::selective_run(std::size_t i, std::size_t end, int level) const {
  const std::size_t first = states_.work()[i].first;
  std::size_t n = 0;
  while (n < tensor::kLanes && i + n < end) {
    const ElementStates::WorkItem& item = states_.work()[i + n];
    if (item.packed || item.first != first + n || elements_[item.first].quadrature < 0 ||
        !item_due(i + n, level)) {
      break;
    }
    ++n;
  }
  return n;
}

void ElementSet::gradients_in_lanes(std::size_t first, std::size_t count,
                                    std::array<Hex8Gradient, tensor::kLanes>& out) const {
  LaneNodes x;
  const Vec3* x_now = x_->data();
  for (std::size_t l = 0; l < tensor::kLanes; ++l) {
    const ElementRef& ref = elements_[first + std::min(l, count - 1)]; // the last repeated
    for (std::size_t a = 0; a < 8; ++a) {
      const Vec3& p = x_now[static_cast<std::size_t>(ref.nodes[a])];
      for (std::size_t d = 0; d < 3; ++d) {
        x[a][d][l] = p(static_cast<int>(d));
      }
    }
  }
  LaneNodes b;
  tensor::Lanes volume;
  hex8_gradient_lanes(x, b, volume);
  for (std::size_t l = 0; l < count; ++l) {
    out[l].volume_mm3 = volume[l];
    for (std::size_t a = 0; a < 8; ++a) {
      out[l].b[a] = Vec3(b[a][0][l], b[a][1][l], b[a][2][l]);
    }
  }
}

void ElementSet::gather(std::vector<Vec3>& force) const {
  const auto count = static_cast<std::ptrdiff_t>(force.size());
#pragma omp parallel for schedule(static) if (count >= kParallelMinimum)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const auto n = static_cast<std::size_t>(i);
    Vec3 f = Vec3::Zero();
    for (int k = incidence_start_[n]; k < incidence_start_[n + 1]; ++k) {
      const auto [e, a] = incidence_[static_cast<std::size_t>(k)];
      f += element_force_[static_cast<std::size_t>(e)][static_cast<std::size_t>(a)];
    }
    force[n] = f;
  }
}

std::vector<BlockEnergy> ElementSet::block_energies() const {
  std::vector<BlockEnergy> out;
  for (const std::string& name : block_names_) {
    out.push_back({name, 0.0, 0.0});
  }
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    BlockEnergy& b = out[static_cast<std::size_t>(elements_[e].block)];
    b.stress_work_mJ += element_energy_[e];
    b.hourglass_mJ += element_hourglass_energy_[e];
  }
  return out;
}

std::vector<BlockStep> smallest_step_first(std::vector<BlockStep> steps) {
  std::stable_sort(steps.begin(), steps.end(), [](const BlockStep& a, const BlockStep& b) {
    return a.stable_ms < b.stable_ms;
  });
  return steps;
}

std::vector<BlockStep> ElementSet::block_steps() const {
  std::vector<BlockStep> out;
  for (const std::string& name : block_names_) {
    out.push_back({name, kInf});
  }
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    double& smallest = out[static_cast<std::size_t>(elements_[e].block)].stable_ms;
    smallest = std::min(smallest, element_step_[e]);
  }
  return out;
}

long ElementSet::eroded_count() const {
  return std::count(eroded_.begin(), eroded_.end(), std::uint8_t{1});
}

} // namespace dermadyn::solver
