,# Reference viscoelastic skin (LS-DYNA *MAT_VISCOELASTIC form) for tests: moduli are the
# small-strain equivalents of skin-average (G0 = 2.303 MPa, G_inf = 0.127 G0, nu = 0.435).
law: linear-viscoelastic
name: skin-average-lve
source: "small-strain equivalent of skin-average (test data)"
density_g_per_mm3: 1.1e-3
bulk_modulus_MPa: 16.95
short_time_shear_modulus_MPa: 2.303
long_time_shear_modulus_MPa: 0.292
decay_per_s: 100
