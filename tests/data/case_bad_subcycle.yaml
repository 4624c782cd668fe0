# dermadyn case: single-element
# 1 mm skin cube, symmetry on three faces, top face pulled (appendix A verification)
# Reproduces: source appendix A: single-element code verification against the material law
# Run: dermadyn run FILE.yaml --out DIR
setup: single-element  # 1 mm skin cube, symmetry on three faces, top face pulled (appendix A verification); a text value
material: skin-average  # built-in set (dermadyn material list) or a material file, relative to the case file; a text value
path: tension  # tension to end_stretch, or load past lam*, unload, reload; one of tension, load-unload-reload
rate_per_s: 180  # engineering strain rate [1/s]; a number in [0.001, 100000] 1/s
end_stretch: 1.7  # stretch at the end of the path; a number in [1.001, 5]
unload_from_stretch: 1.5  # load-unload-reload: stretch where unloading starts; a number in [1.001, 5]
unload_to_stretch: 1.2  # load-unload-reload: stretch where reloading starts; a number in [1, 5]
time_step_safety: 0.9  # factor on the stable time step of the stiffest element; a number in [0.01, 1]
hourglass_form: viscous  # Flanagan-Belytschko hourglass control form; one of viscous, stiffness
element_formulation: one-point  # hex8 formulation: one-point with hourglass control (LS-DYNA ELFORM 1) or fully integrated, selectively reduced (ELFORM 2: 2x2x2 points, F-bar, no hourglass modes); one of one-point, selective-reduced
formulation_blocks: all  # element blocks that take element_formulation, comma-separated (all: every block); the others are one-point; a text value
hourglass_coefficient: 0.1  # hourglass coefficient (LS-DYNA default 0.1); a number in [0, 1]
bulk_viscosity_linear: 0.06  # linear bulk viscosity coefficient; a number in [0, 1]
bulk_viscosity_quadratic: 1.5  # quadratic bulk viscosity coefficient; a number in [0, 10]
end_at_first_erosion: true  # end the run when the first element erodes; true or false
history_interval_ms: 0.01  # time between history rows [ms]; a number in [1e-06, 1e+06] ms
subcycle_max: 3  # time-step subcycling (LS-DYNA *CONTROL_SUBCYCLE): the largest multiple of the run's step an element group may take, 1 (off), 2 or 4; an integer in [1, 4]
field_interval_ms: 0.2  # time between VTU field frames (0: none) [ms]; a number in [0, 1e+06] ms
material_normal: layer  # the skin's normal N for a transversely isotropic set (-ti): layer (each element's layer normal, the skin surface's) or x,y,z (one direction for every element); a text value
