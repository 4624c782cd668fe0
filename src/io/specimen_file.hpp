#pragma once
/// @file specimen_file.hpp
/// A specimen file: one raw tension record and the specimen it came from (`dermadyn data
/// reduce`). YAML keys, every one checked:
///
///   specimen: back-3-p-180      # a name for reports
///   orientation: parallel       # to Langer's lines: parallel | perpendicular | unknown
///   width_mm: 6.35              # gauge section
///   thickness_mm: 3.669
///   gauge_length_mm: 33         # the length the crosshead's travel strains (crosshead only)
///   width_sd_mm: 0.02           # the measurements' SDs (optional, 0 when absent): errors the
///   thickness_sd_mm: 0.03       #   whole record shares, which the fit propagates into its
///   gauge_length_sd_mm: 0.5     #   intervals (the gauge length's: crosshead only)
///   record: back3.csv           # the raw CSV, relative to this file
///   time_column: t              # the record's column names ...
///   force_column: load
///   displacement_column: crosshead    # ... and either the crosshead's travel
///   marker_a_column: x1               # ... or the two gauge markers' positions
///   marker_b_column: x2
///   time_unit: s                # s | ms              (default ms)
///   force_unit: kN              # N | kN | lbf        (default N)
///   length_unit: mm             # mm | m | in         (default mm)
///   filter: cfc180              # none | cfc60 | cfc180 | cfc600 | cfc1000 | butterworth
///   filter_order: 4             # butterworth: poles in effect (even), zero phase
///   filter_cutoff_hz: 1000      # butterworth: its -3 dB point
///   max_dropout_samples: 25     # marker dropouts (NaN) bridged up to this many samples
///
/// Errors are InputError naming the file, line and key (the record's: its file, line and
/// column).

#include "data/reduce.hpp"

#include <string>
#include <vector>

namespace dermadyn::io {

struct Specimen {
  std::string path; ///< the specimen file
  std::string name;
  std::string orientation; ///< parallel | perpendicular | unknown
  std::string record_path; ///< resolved against the specimen file's folder
  data::SpecimenGeometry geometry;
  data::ReduceOptions options;
  /// The record's columns: time, force, then the displacement or the two markers.
  std::string time_column, force_column;
  std::vector<std::string> length_columns;
  /// Factors from the declared units to ms, N and mm.
  double time_factor = 1.0, force_factor = 1.0, length_factor = 1.0;
  [[nodiscard]] bool crosshead() const { return length_columns.size() == 1; }
};

/// Reads and checks a specimen file (not its record).
[[nodiscard]] Specimen read_specimen(const std::string& path);

/// The specimen's raw record, in mm, ms and N: columns as the file names them, units
/// converted, time strictly increasing and uniformly sampled (when a filter is asked for), the
/// marker columns allowed to hold NaN or nothing (a dropout).
[[nodiscard]] data::RawRecord read_record(const Specimen& specimen);

/// The curve of the specimen: its record reduced; a data::RecordError becomes an InputError at
/// the record's line.
[[nodiscard]] data::ReducedCurve reduce_specimen(const Specimen& specimen);

} // namespace dermadyn::io
