# test material (a copy of skin-average)
law: qlv-ogden-damage
name: test-skin
source: test
density_g_per_mm3: 0.0011
poisson_ratio: 0.45
ogden:
  mu_MPa: [0.431]
  alpha: [10.7]
  mu_MPa: [0.6]
prony:
  g: [0.043, 0.314, 0.24, 0.277, 0]
  beta_per_s: [0.1, 1, 10, 100, 1000]
damage:
  d1: 3.189
  d2: 0.001
  initiation_stretch: 1.47
  failure_stretch: 1.61
switches:
  viscoelastic: true
  damage: true
  erosion: true
