#include "io/point_csv.hpp"

#include "io/output_file.hpp"

#include <fmt/format.h>

namespace dermadyn::io {

std::string point_csv_header() {
  return "time_ms,stretch,true_stress_MPa,eng_stress_MPa,damage,max_stretch,failed,"
         "lateral_stretch,J,drucker_stable,lateral_stress_MPa,wave_speed_mm_per_ms,normal_stretch";
}

void write_point_csv(const std::string& path, const std::vector<point::PointRow>& rows) {
  OutputFile out(path);
  out << point_csv_header() << '\n';
  for (const point::PointRow& r : rows) {
    out << fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:d},{:.10g},{:.10g},{:d},"
                       "{:.6g},{:.6g},{:.10g}\n",
                       r.time_ms, r.stretch, r.true_stress_MPa, r.eng_stress_MPa, r.damage,
                       r.max_stretch, r.failed ? 1 : 0, r.lateral_stretch, r.J,
                       r.drucker_stable ? 1 : 0, r.lateral_stress_MPa, r.wave_speed_mm_per_ms,
                       r.normal_stretch);
  }
  out.commit();
}

} // namespace dermadyn::io
