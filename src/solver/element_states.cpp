#include "solver/element_states.hpp"

#include "material/law_lanes.hpp"
#include "tensor/lanes.hpp"

#include <algorithm>

namespace dermadyn::solver {

ElementStates::ElementStates(std::span<const Element> elements, bool packed) {
  const std::size_t ne = elements.size();
  // Packed batches: kLanes one-point elements of one block in a row whose law has a packed
  // kernel (their states then sit one after the other); the rest one by one.
  const auto packable = [&](std::size_t e) {
    return packed && elements[e].points == 1 && elements[e].has_lanes;
  };
  for (std::size_t e = 0; e < ne;) {
    bool batch = e + tensor::kLanes <= ne;
    for (std::size_t l = 0; batch && l < tensor::kLanes; ++l) {
      batch = packable(e + l) && elements[e + l].block == elements[e].block;
    }
    work_.push_back({e, batch});
    e += batch ? tensor::kLanes : 1;
  }
  work_cost_start_.assign(1, 0);
  for (const WorkItem& item : work_) {
    const long cost = item.packed                       ? static_cast<long>(tensor::kLanes)
                      : elements[item.first].points > 1 ? 8
                                                        : 2;
    work_cost_start_.push_back(work_cost_start_.back() + cost);
  }
  // The states the packed law reads as one group are interleaved: a batch's elements, and the
  // points of a selective element whose law has a packed kernel.
  storage_.assign(ne, Storage::own);
  lane_.assign(ne, 0);
  for (const WorkItem& item : work_) {
    for (std::size_t l = 0; item.packed && l < tensor::kLanes; ++l) {
      storage_[item.first + l] = Storage::batch_lane;
      lane_[item.first + l] = static_cast<std::uint8_t>(l);
    }
  }
  for (std::size_t e = 0; e < ne; ++e) {
    if (elements[e].points > 1 && packed && elements[e].has_lanes) {
      storage_[e] = Storage::point_lanes;
    }
  }
  // Each group's offset; an interleaved one rounded up to a multiple of kLanes doubles, so
  // that in the cache-aligned copies its packed loads and stores each fill one line.
  static_assert(tensor::kLanes * sizeof(double) == tensor::kCacheLineBytes);
  offset_.assign(ne, 0);
  std::size_t offset = 0;
  for (const WorkItem& item : work_) {
    const Element& first = elements[item.first];
    if (storage_[item.first] != Storage::own) {
      offset = (offset + tensor::kLanes - 1) / tensor::kLanes * tensor::kLanes;
    }
    const std::size_t count = item.packed ? tensor::kLanes : 1;
    std::fill_n(offset_.begin() + static_cast<std::ptrdiff_t>(item.first), count, offset);
    offset += first.state_size * static_cast<std::size_t>(first.points) * count;
  }
  copies_[0].resize(offset);
  copies_[1].resize(offset);
  current_.assign(ne, 0);
}

void ElementStates::advance(std::size_t item) {
  const WorkItem& w = work_[item];
  const std::size_t end = w.first + (w.packed ? tensor::kLanes : 1);
  for (std::size_t e = w.first; e < end; ++e) {
    current_[e] ^= 1U;
  }
}

void ElementStates::get(const double* group, std::size_t e, int point,
                        std::span<double> out) const {
  if (storage_[e] == Storage::own) {
    std::copy_n(group + own_point_offset(point, out.size()), out.size(), out.begin());
  } else {
    material::lane_state_get(group, lane_of(e, point), out);
  }
}

void ElementStates::set(double* group, std::size_t e, int point, std::span<const double> in) const {
  if (storage_[e] == Storage::own) {
    std::copy(in.begin(), in.end(), group + own_point_offset(point, in.size()));
  } else {
    material::lane_state_set(group, lane_of(e, point), in);
  }
}

void ElementStates::initialise(std::size_t e, int point, std::span<const double> in) {
  for (auto& copy : copies_) {
    set(copy.data() + offset_[e], e, point, in);
  }
}

std::size_t ElementStates::work_begin(int thread, int threads) const {
  // The first item whose cost starts at or past thread/threads of the total.
  const long target = work_cost_start_.back() * thread / threads;
  return static_cast<std::size_t>(
      std::lower_bound(work_cost_start_.begin(), work_cost_start_.end() - 1, target) -
      work_cost_start_.begin());
}

} // namespace dermadyn::solver
