# dermadyn material file (units: mm, ms, g, N, MPa; rates as published in 1/s)
law: qlv-ogden-ti-damage
name: "skin-average-ti"
source: "human skin, average set: dissertation ch. 5 table 9 (Ogden, Prony, damage) + ch. 6 table 10's compression term on the through-thickness stretch lam_N only (transversely isotropic, docs/theory.md); nu = 0.435 (ch. 6); failure stretch = lam_UTS; density 1.1 g/cm^3 (IT'IS database, not in the source)"
density_g_per_mm3: 0.0011  # mass density in the reference configuration; (0, 0.1] g/mm^3
poisson_ratio: 0.435  # small-strain Poisson ratio nu of the Hill volumetric term; (0, 0.5)
ogden:  # W = sum mu_j/a_j (l1^a_j + l2^a_j + l3^a_j - 3 + (J^(-m a_j) - 1)/m)
  mu_MPa: [0.431]  # Ogden modulus mu_j of each term (any sign); (-10000, 10000) MPa, nonzero
  alpha: [10.7]  # Ogden exponent a_j of each term (any sign); [-100, 100], nonzero
prony:  # G(t) = G_inf + sum G_i exp(-beta_i t), G_inf = 1 - sum G_i
  g: [0.043, 0.314, 0.24, 0.277, 0]  # weight G_i of each Prony term of the reduced relaxation function; [0, 1]
  beta_per_s: [0.1, 1, 10, 100, 1000]  # decay rate beta_i of each Prony term; (0, inf) 1/s
damage:  # D = d1 (lam - lam*) + d2 (lam - lam*)^2 on the largest stretch so far
  d1: 3.189  # linear damage coefficient D1; [0, inf)
  d2: 0.001  # quadratic damage coefficient D2; [0, inf)
  initiation_stretch: 1.47  # damage initiation stretch lam* (max tangent stiffness); [1, 10)
  failure_stretch: 1.61  # failure stretch lam_f (lam_UTS): the element erodes there; (1, 10)
switches:  # as in the published user material
  viscoelastic: true
  damage: true
  erosion: true
