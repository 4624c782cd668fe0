# A specimen file (dermadyn data reduce): a crosshead record in s and kN.
specimen: crosshead-1
orientation: perpendicular
width_mm: 6.35
thickness_mm: 3.669
gauge_length_mm: 33
record: specimen_record.csv
time_column: time_s
time_unit: s
force_column: load_kN
force_unit: kN
displacement_column: crosshead_mm
filter: cfc60
