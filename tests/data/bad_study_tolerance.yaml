mode: threshold
masses_g: [1, 40]
velocity_min_m_s: 10
velocity_max_m_s: 150
velocity_step_m_s: 30
threshold_tolerance_m_s: 1e-8
configurations:
  - name: baseline
    region: pectoralis-major
    impactor: sphere
    impactor_radius_mm: 8.636
    material: skin-average
