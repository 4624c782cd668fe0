# dermadyn material file (units: mm, ms, g, N, MPa; rates as published in 1/s)
law: ogden-prony
name: "muscle-one-term"
source: "the built-in muscle until 2026-12-16: one Ogden term, alpha 7 (judgement), mu by dermadyn fit muscle to 0.06 MPa at 50 % compression, 183 /s (Balaraman et al. 2006)"
density_g_per_mm3: 0.00104  # mass density in the reference configuration; (0, 0.1] g/mm^3
volumetric: decoupled  # hill: the skin law's compressible Ogden; decoupled: isochoric Ogden + K (J - 1 - ln J), Prony on the deviator (LS-DYNA MAT_077_O)
poisson_ratio: 0.49999  # small-strain Poisson ratio nu of the Hill volumetric term; (0, 0.5)
ogden:  # W = sum mu_j/a_j (l1^a_j + l2^a_j + l3^a_j - 3 + (J^(-m a_j) - 1)/m)
  mu_MPa: [0.006853776636]  # Ogden modulus mu_j of each term (any sign); (-10000, 10000) MPa, nonzero
  alpha: [7]  # Ogden exponent a_j of each term (any sign); [-100, 100], nonzero
prony:  # G(t) = G_inf + sum G_i exp(-beta_i t), G_inf = 1 - sum G_i
  g: [0.45, 0.2, 0.15, 0.1, 0.05]  # weight G_i of each Prony term of the reduced relaxation function; [0, 1]
  beta_per_s: [1000, 100, 10, 1, 0.1]  # decay rate beta_i of each Prony term; (0, inf) 1/s
