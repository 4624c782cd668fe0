#pragma once
/// @file thin.hpp
/// Error-controlled thinning of a sampled record: the fewest points (greedy) whose piecewise-
/// linear interpolation in time stays within given bounds of every dropped sample, in each
/// channel. A ramp keeps points where a channel bends, a hold thins out as its relaxation slows
/// (a logarithmic spacing in time, without being told where the holds are). A fit that replays
/// the thinned history sees each channel within its bound of the record.

#include <cstddef>
#include <vector>

namespace dermadyn::data {

/// One channel of a record and how far its interpolation may stray from a dropped sample.
struct ThinChannel {
  const std::vector<double>* values;
  double tolerance; ///< in the channel's unit, > 0
};

/// The indices kept (the first and the last always): for every dropped sample k between kept
/// i and j, |v_k - (v_i + (t_k - t_i)/(t_j - t_i) (v_j - v_i))| <= tolerance in each channel.
/// `time` strictly increasing; every channel as long as `time`. std::invalid_argument
/// otherwise or for a tolerance that is not positive.
[[nodiscard]] std::vector<std::size_t> thin(const std::vector<double>& time,
                                            const std::vector<ThinChannel>& channels);

/// The largest |interpolated - sample| of `values` over the samples `kept` drops (0 when
/// nothing is dropped): what the thinning costs, as a fit report says it.
[[nodiscard]] double thinning_error(const std::vector<double>& time,
                                    const std::vector<double>& values,
                                    const std::vector<std::size_t>& kept);

} // namespace dermadyn::data
