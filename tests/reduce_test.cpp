// Raw tension records to stress-stretch curves (data/reduce, io/specimen_file): the formulas on
// an exact record, marker dropouts bridged or refused, a clipped load cell refused, a noisy
// 5 kHz record filtered back to its curve, declared units converted, bad specimen files named.

#include "data/reduce.hpp"
#include "io/input_error.hpp"
#include "io/specimen_file.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <unistd.h>

namespace dermadyn {
namespace {

constexpr double kWidth = 6.35;
constexpr double kThickness = 3.669;
constexpr double kGauge = 33.0;

/// A smooth loading curve: engineering stress of stretch, MPa (stiffening, as skin's).
double eng_stress(double stretch) {
  const double e = stretch - 1.0;
  return 2.0 * e + 60.0 * e * e * e;
}

constexpr double kRate_per_ms = 1e-3; // 1 /s, the source's slow tension tests

/// A record sampled at `rate_hz` of a pull at 1 /s to stretch 1.5 over the gauge (500 ms):
/// crosshead travel, or markers 10 mm either side of the centre moving apart.
data::RawRecord pull(double rate_hz, bool markers) {
  data::RawRecord r;
  const double end_ms = 0.5 / kRate_per_ms;
  const std::size_t n = std::size_t(std::lround(end_ms * rate_hz / 1000.0)) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = double(i) * 1000.0 / rate_hz;
    const double stretch = 1.0 + kRate_per_ms * t;
    r.time_ms.push_back(t);
    r.force_N.push_back(eng_stress(stretch) * kWidth * kThickness);
    if (markers) {
      r.marker_a_mm.push_back(40.0 - 10.0 * stretch);
      r.marker_b_mm.push_back(40.0 + 10.0 * stretch);
    } else {
      r.displacement_mm.push_back((stretch - 1.0) * kGauge);
    }
  }
  return r;
}

const data::SpecimenGeometry kGeometry{kGauge, kWidth, kThickness};

TEST(Reduce, StretchAndStressesOfAnExactCrossheadRecord) {
  const data::ReducedCurve c = data::reduce(pull(5000.0, false), kGeometry, {});
  ASSERT_EQ(c.time_ms.size(), c.stretch.size());
  for (std::size_t i = 0; i < c.time_ms.size(); i += 97) {
    const double stretch = 1.0 + kRate_per_ms * c.time_ms[i];
    EXPECT_NEAR(c.stretch[i], stretch, 1e-12);
    EXPECT_NEAR(c.eng_stress_MPa[i], eng_stress(stretch), 1e-9);
    EXPECT_NEAR(c.true_stress_MPa[i], eng_stress(stretch) * stretch, 1e-9);
  }
  EXPECT_TRUE(c.notes.empty());
}

TEST(Reduce, MarkerStretchIsTheirSeparationOverItsStart) {
  const data::ReducedCurve c = data::reduce(pull(5000.0, true), kGeometry, {});
  EXPECT_NEAR(c.initial_gauge_mm, 20.0, 1e-12);
  EXPECT_NEAR(c.stretch.back(), 1.5, 1e-9);
}

TEST(Reduce, ShortMarkerDropoutsAreBridgedAndSaid) {
  data::RawRecord r = pull(5000.0, true);
  const data::RawRecord exact = r;
  for (std::size_t i = 500; i < 504; ++i) {
    r.marker_b_mm[i] = NAN;
  }
  r.marker_a_mm[900] = NAN;
  const data::ReducedCurve c = data::reduce(r, kGeometry, {});
  ASSERT_EQ(c.notes.size(), 2U);
  EXPECT_EQ(c.notes[0].first_row, 900U); // marker a first
  EXPECT_EQ(c.notes[1].first_row, 500U);
  EXPECT_EQ(c.notes[1].last_row, 503U);
  EXPECT_NE(c.notes[1].what.find("marker b dropout of 4 samples"), std::string::npos);
  const data::ReducedCurve truth = data::reduce(exact, kGeometry, {});
  EXPECT_NEAR(c.stretch[502], truth.stretch[502], 1e-9); // linear motion: bridged exactly
}

TEST(Reduce, LongOrEndDropoutsAreRefusedAtTheirRow) {
  data::RawRecord r = pull(5000.0, true);
  for (std::size_t i = 300; i < 340; ++i) {
    r.marker_a_mm[i] = NAN;
  }
  try {
    (void)data::reduce(r, kGeometry, {});
    FAIL() << "a 40-sample dropout was bridged";
  } catch (const data::RecordError& e) {
    EXPECT_EQ(e.row, 300U);
    EXPECT_NE(std::string(e.what()).find("40 samples"), std::string::npos) << e.what();
  }
  data::RawRecord start = pull(5000.0, true);
  start.marker_b_mm[0] = NAN;
  EXPECT_THROW((void)data::reduce(start, kGeometry, {}), data::RecordError);
}

TEST(Reduce, AClippedLoadCellIsRefused) {
  data::RawRecord r = pull(5000.0, false);
  const double range = r.force_N[1000];
  for (std::size_t i = 1000; i < r.force_N.size(); ++i) {
    r.force_N[i] = std::min(r.force_N[i], range);
  }
  try {
    (void)data::reduce(r, kGeometry, {});
    FAIL() << "a clipped record was reduced";
  } catch (const data::RecordError& e) {
    EXPECT_EQ(e.row, 1000U);
    EXPECT_NE(std::string(e.what()).find("clipped"), std::string::npos) << e.what();
  }
}

TEST(Reduce, ANoisyFiveKilohertzRecordFiltersBackToItsCurve) {
  data::RawRecord r = pull(5000.0, true);
  std::mt19937 rng(7);
  std::normal_distribution<double> force_noise(0.0, 2.0);   // N, against a 3.4 kN peak
  std::normal_distribution<double> marker_noise(0.0, 0.01); // mm
  for (std::size_t i = 0; i < r.time_ms.size(); ++i) {
    r.force_N[i] += force_noise(rng);
    r.marker_a_mm[i] += marker_noise(rng);
    r.marker_b_mm[i] += marker_noise(rng);
  }
  data::ReduceOptions filtered;
  filtered.filter = {data::ReduceFilter::Kind::butterworth, 0, 4, 50.0}; // a 500 ms pull
  const data::ReducedCurve raw = data::reduce(r, kGeometry, {});
  const data::ReducedCurve c = data::reduce(r, kGeometry, filtered);
  const auto rms_error = [](const data::ReducedCurve& curve) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 50; i + 50 < curve.time_ms.size(); ++i) { // the filter's ends aside
      const double stretch = 1.0 + kRate_per_ms * curve.time_ms[i];
      sum += std::pow(curve.eng_stress_MPa[i] - eng_stress(stretch), 2);
      ++n;
    }
    return std::sqrt(sum / double(n));
  };
  EXPECT_LT(rms_error(c), 0.25 * rms_error(raw)); // 0.0125 against 0.085 MPa
  EXPECT_LT(rms_error(c), 0.01 * eng_stress(1.5));
  const double stretch_end = 1.0 + kRate_per_ms * c.time_ms[c.time_ms.size() - 60];
  EXPECT_NEAR(c.stretch[c.time_ms.size() - 60], stretch_end, 2e-3);
}

/// Writes `text` to a file in a temporary folder of this test's own (ctest runs two tests of
/// this program at once) and returns its path.
std::filesystem::path write(const std::string& folder, const std::string& name,
                            const std::string& text) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      (folder + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
       std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

/// A record CSV of pull(1000 Hz) in the given units (time factor from ms, force from N,
/// length from mm), marker columns, one NaN dropout.
std::string record_csv(double time_per_ms, double force_per_N, double length_per_mm) {
  const data::RawRecord r = pull(1000.0, true);
  std::string text = "t,load,xa,xb\n";
  for (std::size_t i = 0; i < r.time_ms.size(); ++i) {
    text += fmt::format(
        "{:.17g},{:.17g},{},{:.17g}\n", r.time_ms[i] * time_per_ms, r.force_N[i] * force_per_N,
        i == 100 ? std::string("nan") : fmt::format("{:.17g}", r.marker_a_mm[i] * length_per_mm),
        r.marker_b_mm[i] * length_per_mm);
  }
  return text;
}

std::string specimen_yaml(const std::string& units) {
  return "specimen: s1\norientation: parallel\nwidth_mm: 6.35\nthickness_mm: 3.669\n"
         "record: record.csv\ntime_column: t\nforce_column: load\nmarker_a_column: xa\n"
         "marker_b_column: xb\n" +
         units;
}

TEST(SpecimenFile, DeclaredUnitsGiveTheSameCurve) {
  write("reduce-mm", "record.csv", record_csv(1.0, 1.0, 1.0));
  const auto mm = write("reduce-mm", "s1.yaml", specimen_yaml(""));
  write("reduce-si", "record.csv", record_csv(1e-3, 1e-3, 1.0 / 25.4));
  const auto si = write("reduce-si", "s1.yaml",
                        specimen_yaml("time_unit: s\nforce_unit: kN\nlength_unit: in\n"));
  const data::ReducedCurve a = io::reduce_specimen(io::read_specimen(mm.string()));
  const data::ReducedCurve b = io::reduce_specimen(io::read_specimen(si.string()));
  ASSERT_EQ(a.time_ms.size(), b.time_ms.size());
  EXPECT_EQ(a.notes.size(), 1U); // the NaN at data row 100
  for (std::size_t i = 0; i < a.time_ms.size(); i += 37) {
    EXPECT_NEAR(b.time_ms[i], a.time_ms[i], 1e-9 * (1.0 + a.time_ms[i]));
    EXPECT_NEAR(b.stretch[i], a.stretch[i], 1e-12);
    EXPECT_NEAR(b.eng_stress_MPa[i], a.eng_stress_MPa[i], 1e-9 * (1.0 + a.eng_stress_MPa[i]));
  }
}

/// The InputError message of reading and reducing `yaml` beside `csv`.
std::string error_of(const std::string& yaml, const std::string& csv) {
  write("reduce-bad", "record.csv", csv);
  const auto file = write("reduce-bad", "s1.yaml", yaml);
  try {
    (void)io::reduce_specimen(io::read_specimen(file.string()));
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SpecimenFile, BadFilesAndRecordsAreNamed) {
  const std::string good = record_csv(1.0, 1.0, 1.0);
  const std::string base = specimen_yaml("");
  EXPECT_NE(error_of("specimen: s1\nwidth_mm: 6.35\n", good).find("thickness_mm"),
            std::string::npos);
  EXPECT_NE(error_of(base + "displacement_column: t\n", good).find("either displacement_column"),
            std::string::npos);
  EXPECT_NE(error_of(base + "force_unit: tonne\n", good).find("one of N, kN, lbf"),
            std::string::npos);
  EXPECT_NE(error_of(base + "filter: cfc100\n", good).find("cfc180"), std::string::npos);
  std::string backwards = good;
  backwards.replace(backwards.find("\n3,"), 3, "\n1,"); // time 3 ms written as 1 ms: line 5
  const std::string time_error = error_of(base, backwards);
  EXPECT_NE(time_error.find("record.csv:5"), std::string::npos) << time_error;
  std::string dropouts = "t,load,xa,xb\n";
  for (int i = 0; i < 60; ++i) {
    dropouts += fmt::format("{},{},{},{}\n", i, i, i >= 20 && i < 50 ? "nan" : "1", 30 + i);
  }
  const std::string dropout_error = error_of(base, dropouts);
  EXPECT_NE(dropout_error.find("record.csv:22"), std::string::npos) << dropout_error;
  EXPECT_NE(dropout_error.find("30 samples"), std::string::npos) << dropout_error;
}

} // namespace
} // namespace dermadyn

namespace dermadyn {
namespace {

TEST(SpecimenFile, TheExampleCrossheadRecordReduces) {
  const io::Specimen s = io::read_specimen(DERMADYN_TEST_DATA "/specimen_crosshead.yaml");
  EXPECT_EQ(s.orientation, "perpendicular");
  const data::ReducedCurve c = io::reduce_specimen(s);
  ASSERT_EQ(c.time_ms.size(), 501U);
  EXPECT_NEAR(c.time_ms.back(), 500.0, 1e-9);
  EXPECT_NEAR(c.stretch[250], 1.25, 1e-3);
  EXPECT_NEAR(c.eng_stress_MPa[250], 2.0 * 0.25 + 60.0 * 0.25 * 0.25 * 0.25, 0.01);
}

TEST(SpecimenFile, AFilterTheSamplingCannotCarryIsAnErrorAtTheRecord) {
  const std::string csv = "t,f,d\n0,0,0\n1,1,1\n2,2,2\n3,3,3\n"; // 1 kHz: Nyquist 500 Hz
  const std::string yaml = "specimen: s\nwidth_mm: 1\nthickness_mm: 1\ngauge_length_mm: 10\n"
                           "record: record.csv\ntime_column: t\nforce_column: f\n"
                           "displacement_column: d\nfilter: cfc1000\n";
  const std::string message = error_of(yaml, csv);
  EXPECT_NE(message.find("cannot be filtered so"), std::string::npos) << message;
}

} // namespace
} // namespace dermadyn
