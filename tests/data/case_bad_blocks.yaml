# dermadyn case: sam-impact
# rigid impactor on a skin-adipose-muscle body region (ch. 7 and 8)
# Reproduces: source ch. 7 sub-system impacts (40 g, 40 mm cylinder at 5 and 11 m/s), ch. 8 study
# Run: dermadyn run FILE.yaml --out DIR
setup: sam-impact  # rigid impactor on a skin-adipose-muscle body region (ch. 7 and 8); a text value
material: skin-average  # built-in set (dermadyn material list) or a material file, relative to the case file; a text value
region: pectoralis-major  # body region of table 14 (thicknesses, model radius, base); one of pectoralis-major, external-oblique, rectus-abdominis
skin_thickness_mm: 0  # skin thickness (0: the region's) [mm]; a number in [0, 50] mm
adipose_thickness_mm: 0  # adipose thickness (0: the region's) [mm]; a number in [0, 200] mm
muscle_thickness_mm: 0  # muscle thickness (0: the region's) [mm]; a number in [0, 200] mm
model_radius_mm: 0  # radius of the tissue cylinder (0: the region's, 60 or 125) [mm]; a number in [0, 2000] mm
base: region  # base support: the region's (PM, EO held vertically; RA free), held vertically, or free; one of region, held, free
edge: free  # model edge free or held in every direction; one of free, fixed
dome_radius_mm: 0  # radius of a domed (spherical) body surface (0: flat) [mm]; a number in [0, 100000] mm
impactor: cylinder  # rigid sphere, or flat-faced cylinder with a rounded edge; one of cylinder, sphere
impactor_radius_mm: 20  # impactor radius (validation: 40 mm diameter; study: 8.636 mm) [mm]; a number in [0.1, 500] mm
impactor_edge_radius_mm: 1  # cylinder: rounding of the face's edge [mm]; a number in [0, 500] mm
impactor_mass_g: 40  # impactor mass [g]; a number in [0.001, 1e+06] g
velocity_m_s: 11  # impact velocity [m/s]; a number in [0.001, 10000] m/s
friction: 0.1  # skin-impactor Coulomb friction; a number in [0, 10]
mesh_size_mm: 3  # element size under and around the impactor (at least 2 through the skin) [mm]; a number in [0.05, 20] mm
coarse_size_mm: 6  # element size at the model edge and towards the base [mm]; a number in [0.05, 100] mm
fine_radius_factor: 2.5  # radius of the fine region in impactor radii; a number in [0.5, 100]
end: impactor-stops  # end when the impactor stops (source), when it leaves the skin, or at end_time_ms (a skin erosion ends the run in every case with end_at_first_erosion); one of impactor-stops, impactor-leaves, end-time
end_time_ms: 20  # latest end of the run [ms]; a number in [1e-06, 1e+06] ms
force_cutoff_hz: 4000  # -3 dB point of the force low pass (source: 4000 Hz) [Hz]; a number in [1, 1e+07] Hz
force_filter_order: 4  # poles of the zero-phase Butterworth low pass (even); an integer in [2, 20]
adipose_material: adipose  # adipose law: built-in set or material file (ogden-prony); a built-in set (dermadyn material list) or a .yaml material file
muscle_material: muscle  # muscle law: built-in set or material file (ogden-prony); a built-in set (dermadyn material list) or a .yaml material file
muscle_poisson_ratio: 0  # override the muscle's Poisson ratio (0: keep the set's; source 0.49999); a number in [0, 0.49999]
time_step_safety: 0.9  # factor on the stable time step of the stiffest element; a number in [0.01, 1]
hourglass_form: viscous  # Flanagan-Belytschko hourglass control form; one of viscous, stiffness
element_formulation: selective-reduced  # hex8 formulation: one-point with hourglass control (LS-DYNA ELFORM 1) or fully integrated, selectively reduced (ELFORM 2: 2x2x2 points, F-bar, no hourglass modes); one of one-point, selective-reduced
formulation_blocks: skin,fat  # element blocks that take element_formulation, comma-separated (all: every block); the others are one-point; a text value
hourglass_coefficient: 0.1  # hourglass coefficient (LS-DYNA default 0.1); a number in [0, 1]
bulk_viscosity_linear: 0.06  # linear bulk viscosity coefficient; a number in [0, 1]
bulk_viscosity_quadratic: 1.5  # quadratic bulk viscosity coefficient; a number in [0, 10]
end_at_first_erosion: true  # end the run when the first element erodes; true or false
history_interval_ms: 0.01  # time between history rows [ms]; a number in [1e-06, 1e+06] ms
subcycle_max: 1  # time-step subcycling (LS-DYNA *CONTROL_SUBCYCLE): the largest multiple of the run's step an element group may take, 1 (off), 2 or 4; an integer in [1, 4]
field_interval_ms: 0.2  # time between VTU field frames (0: none) [ms]; a number in [0, 1e+06] ms
material_normal: layer  # the skin's normal N for a transversely isotropic set (-ti): layer (each element's layer normal, the skin surface's) or x,y,z (one direction for every element); a text value
thickness_size_mm: 0  # element thickness through the skin and at the top of the adipose (0: mesh_size_mm) [mm]
skin_elements: 2  # least number of elements through the skin
muscle_element_thickness_mm: 0  # least element thickness in the muscle (0: as graded) [mm]
far_field_one_point: none  # blocks one-point outside the fine region
