# Reference viscoelastic skin (LS-DYNA *MAT_VISCOELASTIC form), derived from skin-average:
# G0 = 2.303 MPa (table 9 shear modulus), G_inf = 0.127 G0 (table 9 G_inf), K from nu = 0.435:
# K = 2 G0 (1 + nu) / (3 (1 - 2 nu)) = 16.95 MPa. One decay rate, 100 /s, the fastest term of
# the average set with a non-zero weight: a simplification for comparison runs, not a fit.
law: linear-viscoelastic
name: skin-average-lve
source: "small-strain one-term equivalent of skin-average (dermadyn examples, derived, not fitted)"
density_g_per_mm3: 1.1e-3
bulk_modulus_MPa: 16.95
short_time_shear_modulus_MPa: 2.303
long_time_shear_modulus_MPa: 0.292
decay_per_s: 100
