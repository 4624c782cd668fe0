mode: matrix
masses_g: [1, 40]
velocity_min_m_s: 10
velocity_max_m_s: 70
velocity_step_m_s: 30
threshold_tolerance_m_s: 8
case:
  mesh_size_mm: 3
  coarse_size_mm: 6
  field_interval_ms: 0
configurations:
  - name: baseline
    region: pectoralis-major
    impactor: sphere
    impactor_radius_mm: 8.636
    material: skin-average
    dome_radius_mm: 30
