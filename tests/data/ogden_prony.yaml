# A two-term Ogden-Prony tissue for tests (not a calibrated tissue); mu_j a_j > 0 for each term.
law: ogden-prony
name: test-tissue
source: "test data"
density_g_per_mm3: 1.0e-3
poisson_ratio: 0.49
ogden:
  mu_MPa: [0.01, -0.002]
  alpha: [8, -4]
prony:
  g: [0.5, 0.3]
  beta_per_s: [1000, 10]
