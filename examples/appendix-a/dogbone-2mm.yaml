# dermadyn case: dogbone
# quarter dogbone in tension, one grip held, the other pulled (ch. 3, appendix A)
# Reproduces: source ch. 3 dogbone tension at 1-180 /s and appendix A mesh sensitivity
# Run: dermadyn run FILE.yaml --out DIR
setup: dogbone  # quarter dogbone in tension, one grip held, the other pulled (ch. 3, appendix A); a text value
material: skin-average  # built-in set (dermadyn material list) or a material file, relative to the case file; a text value
rate_per_s: 180  # nominal strain rate: grip speed over grip separation [1/s]; a number in [0.001, 100000] 1/s
end_stretch: 1.9  # nominal stretch (grip travel / grip separation) at which the run ends if nothing erodes; a number in [1.001, 5]
rise_time_ms: 1.0  # the grip speed rises linearly over this time (limits ringing) [ms]; a number in [1e-06, 1e+06] ms
gauge_width_mm: 6.35  # width of the gauge section [mm]; a number in [0.1, 100] mm
gauge_length_mm: 33  # length of the gauge section [mm]; a number in [1, 500] mm
grip_width_mm: 25  # width of the grip tabs [mm]; a number in [0.2, 200] mm
grip_length_mm: 25  # length of each grip tab [mm]; a number in [1, 200] mm
fillet_radius_mm: 14  # radius of the fillet between gauge and tab [mm]; a number in [0.5, 200] mm
thickness_mm: 3.669  # specimen thickness [mm]; a number in [0.1, 50] mm
mesh_size_mm: 2  # target element size [mm]; a number in [0.05, 20] mm
time_step_safety: 0.9  # factor on the stable time step of the stiffest element; a number in [0.01, 1]
hourglass_form: viscous  # Flanagan-Belytschko hourglass control form; one of viscous, stiffness
element_formulation: one-point  # hex8 formulation: one-point with hourglass control (LS-DYNA ELFORM 1) or fully integrated, selectively reduced (ELFORM 2: 2x2x2 points, F-bar, no hourglass modes); one of one-point, selective-reduced
formulation_blocks: all  # element blocks that take element_formulation, comma-separated (all: every block); the others are one-point; a text value
hourglass_coefficient: 0.1  # hourglass coefficient (LS-DYNA default 0.1); a number in [0, 1]
bulk_viscosity_linear: 0.06  # linear bulk viscosity coefficient; a number in [0, 1]
bulk_viscosity_quadratic: 1.5  # quadratic bulk viscosity coefficient; a number in [0, 10]
end_at_first_erosion: true  # end the run when the first element erodes; true or false
history_interval_ms: 0.01  # time between history rows [ms]; a number in [1e-06, 1e+06] ms
subcycle_max: 1  # time-step subcycling (LS-DYNA *CONTROL_SUBCYCLE): the largest multiple of the run's step an element group may take, 1 (off), 2 or 4; an integer in [1, 4]
field_interval_ms: 0.5  # time between VTU field frames (0: none) [ms]; a number in [0, 1e+06] ms
