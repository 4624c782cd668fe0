# dermadyn case: indentation
# dynamic indentation of clamped skin by a hemispherical indenter (ch. 4 and 6)
# Reproduces: source ch. 4 DI experiment (415 +- 107 N/mm at 28.77 +- 3.84 mm), ch. 6 DI model
# Run: dermadyn run FILE.yaml --out DIR
setup: indentation  # dynamic indentation of clamped skin by a hemispherical indenter (ch. 4 and 6); a text value
material: skin-average  # built-in set (dermadyn material list) or a material file, relative to the case file; a text value
variant: taut-sandwiched  # edge held at the hole, skin between plates, or domed skin between plates; one of taut-fixed, taut-sandwiched, curved-sandwiched
skin_thickness_mm: 2.96  # skin thickness (mean of 18 samples) [mm]; a number in [0.1, 50] mm
hole_diameter_mm: 50.8  # diameter of the clamp plates' hole [mm]; a number in [1, 1000] mm
clamp_width_mm: 40  # side of the clamped square sample [mm]; a number in [1, 2000] mm
hole_edge_radius_mm: 1.0  # rounding of the plates' hole edge [mm]; a number in [0, 100] mm
screws: 22  # screws around the sample (sandwiched); an integer in [0, 1000]
screw_offset_mm: 50.8  # half-size of the square the screws sit on [mm]; a number in [1, 1000] mm
dome_height_mm: 5.0  # curved-sandwiched: centre height of the elliptical dome (not in the reference data) [mm]; a number in [0, 100] mm
indenter_diameter_mm: 12.7  # hemispherical tip diameter [mm]; a number in [0.1, 500] mm
indenter_mass_g: 9000  # mass of the impactor [g]; a number in [0.001, 1e+07] g
velocity_m_s: 7  # impact velocity [m/s]; a number in [0.001, 10000] m/s
indenter_friction: 0.1  # skin-indenter Coulomb friction; a number in [0, 10]
plate_friction: 1.0  # skin-plate Coulomb friction; a number in [0, 10]
poisson_ratio: 0  # override the skin set's Poisson ratio (0: keep the set's); a number in [0, 0.49999]
mesh_size_mm: 2.0  # target element size (at least 2 elements through the thickness) [mm]; a number in [0.05, 20] mm
end_time_ms: 8  # end of the run if nothing erodes [ms]; a number in [1e-06, 1e+06] ms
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
field_interval_ms: 0.2  # time between VTU field frames (0: none) [ms]; a number in [0, 1e+06] ms
material_normal: layer  # the skin's normal N for a transversely isotropic set (-ti): layer (each element's layer normal, the skin surface's) or x,y,z (one direction for every element); a text value
