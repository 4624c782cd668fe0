# End-to-end tests of the dermadyn command: the runs a user makes and the bad inputs they may
# give. Each checks the exit status and the message (tests/expect.sh).
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
file(MAKE_DIRECTORY ${OUT})

function(cli_test name rc pattern)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${rc} ${pattern} -- $<TARGET_FILE:dermadyn> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS fast)
endfunction()

# Runs that must work.
cli_test(point_defaults 0 "skin-average uniaxial at 180 /s: engineering UTS [0-9.]+ MPa at stretch 1\\.61. failure at stretch 1\\.61"
         point --out ${OUT}/defaults.csv)
cli_test(point_relaxation 0 "wrote [0-9]+ rows"
         point --material skin-lower --path relaxation --rate-per-s 2 --stretch 1.1,1.2 --hold-ms 1000 --out ${OUT}/relax.csv)
cli_test(point_load_unload 0 "load-unload at 180 /s"
         point --path load-unload --stretch 1.5,1.55 --cycles 2 --out ${OUT}/cycles.csv)
cli_test(point_equibiaxial_file 0 "test-tissue equibiaxial"
         point --material ${DATA}/ogden_prony.yaml --path equibiaxial --stretch 1.3 --out ${OUT}/biax.csv)
cli_test(point_poisson 0 "engineering UTS" point --poisson 0.495 --steps 200 --out ${OUT}/nu.csv)
cli_test(material_list 0 "skin-upper-c +qlv-ogden-damage +G = 1.786 MPa" material list)
cli_test(material_list_tissues 0 "muscle +ogden-prony +G = 0.02356 MPa, nu = 0.49999, K = 1178 MPa [(]decoupled[)]" material list)
cli_test(material_write 0 "wrote .*written.yaml" material write skin-upper-c --out ${OUT}/written.yaml)
cli_test(material_show_file 0 "law: linear-viscoelastic" material show ${DATA}/lve.yaml)
cli_test(material_export_lsdyna 0 "wrote .*skin.k" material export-lsdyna skin-upper --mid 3 --out ${OUT}/skin.k)
cli_test(material_export_lsdyna_print 0 "^         1    0.0011        41        36        38         0         1         2$"
         material export-lsdyna skin-average)
cli_test(bad_export_lsdyna_ti nonzero "skin-average-ti: expected an isotropic skin set for the LS-DYNA user material"
         material export-lsdyna skin-average-ti)
cli_test(bad_export_lsdyna_tissue nonzero "muscle: expected a skin set .* found ogden-prony"
         material export-lsdyna muscle)
cli_test(export_lsdyna 0 "wrote .*/deck/case_se.k: 8 nodes, 1 solids, 0 rigid bodies [(]single-element"
         export lsdyna ${DATA}/case_se.yaml --out ${OUT}/deck)
cli_test(bad_export_lsdyna_case 2 "nope.yaml: expected a readable YAML file, found no such file"
         export lsdyna ${DATA}/nope.yaml --out ${OUT}/deck)
cli_test(point_through_thickness 0 "wrote 201 rows"
         point --material skin-average-ti --direction through-thickness --stretch 0.6 --steps 200 --out ${OUT}/tt.csv)
cli_test(bad_point_direction nonzero "--direction: expected in-plane or through-thickness, found 'sideways'"
         point --direction sideways --out ${OUT}/x.csv)
cli_test(version 0 "dermadyn 0\\.1\\.0" --version)

# A path on which the law is not Drucker-stable runs and says where it becomes unreliable.
cli_test(point_compression_unstable 0 "skin-average-c is not Drucker-stable from stretch 1\\.2[0-9]*"
         point --material skin-average-c --out ${OUT}/unstable.csv)

# Bad input: non-zero exit, file, line, key, expected and found.
cli_test(bad_unknown_material nonzero "--material: expected a built-in set .* found 'skin-medium'"
         point --material skin-medium --out ${OUT}/x.csv)
cli_test(bad_missing_file nonzero "nothere.yaml: expected a readable YAML file, found no such file"
         point --material ${DATA}/nothere.yaml --out ${OUT}/x.csv)
cli_test(bad_yaml_syntax nonzero "bad_syntax.yaml:[0-9]+: expected well-formed YAML"
         point --material ${DATA}/bad_syntax.yaml --out ${OUT}/x.csv)
cli_test(bad_unknown_key nonzero "bad_unknown_key.yaml:7: key 'shear_modulus_MPa': expected one of the keys"
         point --material ${DATA}/bad_unknown_key.yaml --out ${OUT}/x.csv)
cli_test(bad_poisson_file nonzero "bad_poisson.yaml:6: key 'poisson_ratio': expected a value in \\(0, 0\\.5\\), found 0\\.5"
         point --material ${DATA}/bad_poisson.yaml --out ${OUT}/x.csv)
cli_test(bad_prony_sum nonzero "bad_prony_sum.yaml:11: key 'prony.g': expected sum G_i <= 1"
         point --material ${DATA}/bad_prony_sum.yaml --out ${OUT}/x.csv)
cli_test(bad_poisson_flag nonzero "parameter 'poisson_ratio': expected a value in \\(0, 0\\.5\\), found 0\\.5"
         point --poisson 0.5 --out ${OUT}/x.csv)
cli_test(bad_rate_flag nonzero "--rate-per-s: expected a positive strain rate"
         point --rate-per-s -3 --out ${OUT}/x.csv)
cli_test(bad_path nonzero "unknown path 'shear'" point --path shear --out ${OUT}/x.csv)
cli_test(missing_out nonzero "--out is required" point)
cli_test(missing_subcommand nonzero "A subcommand is required" )
cli_test(bad_out_dir nonzero "/nonexistent/dir/x.csv: cannot write \\(No such file or directory\\)" point --steps 10 --out /nonexistent/dir/x.csv)

# Case files: new and run.
add_test(NAME cli.new_and_run_single_element
         COMMAND bash -c "$<TARGET_FILE:dermadyn> new single-element rate_per_s=75 > ${OUT}/se75.yaml && ${EXPECT} 0 'single-element: first erosion after [0-9]+ cycles' -- $<TARGET_FILE:dermadyn> run ${OUT}/se75.yaml --out ${OUT}/se75 --threads 1 && grep -q '\"failure_stretch\": 1.61' ${OUT}/se75/summary.json")
set_tests_properties(cli.new_and_run_single_element PROPERTIES LABELS fast)
# The transversely isotropic skin with a normal the case gives; its frames show it.
add_test(NAME cli.run_ti_normal_from_case
         COMMAND bash -c "$<TARGET_FILE:dermadyn> new single-element material=skin-average-ti material_normal=1,0,0 field_interval_ms=1 > ${OUT}/ti.yaml && ${EXPECT} 0 'single-element: first erosion' -- $<TARGET_FILE:dermadyn> run ${OUT}/ti.yaml --out ${OUT}/ti --threads 1 && grep -q 'Name=.material_normal.' ${OUT}/ti/fields/frame_00000.vtu")
set_tests_properties(cli.run_ti_normal_from_case PROPERTIES LABELS fast)
add_test(NAME cli.bad_material_normal
         COMMAND bash -c "$<TARGET_FILE:dermadyn> new single-element material=skin-average-ti material_normal=up > ${OUT}/ti_bad.yaml && ${EXPECT} nonzero \"ti_bad.yaml:[0-9]+: key 'material_normal': expected layer, or three numbers x,y,z of a nonzero direction, found 'up'\" -- $<TARGET_FILE:dermadyn> run ${OUT}/ti_bad.yaml --out ${OUT}/ti_bad")
set_tests_properties(cli.bad_material_normal PROPERTIES LABELS fast)
cli_test(new_list 0 "dogbone +quarter dogbone" new --list)
cli_test(new_bad_key nonzero "command line: key 'mesh_size': expected a key of set-up dogbone" new dogbone mesh_size=2)
cli_test(new_bad_value nonzero "key 'mesh_size_mm': expected a number in \\[0.05, 20\\] mm, found '-1'" new dogbone mesh_size_mm=-1)
cli_test(new_bad_setup nonzero "key 'SETUP': expected a set-up: one of single-element, dogbone, indentation, sam-relaxation, sam-impact, found 'drop-test'" new drop-test)
cli_test(run_bad_formulation_blocks nonzero "case_bad_blocks.yaml:34: key 'formulation_blocks': expected all, or block names of this set-up separated by commas \\(muscle, adipose, skin\\), found 'fat'"
         run ${DATA}/case_bad_blocks.yaml --out ${OUT}/bad_blocks)
cli_test(run_bad_case nonzero "case_bad_range.yaml:12: key 'time_step_safety'" run ${DATA}/case_bad_range.yaml --out ${OUT}/bad)
cli_test(run_missing_case nonzero "nothere.yaml: expected a readable YAML file" run ${DATA}/nothere.yaml)

# Plot scripts (Debian's python3-matplotlib): a real plot, and bad CSV input with file and line.
set(SCRIPTS ${PROJECT_SOURCE_DIR}/scripts)
add_test(NAME cli.plot_point
         COMMAND bash -c "$<TARGET_FILE:dermadyn> point --steps 200 --out ${OUT}/plot.csv && /usr/bin/python3 ${SCRIPTS}/plot_point.py --out ${OUT}/plots --tension ${OUT}/plot.csv && test -s ${OUT}/plots/tension.png")
add_test(NAME cli.plot_cases
         COMMAND bash -c "$<TARGET_FILE:dermadyn> new single-element > ${OUT}/pc.yaml && $<TARGET_FILE:dermadyn> run ${OUT}/pc.yaml --out ${OUT}/pc && /usr/bin/python3 ${SCRIPTS}/plot_cases.py --out ${OUT}/pc.png --single ${OUT}/pc && test -s ${OUT}/pc.png")
file(WRITE ${OUT}/bad_plot.csv "time_ms,stretch,true_stress_MPa,eng_stress_MPa,failed\n0,1,0,0,0\n1,x,0,0,0\n")
add_test(NAME cli.plot_bad_csv
         COMMAND ${EXPECT} nonzero "bad_plot.csv:3: column stretch: expected a number, found 'x'" -- /usr/bin/python3 ${SCRIPTS}/plot_point.py --out ${OUT}/plots --tension ${OUT}/bad_plot.csv)
set_tests_properties(cli.plot_point cli.plot_cases cli.plot_bad_csv PROPERTIES LABELS fast)

# The mesh check's comparison (examples/study/mesh-check.sh): thresholds within the step pass,
# one over the step or one not found fails --check, a bad thresholds.csv names file and line.
set(COMPARE /usr/bin/python3 ${SCRIPTS}/compare_thresholds.py --step 5 --check --reference ref=${DATA}/thresholds_ref)
add_test(NAME cli.compare_thresholds_within
         COMMAND bash -c "/usr/bin/python3 ${SCRIPTS}/compare_thresholds.py --step 5 --check --reference ref=${DATA}/thresholds_ref near=${DATA}/thresholds_near > ${OUT}/compare.md && grep -Eq '^\\| baseline \\| 3 \\| 45\\.78 \\(no failure 45\\.21\\) \\| 48\\.61 \\(no failure 48\\.05\\) \\| \\+2\\.83 \\|$' ${OUT}/compare.md && grep -q '^near: largest difference from ref 3.96 m/s, within the 5 m/s step$' ${OUT}/compare.md")
add_test(NAME cli.compare_thresholds_over
         COMMAND ${EXPECT} nonzero "far: largest difference from ref 5\\.66 m/s, NOT within the 5 m/s step; 1 threshold\\(s\\) not comparable" -- ${COMPARE} far=${DATA}/thresholds_far)
add_test(NAME cli.compare_thresholds_bad_csv
         COMMAND ${EXPECT} nonzero "thresholds_bad/thresholds.csv:3: column failure_m_s: expected a number, found 'x'" -- ${COMPARE} bad=${DATA}/thresholds_bad)
set_tests_properties(cli.compare_thresholds_within cli.compare_thresholds_over cli.compare_thresholds_bad_csv PROPERTIES LABELS fast)

# Dynamic indentation: the default run to the first erosion (a regression band around the
# 2 mm baseline: 258.9 N/mm at 23.19 mm), the outputs a user looks for, and thread determinism
# with contact and friction (the histories of 1 and 2 threads are the same bytes).
set(DERMADYN $<TARGET_FILE:dermadyn>)
add_test(NAME cli.indentation_default
         COMMAND bash -c "${DERMADYN} new indentation field_interval_ms=1 > ${OUT}/di.yaml && ${EXPECT} 0 'indentation: first erosion after [0-9]+ cycles' -- ${DERMADYN} run ${OUT}/di.yaml --out ${OUT}/di && /usr/bin/python3 -c \"import json,sys; s=json.load(open('${OUT}/di/summary.json')); f=s['failure_force_per_thickness_N_mm']; d=s['failure_displacement_mm']; print(f, d); sys.exit(not (s['failed']==1 and 235<f<287 and 21<d<26 and s['energy_balance_error_max']<1e-3 and s['element_cycles_per_s']>0))\" && head -1 ${OUT}/di/history.csv | grep -q 'contact_all_indenter_z_N.*force_per_thickness_N_mm,centre_displacement_mm' && test $(wc -l < ${OUT}/di/contour.csv) -gt 10")
add_test(NAME cli.indentation_threads_identical
         COMMAND bash -c "${DERMADYN} new indentation variant=curved-sandwiched end_time_ms=0.8 field_interval_ms=0 > ${OUT}/dit.yaml && ${DERMADYN} run ${OUT}/dit.yaml --out ${OUT}/dit1 --threads 1 && ${DERMADYN} run ${OUT}/dit.yaml --out ${OUT}/dit2 --threads 2 && cmp ${OUT}/dit1/history.csv ${OUT}/dit2/history.csv && cmp ${OUT}/dit1/contour.csv ${OUT}/dit2/contour.csv")
set_tests_properties(cli.indentation_default cli.indentation_threads_identical PROPERTIES LABELS fast)
cli_test(indentation_bad_clamp nonzero "case_di_bad_clamp.yaml:10: key 'clamp_width_mm': expected a clamped square wider than the hole by two elements, found 40"
         run ${DATA}/case_di_bad_clamp.yaml --out ${OUT}/bad_di)
cli_test(indentation_bad_variant nonzero "key 'variant': expected one of taut-fixed, taut-sandwiched, curved-sandwiched, found 'loose'"
         new indentation variant=loose)
# Slow: the indentation mesh study's 1 mm run (7,200 elements, about 13 s), regression band
# around 262.0 N/mm at 21.95 mm.
add_test(NAME cli.indentation_1mm
         COMMAND bash -c "${DERMADYN} new indentation mesh_size_mm=1 field_interval_ms=0 > ${OUT}/di1.yaml && ${DERMADYN} run ${OUT}/di1.yaml --out ${OUT}/di1 && /usr/bin/python3 -c \"import json,sys; s=json.load(open('${OUT}/di1/summary.json')); f=s['failure_force_per_thickness_N_mm']; d=s['failure_displacement_mm']; print(f, d); sys.exit(not (s['failed']==1 and 235<f<287 and 19.5<d<24.5))\"")
set_tests_properties(cli.indentation_1mm PROPERTIES LABELS slow)

# dermadyn data: one good run per subcommand, then bad input refused with file:line and column.
cli_test(data_metrics 0 "data_tension_a.csv +8 +1\\.4000 +1\\.5300 failed-column +1\\.6 "
         data metrics ${DATA}/data_tension_a.csv --out ${OUT}/data_metrics.json)
cli_test(data_corridor 0 "corridor of 2 curves, 199 points \\(loading and post-UTS parts\\)"
         data corridor ${DATA}/data_tension_a.csv ${DATA}/data_tension_b.csv --out ${OUT}/data_corridor.csv)
cli_test(data_filter_cfc 0 "cfc180 at 10000 Hz sampling -> column cfc180_force_N"
         data filter ${DATA}/data_signal.csv --column force_N --cfc 180 --out ${OUT}/data_cfc.csv)
# A solver history's rows are not on a grid: --resample-ms interpolates the column onto one
# (0, 0.05, ..., 0.4 ms from the 0-0.4 ms rows) before the filter.
add_test(NAME cli.data_filter_resample
         COMMAND bash -c "${EXPECT} 0 'cfc60 at 20000 Hz sampling -> column cfc60_force_N' -- $<TARGET_FILE:dermadyn> data filter ${DATA}/data_nonuniform.csv --column force_N --cfc 60 --resample-ms 0.05 --out ${OUT}/data_resampled.csv && test \"$(head -1 ${OUT}/data_resampled.csv)\" = time_ms,force_N,cfc60_force_N && sed -n 5p ${OUT}/data_resampled.csv | grep -q '^0.15,1.5,' && ${EXPECT} 2 'resample-ms: expected a step > 0 ms with at most 1e7 samples' -- $<TARGET_FILE:dermadyn> data filter ${DATA}/data_nonuniform.csv --column force_N --cfc 60 --resample-ms 1e-9 --out ${OUT}/data_x.csv")
set_tests_properties(cli.data_filter_resample PROPERTIES LABELS fast)
cli_test(data_filter_butterworth 0 "butterworth4_500Hz_phaseless at 10000 Hz sampling"
         data filter ${DATA}/data_signal.csv --column force_N --butterworth 4 --cutoff-hz 500 --phaseless --out ${OUT}/data_bw.csv)
cli_test(data_compare 0 "ISO/TS 18571 rating +0\\.9[0-9]+ \\(good\\)"
         data compare ${DATA}/data_signal.csv ${DATA}/data_signal_model.csv --x time_ms --y force_N)
cli_test(data_ranksum 0 "two-sided p = 0\\.0285714 \\(exact"
         data ranksum ${DATA}/data_sample_a.csv ${DATA}/data_sample_b.csv --column peak_force_N)
cli_test(data_ranksum_lists 0 "p = 0\\.1 \\(exact" data ranksum --a 4,5,6 --b 1,2,3)
cli_test(data_bad_missing_column nonzero "data_missing_column.csv:1: key 'eng_stress_MPa': expected a column"
         data metrics ${DATA}/data_missing_column.csv)
cli_test(data_bad_reversed nonzero "data_reversed.csv:4: key 'stretch': expected a value above the previous row's 1.2"
         data metrics ${DATA}/data_reversed.csv)
cli_test(data_bad_negative_stretch nonzero "data_negative_stretch.csv:2: key 'stretch': expected a positive stretch, found -5"
         data metrics ${DATA}/data_negative_stretch.csv)
cli_test(data_bad_nan nonzero "data_nan.csv:4: key 'eng_stress_MPa': expected a finite number, found 'nan'"
         data corridor ${DATA}/data_nan.csv ${DATA}/data_tension_a.csv --out ${OUT}/data_x.csv)
cli_test(data_bad_filter_column nonzero "data_signal.csv:1: key 'forc_N': expected a column 'forc_N'"
         data filter ${DATA}/data_signal.csv --column forc_N --cfc 60 --out ${OUT}/data_x.csv)
cli_test(data_bad_time_backwards nonzero "data_time_backwards.csv:5: key 'time_ms': expected a value above"
         data filter ${DATA}/data_time_backwards.csv --column force_N --cfc 60 --out ${OUT}/data_x.csv)
cli_test(data_bad_time_nonuniform nonzero "data_nonuniform.csv:5: key 'time_ms': expected uniform sampling at the first step 0.1 .a solver history: dermadyn data filter --resample-ms STEP."
         data filter ${DATA}/data_nonuniform.csv --column force_N --cfc 60 --out ${OUT}/data_x.csv)
cli_test(data_bad_compare_nan nonzero "data_nan.csv:4: key 'eng_stress_MPa': expected a finite number"
         data compare ${DATA}/data_tension_a.csv ${DATA}/data_nan.csv --x stretch --y eng_stress_MPa)
cli_test(data_bad_cfc nonzero "--cfc: expected one of 60, 180, 600, 1000, found 100"
         data filter ${DATA}/data_signal.csv --column force_N --cfc 100 --out ${OUT}/data_x.csv)

# dermadyn fit: synthetic round-trip data, a short QLV fit, the damage fit, the material file
# read back by the point driver, a Weibull fit and the plot; bad input with file, line, column.
add_test(NAME cli.fit_chain
         COMMAND bash -c "${DERMADYN} fit synthesize --material skin-lower --out ${OUT}/fit && ${DERMADYN} fit qlv --relaxation ${OUT}/fit/relaxation.csv --tension ${OUT}/fit/tension.csv --starts 2 --max-evaluations 1500 --signs all-positive --out ${OUT}/fit/qlv.yaml && ${EXPECT} 0 'fit damage: lam\\* 1\\.5' -- ${DERMADYN} fit damage --tension ${OUT}/fit/tension.csv --params ${OUT}/fit/qlv.yaml --out ${OUT}/fit/skin.yaml && grep -q 'tool: \"dermadyn fit damage\"' ${OUT}/fit/skin.yaml && ${EXPECT} 0 'failure at stretch 1\\.6' -- ${DERMADYN} point --material ${OUT}/fit/skin.yaml --out ${OUT}/fit/check.csv && /usr/bin/python3 ${SCRIPTS}/plot_fit.py --out ${OUT}/fit/fit.png ${OUT}/fit/qlv.yaml.curves ${OUT}/fit/skin.yaml.curves && test -s ${OUT}/fit/fit.png")
set_tests_properties(cli.fit_chain PROPERTIES LABELS fast)
file(WRITE ${OUT}/weibull.csv "energy_J_cm2,damage\n5,0.02\n10,0.1\n15,0.3\n20,0.55\n25,0.75\n30,0.9\n40,0.99\n")
cli_test(fit_weibull 0 "fit weibull: P = 1 - exp\\(-\\(x / 2[0-9.]+\\)\\^[0-9.]+\\)" fit weibull --points ${OUT}/weibull.csv --x energy_J_cm2 --y damage --out ${OUT}/weibull.json)
file(WRITE ${OUT}/fit_nan.csv "time_ms,stretch,true_stress_MPa\n0,1,0\n1,1.1,nan\n")
cli_test(fit_bad_nan nonzero "fit_nan.csv:3: key 'true_stress_MPa': expected a finite number, found 'nan'"
         fit damage --tension ${OUT}/fit_nan.csv --params skin-average --out ${OUT}/x.yaml)
file(WRITE ${OUT}/fit_no_stress.csv "time_ms,stretch,force_N\n0,1,0\n1,1.1,1\n2,1.2,2\n")
cli_test(fit_bad_column nonzero "fit_no_stress.csv:1: key 'true_stress_MPa': expected a column 'true_stress_MPa' .axial Cauchy stress. or 'true_stress_incompressible_MPa' .F lambda / A0, as dermadyn data reduce writes., found columns time_ms, stretch, force_N"
         fit qlv --relaxation ${OUT}/fit_no_stress.csv --tension ${OUT}/fit_no_stress.csv --out ${OUT}/x.yaml)
cli_test(fit_bad_signs nonzero "--signs: expected free, mu-positive, alpha-positive, all-positive or all-negative, found 'positive'"
         fit qlv --relaxation ${DATA}/case_se.yaml --tension ${DATA}/case_se.yaml --signs positive --out ${OUT}/x.yaml)
file(WRITE ${OUT}/fit_small.csv "time_ms,stretch,true_stress_MPa\n0,1,0\n1,1.1,1\n2,1.2,2\n")
cli_test(fit_bad_params_law nonzero "--params: key 'law': expected a qlv-ogden-damage material"
         fit damage --tension ${OUT}/fit_small.csv --params ${DATA}/lve.yaml --out ${OUT}/x.yaml)
# Slow: the round trip of all three built-in sets at the default search (the speed figure).
add_test(NAME cli.fit_round_trip_all_sets COMMAND bash ${PROJECT_SOURCE_DIR}/examples/fit/round-trip.sh ${OUT}/round-trip)
set_tests_properties(cli.fit_round_trip_all_sets PROPERTIES LABELS slow)

# The provisional muscle (examples/materials, issue 6) at the reference data's target: about
# 0.06 MPa true stress at 50 % compression at 183 /s, nu = 0.49999 solved to zero lateral stress.
add_test(NAME cli.muscle_provisional_target
         COMMAND bash -c "${DERMADYN} point --material ${PROJECT_SOURCE_DIR}/examples/materials/muscle-provisional.yaml --rate-per-s 183 --stretch 0.5 --steps 500 --out ${OUT}/muscle.csv && /usr/bin/python3 -c \"import csv,sys; r=list(csv.DictReader(open('${OUT}/muscle.csv')))[-1]; s=float(r['true_stress_MPa']); print(s); sys.exit(not (-0.065 < s < -0.055 and abs(float(r['lateral_stress_MPa'])) < 1e-9))\"")
set_tests_properties(cli.muscle_provisional_target PROPERTIES LABELS fast)

# Skin-adipose-muscle sub-system (issue 6), coarse meshes so the default set stays fast.
set(PY /usr/bin/python3)
add_test(NAME cli.sam_impact_coarse
         COMMAND bash -c "${DERMADYN} new sam-impact impactor=sphere impactor_radius_mm=8.636 velocity_m_s=20 mesh_size_mm=2.5 coarse_size_mm=6 field_interval_ms=0 > ${OUT}/sami.yaml && { ${DERMADYN} run ${OUT}/sami.yaml --out ${OUT}/sami > ${OUT}/sami.log 2>&1 || { cat ${OUT}/sami.log; false; }; } && grep -Eq 'sam-impact: (impactor stopped|first erosion) after [0-9]+ cycles' ${OUT}/sami.log && grep -Eq 'sam-impact: the step each block allows in the first cycle: [a-z]+ [0-9.e-]+ ms, [a-z]+ [0-9.e-]+ ms [(][0-9.]+x[)], [a-z]+ [0-9.e-]+ ms [(][0-9.]+x[)]$' ${OUT}/sami.log && ${PY} -c \"import csv,json,sys; s=json.load(open('${OUT}/sami/summary.json')); h=open('${OUT}/sami/history.csv').readline().strip().split(','); keys=['failed','failure_time_ms','max_damage','max_skin_displacement_mm','edge_max_stretch','impactor_rebound_m_s','peak_force_N']; print({k: s[k] for k in keys}); st=s['step_by_block_ms']; first=float(next(csv.DictReader(open('${OUT}/sami/history.csv')))['time_step_ms']); print(st, first); sys.exit(not (all(k in s for k in keys) and s['peak_force_N'] > 0 and s['max_skin_displacement_mm'] > 0 and 1.0 <= s['edge_max_stretch'] < 1.05 and s['energy_balance_error_max'] < 0.05 and type(s['failed']) is bool and len(set(h)) == len(h) and sorted(st) == ['adipose', 'muscle', 'skin'] and all(b['first_cycle'] > 0 and b['last_cycle'] > 0 for b in st.values()) and abs(min(b['first_cycle'] for b in st.values()) - first) <= 1e-5 * first))\" && test $(wc -l < ${OUT}/sami/impactor_force.csv) -gt 20")
set_tests_properties(cli.sam_impact_coarse PROPERTIES LABELS fast)
# Keys that are each in range but cannot be right together.
add_test(NAME cli.bad_sam_impactor_larger_than_model
         COMMAND bash -c "${DERMADYN} new sam-impact impactor_radius_mm=500 > ${OUT}/big.yaml && ${EXPECT} 2 \"big.yaml:[0-9]+: key 'impactor_radius_mm': expected less than the model radius 60 mm, found 500 mm\" -- ${DERMADYN} run ${OUT}/big.yaml --out ${OUT}/big")
set_tests_properties(cli.bad_sam_impactor_larger_than_model PROPERTIES LABELS fast)
add_test(NAME cli.bad_di_hole_edge
         COMMAND bash -c "${DERMADYN} new indentation hole_edge_radius_mm=30 > ${OUT}/edge.yaml && ${EXPECT} 2 \"edge.yaml:[0-9]+: key 'hole_edge_radius_mm': expected less than the hole's radius 25.4 mm, found 30 mm\" -- ${DERMADYN} run ${OUT}/edge.yaml --out ${OUT}/edge")
set_tests_properties(cli.bad_di_hole_edge PROPERTIES LABELS fast)
# One-point elements with viscous hourglass control under a sphere: the run says it is suspect.
add_test(NAME cli.sam_impact_hourglass_warning
         COMMAND bash -c "${DERMADYN} new sam-impact impactor=sphere impactor_radius_mm=8.636 velocity_m_s=20 mesh_size_mm=2.5 coarse_size_mm=6 field_interval_ms=0 element_formulation=one-point hourglass_form=viscous thickness_size_mm=0 muscle_element_thickness_mm=0 far_field_one_point=none > ${OUT}/samhg.yaml && ${EXPECT} 0 'sam-impact: WARNING hourglass energy 0\\.[1-9][0-9]* of the internal energy' -- ${DERMADYN} run ${OUT}/samhg.yaml --out ${OUT}/samhg && ${PY} -c \"import json,sys; s=json.load(open('${OUT}/samhg/summary.json')); print(s['hourglass_to_internal'], s['warnings']); sys.exit(not (s['numerically_suspect'] is True and s['hourglass_to_internal'] > 0.1 and len(s['warnings']) == 1))\"")
set_tests_properties(cli.sam_impact_hourglass_warning PROPERTIES LABELS fast)
add_test(NAME cli.run_bad_thickness_size
         COMMAND bash -c "${DERMADYN} new sam-impact mesh_size_mm=3 thickness_size_mm=0.01 > ${OUT}/bad_thickness.yaml && ${EXPECT} nonzero 'bad_thickness.yaml:[0-9]+: key .thickness_size_mm.: expected 0 [(]mesh_size_mm[)] or at least 0.05 mm, found 0.01 mm' -- ${DERMADYN} run ${OUT}/bad_thickness.yaml --out ${OUT}/bad_thickness")
set_tests_properties(cli.run_bad_thickness_size PROPERTIES LABELS fast)
add_test(NAME cli.run_bad_far_field_blocks
         COMMAND bash -c "${DERMADYN} new sam-impact mesh_size_mm=3 far_field_one_point=skin,fat > ${OUT}/bad_far.yaml && ${EXPECT} nonzero 'bad_far.yaml:[0-9]+: key .far_field_one_point.: expected none, or block names of this set-up separated by commas [(]muscle, adipose, skin[)], found .fat.' -- ${DERMADYN} run ${OUT}/bad_far.yaml --out ${OUT}/bad_far")
set_tests_properties(cli.run_bad_far_field_blocks PROPERTIES LABELS fast)
add_test(NAME cli.sam_relaxation_coarse
         COMMAND bash -c "${DERMADYN} new sam-relaxation mesh_size_mm=2 coarse_size_mm=3 hold_ms=1 field_interval_ms=0 > ${OUT}/samr.yaml && ${EXPECT} 0 'sam-relaxation: end time' -- ${DERMADYN} run ${OUT}/samr.yaml --out ${OUT}/samr && ${PY} -c \"import json,sys; s=json.load(open('${OUT}/samr/summary.json')); print(s['peak_force_N'], s['relaxed_fraction']); sys.exit(not (350 < s['peak_force_N'] < 550 and 0 < s['relaxed_fraction'] < 1.0 and s['results_valid'] and s['skin_failed'] == 0))\" && head -1 ${OUT}/samr/indenter_force.csv | grep -q 'time_ms,contact_N,filtered_N'")
set_tests_properties(cli.sam_relaxation_coarse PROPERTIES LABELS fast)
# A tube test whose skin tears (3 mm elements, a sharp-edged indenter): the peak is the intact block's,
# no relaxed fraction, the run still valid.
add_test(NAME cli.sam_relaxation_skin_tears
         COMMAND bash -c "${DERMADYN} new sam-relaxation mesh_size_mm=3 coarse_size_mm=4 hold_ms=1 field_interval_ms=0 indenter_edge_radius_mm=0 > ${OUT}/samt.yaml && ${EXPECT} 0 'sam-relaxation: first erosion' -- ${DERMADYN} run ${OUT}/samt.yaml --out ${OUT}/samt && ${PY} -c \"import json,sys; s=json.load(open('${OUT}/samt/summary.json')); print(s['peak_force_N'], s['skin_failure_time_ms'], s['peak_time_ms']); sys.exit(not (s['skin_failed'] == 1 and s['results_valid'] and s['relaxed_fraction'] is None and 800 < s['peak_force_N'] < 2000 and s['peak_time_ms'] <= s['skin_failure_time_ms'] - 0.24))\"")
set_tests_properties(cli.sam_relaxation_skin_tears PROPERTIES LABELS fast)
# The inverse-FE loop converges on a reachable peak force and keeps the point target.
add_test(NAME cli.fit_muscle_coarse
         COMMAND bash -c "${DERMADYN} new sam-relaxation mesh_size_mm=2 coarse_size_mm=3 compression=0.5 > ${OUT}/samf.yaml && ${EXPECT} 0 'muscle: alpha [0-9.]+, mu [0-9.e-]+ MPa; peak force 1[34][0-9.]+ N [(]target 140 N[)]' -- ${DERMADYN} fit muscle --case ${OUT}/samf.yaml --start ${DATA}/muscle_one_term.yaml --target-peak-force-N 140 --alpha-min 3 --alpha-max 12 --tolerance 0.02 --out ${OUT}/samf_muscle.yaml > ${OUT}/samf.log && grep -Eq 'fit muscle: each FE run [0-9]+ elements, about [0-9.]+ GiB, first step [0-9.e-]+ ms: about [0-9]+ cycles to t = [0-9.]+ ms, about [0-9]+ (s|min) on [0-9]+ thread.s.; at most 12 runs' ${OUT}/samf.log && grep -q '^run 0: alpha' ${OUT}/samf.log && grep -q 'point_stress_MPa: -0.06,' ${OUT}/samf_muscle.yaml && grep -q 'converged: true' ${OUT}/samf_muscle.yaml && ${DERMADYN} point --material ${OUT}/samf_muscle.yaml --out ${OUT}/samf_point.csv")
set_tests_properties(cli.fit_muscle_coarse PROPERTIES LABELS fast)
# The two-target fit with the stiffening term (coarse mesh, 66 % travel): converges on a
# reachable peak force with the point stress kept, and the muscle file runs.
add_test(NAME cli.fit_muscle_stiffening
         COMMAND bash -c "${DERMADYN} new sam-relaxation mesh_size_mm=2 coarse_size_mm=3 > ${OUT}/sams.yaml && ${EXPECT} 0 'muscle: alpha 7, mu [0-9.e-]+ MPa [+] alpha2 -20, mu2 -[0-9.e-]+ MPa [(]share [0-9.e-]+[)]; peak force 4[3-6][0-9][0-9.]* N [(]target 450 N[)]' -- ${DERMADYN} fit muscle --case ${OUT}/sams.yaml --start ${DATA}/muscle_one_term.yaml --stiffening-alpha -20 --share-min 0.001 --share-max 0.05 --target-peak-force-N 450 --tolerance 0.03 --out ${OUT}/sams_muscle.yaml && grep -q 'point_stress_MPa: -0.06,' ${OUT}/sams_muscle.yaml && grep -q 'converged: true' ${OUT}/sams_muscle.yaml && ${DERMADYN} point --material ${OUT}/sams_muscle.yaml --path uniaxial --stretch 0.4 --out ${OUT}/sams_point.csv")
set_tests_properties(cli.fit_muscle_stiffening PROPERTIES LABELS fast)
add_test(NAME cli.fit_muscle_stiffening_bad
         COMMAND ${EXPECT} nonzero "--stiffening-alpha: Value 5 not in range" -- $<TARGET_FILE:dermadyn> fit muscle --case ${DATA}/../expect.sh --stiffening-alpha 5 --out ${OUT}/never.yaml)
set_tests_properties(cli.fit_muscle_stiffening_bad PROPERTIES LABELS fast)
# The scoreboard smoke test: every experiment on coarse meshes, one material, with the plots.
add_test(NAME cli.validate_quick
         COMMAND bash -c "${EXPECT} 0 'validate: [0-9]+ rows [(][0-9]+ inside their band, 0 failed[)]' -- ${DERMADYN} validate --quick --out ${OUT}/val && grep -q 'sub-system tube test, 66 % travel' ${OUT}/val/scoreboard.md && grep -q 'dynamic indentation, curved-sandwiched' ${OUT}/val/scoreboard.md && /usr/bin/python3 -c \"import json,sys; b=json.load(open('${OUT}/val/scoreboard.json')); q=[r['quantity'] for r in b['rows']]; print(len(q)); sys.exit(not (b['quick'] and len(q) >= 45 and 'peak force change at 120 mm' in q))\" && test -s ${OUT}/val/skin-average.png")
set_tests_properties(cli.validate_quick PROPERTIES LABELS fast)
add_test(NAME cli.fit_muscle_two_terms_one_term_form
         COMMAND bash -c "${DERMADYN} new sam-relaxation > ${OUT}/sam2.yaml && ${EXPECT} 2 'expected a start set with one Ogden term, found 2 [(]fit a two-term set with --stiffening-alpha' -- ${DERMADYN} fit muscle --case ${OUT}/sam2.yaml --out ${OUT}/never2.yaml")
set_tests_properties(cli.fit_muscle_two_terms_one_term_form PROPERTIES LABELS fast)
cli_test(validate_bad_material nonzero "--material: expected a built-in set .*found 'skin-nonesuch'"
         validate --material skin-nonesuch --quick --out ${OUT}/val_bad)
cli_test(validate_muscle_refused nonzero "--material muscle: expected a skin law"
         validate --material muscle --quick --out ${OUT}/val_bad)
cli_test(validate_no_study_folder nonzero "--study: Directory does not exist"
         validate --quick --study ${OUT}/no_such_study --out ${OUT}/val_bad)
add_test(NAME cli.bad_sam_dome
         COMMAND bash -c "${DERMADYN} new sam-impact dome_radius_mm=30 > ${OUT}/samd.yaml && ${EXPECT} nonzero \"samd.yaml:[0-9]+: key 'dome_radius_mm': expected 0 \\\\(flat\\\\) or more than the model radius 60 mm, found 30 mm\" -- ${DERMADYN} run ${OUT}/samd.yaml --out ${OUT}/samd")
set_tests_properties(cli.bad_sam_dome PROPERTIES LABELS fast)
add_test(NAME cli.bad_sam_muscle
         COMMAND bash -c "${DERMADYN} new sam-relaxation muscle_material=beef > ${OUT}/samm.yaml && ${EXPECT} nonzero \"samm.yaml:[0-9]+: key 'muscle_material': expected a built-in set .* found 'beef'\" -- ${DERMADYN} run ${OUT}/samm.yaml --out ${OUT}/samm")
set_tests_properties(cli.bad_sam_muscle PROPERTIES LABELS fast)
add_test(NAME cli.bad_sam_filter
         COMMAND bash -c "${DERMADYN} new sam-impact force_filter_order=3 > ${OUT}/samo.yaml && ${EXPECT} nonzero \"samo.yaml:[0-9]+: key 'force_filter_order': expected an even number of poles, found 3\" -- ${DERMADYN} run ${OUT}/samo.yaml --out ${OUT}/samo")
set_tests_properties(cli.bad_sam_filter PROPERTIES LABELS fast)
add_test(NAME cli.bad_sam_edge
         COMMAND bash -c "${DERMADYN} new sam-impact impactor_edge_radius_mm=30 > ${OUT}/same.yaml && ${EXPECT} nonzero \"same.yaml:[0-9]+: key 'impactor_edge_radius_mm': expected an edge radius at most the radius 20 mm, found 30 mm\" -- ${DERMADYN} run ${OUT}/same.yaml --out ${OUT}/same")
set_tests_properties(cli.bad_sam_edge PROPERTIES LABELS fast)

# The output folder and outputs of a run when things go wrong (tests/run_cli.sh): a full
# disk, a second run on one folder, a rerun, SIGTERM.
foreach(check full_disk lock rerun signal)
  add_test(NAME cli.run_${check}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.sh ${check} ${DERMADYN} ${OUT})
  set_tests_properties(cli.run_${check} PROPERTIES LABELS fast)
endforeach()
cli_test(new_line_break_in_value nonzero "key 'material': expected a value on one line"
         new single-element "material=skin-average\nend_stretch: 3")
cli_test(bad_case_directory 2 "data: expected a readable YAML file, found a directory"
         run ${DATA} --out ${OUT}/x)
cli_test(bad_threads_zero 2 "--threads: Value 0 not in range" run ${DATA}/case_se.yaml --threads 0)
cli_test(bad_tolerance nonzero "key 'threshold_tolerance_m_s': expected at least 1.5e-07 m/s"
         study ${DATA}/bad_study_tolerance.yaml --out ${OUT}/bad_study)

# Impact studies (tests/study_cli.sh): workers, MPI ranks, threshold against matrix, kill and
# resume, report.
foreach(check workers mpi threshold resume report)
  add_test(NAME cli.study_${check}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_cli.sh ${check} ${DERMADYN} ${OUT})
  set_tests_properties(cli.study_${check} PROPERTIES LABELS fast)
endforeach()
cli_test(bad_study_key nonzero "bad_study_key.yaml:5: key 'velocity_steps_m_s': expected one of the keys"
         study ${DATA}/bad_study_key.yaml --out ${OUT}/bad_study)
cli_test(bad_study_mass nonzero "bad_study_mass.yaml:2: key 'masses_g\\[1\\]': expected a positive number, found -3"
         study ${DATA}/bad_study_mass.yaml --out ${OUT}/bad_study)
cli_test(bad_study_impactor nonzero "bad_study_impactor.yaml:14: key 'configurations\\[0\\].impactor': expected one of cylinder, sphere, found 'cone'"
         study ${DATA}/bad_study_impactor.yaml --out ${OUT}/bad_study)
cli_test(bad_study_velocity nonzero "bad_study_velocity.yaml:10: key 'case.velocity_m_s': expected a sam-impact key the study does not set itself"
         study ${DATA}/bad_study_velocity.yaml --out ${OUT}/bad_study)
cli_test(bad_study_range nonzero "bad_study_range.yaml:4: key 'velocity_max_m_s': expected more than velocity_min_m_s \\(10\\), found 5"
         study ${DATA}/bad_study_range.yaml --out ${OUT}/bad_study)
cli_test(bad_study_dome nonzero "bad_study_dome.yaml:12: key 'configurations\\[0\\] \\(baseline\\) dome_radius_mm': expected 0 \\(flat\\) or more than the model radius 60 mm, found 30 mm"
         study ${DATA}/bad_study_dome.yaml --out ${OUT}/bad_study_dome)
cli_test(bad_study_duplicate nonzero "bad_study_duplicate.yaml:17: key 'configurations\\[1\\].name': expected a name no other configuration has, found 'baseline' again"
         study ${DATA}/bad_study_duplicate.yaml --out ${OUT}/bad_study)
cli_test(bad_study_new nonzero "command line: key 'configurations': expected a built-in configuration: one of baseline, .*, found 'pm-cone'"
         new study configurations=pm-cone)
cli_test(bad_risk_function 2 "nope.yaml: expected a readable YAML file, found no such file"
         risk --function ${DATA}/nope.yaml --mass-g 5 --radius-mm 8 --velocity-m-s 50)
cli_test(bad_risk_region 2 "--region: .*not in .*pectoralis-major"
         risk --function ${DATA}/nope.yaml --region knee)
cli_test(bad_report_dir nonzero "nothere/results.sqlite: no results store"
         report ${OUT}/nothere)
cli_test(new_study 0 "- name: ra-sphere" new study configurations=all mode=matrix)

# The kill test (issue 30; slow): a small study and a single run killed at 10 random moments
# (SIGKILL and SIGTERM in turn), resumed, compared with uninterrupted runs byte for byte.
add_test(NAME cli.kill_test
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/kill_test.sh ${DERMADYN} ${OUT}/kill 10)
set_tests_properties(cli.kill_test PROPERTIES LABELS slow)

# Size and cost up front (issues 29 and 30): a model over the memory limit is refused at the
# key that sizes it, before anything is allocated, with the estimate; a path of too many rows
# is refused; a run prints its size and its estimated cycles and time first.
add_test(NAME cli.run_too_large
         COMMAND bash -c "$<TARGET_FILE:dermadyn> new sam-impact > ${OUT}/large.yaml && ${EXPECT} 2 'large.yaml:[0-9]+: key .mesh_size_mm.: expected a model of at most 0.1 GiB .--memory-limit-gib, of [0-9.]+ GiB of this machine; --allow-large lifts the limit., found 1.934e.04 elements, about 0.1[0-9]+ GiB' -- $<TARGET_FILE:dermadyn> run ${OUT}/large.yaml --out ${OUT}/large --memory-limit-gib 0.1 && test ! -e ${OUT}/large/history.csv")
set_tests_properties(cli.run_too_large PROPERTIES LABELS fast)
add_test(NAME cli.run_mesh_too_large_before_allocation
         COMMAND bash -c "$<TARGET_FILE:dermadyn> new sam-impact mesh_size_mm=0.05 thickness_size_mm=0.05 > ${OUT}/huge.yaml && ${EXPECT} 2 'huge.yaml:[0-9]+: key .mesh_size_mm.: expected a model of at most .* found [0-9.]+e.0[78] elements, at least [0-9]+ GiB' -- $<TARGET_FILE:dermadyn> run ${OUT}/huge.yaml --out ${OUT}/huge --memory-limit-gib 4")
set_tests_properties(cli.run_mesh_too_large_before_allocation PROPERTIES LABELS fast)
cli_test(point_too_many_rows 2 "--steps, --cycles: expected at most 1e.07 rows in all, found 2e.11"
         point --path load-unload --cycles 100000000 --out ${OUT}/rows.csv)
add_test(NAME cli.run_prints_cost
         COMMAND bash -c "$<TARGET_FILE:dermadyn> new single-element > ${OUT}/cost.yaml && ${EXPECT} 0 'single-element: 1 elements .0 selectively reduced., 8 nodes, about 0.0[0-9]+ GiB; 1 thread' -- $<TARGET_FILE:dermadyn> run ${OUT}/cost.yaml --out ${OUT}/cost --threads 1 && ${EXPECT} 0 'single-element: first step [0-9.e-]+ ms: about [0-9]+ cycles to t = [0-9.]+ ms at that step, about [0-9.]+ s on 1 thread' -- $<TARGET_FILE:dermadyn> run ${OUT}/cost.yaml --out ${OUT}/cost --threads 1 && grep -Eq '\"estimated_cycles\": [0-9]+' ${OUT}/cost/summary.json && grep -Eq '\"estimated_wall_s\": [0-9]' ${OUT}/cost/summary.json")
set_tests_properties(cli.run_prints_cost PROPERTIES LABELS fast)

# The README's and the user guide's command blocks run as written, in order, from an empty
# folder (scripts/guide.sh): the fast ones here, every one in the slow set.
foreach(doc README docs/user-guide)
  string(REPLACE "/" "_" doc_name ${doc})
  add_test(NAME cli.guide_${doc_name}
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/guide.sh --keep ${OUT}/guide ${PROJECT_SOURCE_DIR}/${doc}.md)
  # Both guides run examples that write under the repository's out/: one at a time.
  set_tests_properties(cli.guide_${doc_name} PROPERTIES LABELS fast TIMEOUT 600
                       RESOURCE_LOCK repository_out)
  add_test(NAME cli.guide_${doc_name}_all
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/guide.sh --all --keep ${OUT}/guide_all ${PROJECT_SOURCE_DIR}/${doc}.md)
  set_tests_properties(cli.guide_${doc_name}_all PROPERTIES LABELS slow TIMEOUT 21600
                       RESOURCE_LOCK repository_out)
endforeach()
# Threads not given: a model whose cycle is too little work for two threads runs on one, and
# says why (issue 29: small runs were 10-80x slower on two threads of a shared machine).
add_test(NAME cli.run_small_model_one_thread
         COMMAND bash -c "$<TARGET_FILE:dermadyn> new indentation field_interval_ms=0 > ${OUT}/onethread.yaml && ${EXPECT} 0 'indentation: 1200 elements .0 selectively reduced., [0-9]+ nodes, about [0-9.]+ GiB; 1 thread.s. .a cycle of about 0.4 ms of work: more do not pay below 0.8 ms; --threads N sets them.' -- $<TARGET_FILE:dermadyn> run ${OUT}/onethread.yaml --out ${OUT}/onethread && grep -q '\"threads\": 1,' ${OUT}/onethread/summary.json")
set_tests_properties(cli.run_small_model_one_thread PROPERTIES LABELS fast)

# LS-DYNA keyword decks: the export -> run round trip, a body-model-like region, bad decks.
foreach(check round_trip hbm bad)
  add_test(NAME cli.lsdyna_${check}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lsdyna_cli.sh ${check} $<TARGET_FILE:dermadyn>
                   ${OUT} ${PROJECT_SOURCE_DIR}/scripts)
  set_tests_properties(cli.lsdyna_${check} PROPERTIES LABELS fast)
endforeach()

# Raw tension records (tests/reduce_cli.sh): a synthetic lab's record reduced to its curve.
add_test(NAME cli.data_reduce_synthetic_lab
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reduce_cli.sh $<TARGET_FILE:dermadyn> ${OUT}
                 ${PROJECT_SOURCE_DIR}/scripts)
set_tests_properties(cli.data_reduce_synthetic_lab PROPERTIES LABELS fast)

# Several specimens to table 9's three sets (issue 27 point 4) with intervals (point 3): three
# synthetic specimens (skin-average, -upper, -lower at 1 % noise) fitted to the corridor's mean
# with a bootstrap over specimens, and to its bounds; the three sets' small-strain shear moduli
# (sum mu alpha / 2) in the order lower < average < upper, each set with its report and plot.
add_test(NAME cli.fit_specimens_corridor_bounds
         COMMAND bash -c "set -e; d=${OUT}/specimens; rm -rf $d; for s in average upper lower; do ${DERMADYN} fit synthesize --material skin-$s --noise-percent 1 --seed 5 --out $d/$s > /dev/null; done; ${EXPECT} 0 'intervals: bootstrap over specimens .1[0-9] refits' -- ${DERMADYN} fit qlv --relaxation $d/average/relaxation.csv $d/upper/relaxation.csv $d/lower/relaxation.csv --tension $d/average/tension.csv $d/upper/tension.csv $d/lower/tension.csv --combine corridor --bounds --intervals bootstrap --resamples 10 --starts 1 --max-evaluations 800 --out $d/skin.yaml; for f in skin skin-upper skin-lower; do test -s $d/$f.yaml.report.md && test -s $d/$f.yaml.png && grep -q 'uncertainty:' $d/$f.yaml; done; ${PY} -c \"import re,sys; g=lambda f: (lambda t: float(re.search(r'mu_MPa: .([-0-9.e]+)', t).group(1))*float(re.search(r'alpha: .([-0-9.e]+)', t).group(1))/2)(open('$d/'+f+'.yaml').read()); lo,av,up=g('skin-lower'),g('skin'),g('skin-upper'); print(lo,av,up); sys.exit(not lo < av < up)\"")
set_tests_properties(cli.fit_specimens_corridor_bounds PROPERTIES LABELS fast)
# A curve of F lambda / A0 (data reduce's true_stress_incompressible_MPa) keeps its measure's
# name in the fit's .curves/ files, and the plot reads it; a Cauchy curve keeps true_stress_MPa.
add_test(NAME cli.fit_curves_name_their_measure
         COMMAND bash -c "set -e; d=${OUT}/measure; rm -rf $d; ${DERMADYN} fit synthesize --material skin-average --seed 3 --out $d > /dev/null; sed '1s/true_stress_MPa/true_stress_incompressible_MPa/' $d/tension.csv > $d/tension_f.csv; ${DERMADYN} fit qlv --relaxation $d/relaxation.csv --tension $d/tension_f.csv --starts 1 --max-evaluations 200 --out $d/skin.yaml > /dev/null; head -n 1 $d/skin.yaml.curves/tension_f.csv | grep -qx 'time_ms,stretch,true_stress_incompressible_MPa,model_true_stress_incompressible_MPa'; head -n 1 $d/skin.yaml.curves/relaxation.csv | grep -qx 'time_ms,stretch,true_stress_MPa,model_true_stress_MPa'; test -s $d/skin.yaml.png")
set_tests_properties(cli.fit_curves_name_their_measure PROPERTIES LABELS fast)
# Curves that declare the errors their records share whole (as data reduce writes them) have
# them propagated: the intervals' method names each, in the report and the material file, and
# the SE of g_3 (the 10 /s term, which a gauge length moves most) grows.
add_test(NAME cli.fit_propagates_declared_record_errors
         COMMAND bash -c "set -e; d=${OUT}/declared; rm -rf $d; ${DERMADYN} fit synthesize --material skin-average --noise-percent 0.1 --seed 3 --out $d > /dev/null; for c in relaxation tension; do (echo '# stretch_scale_sd: 0.0005'; echo '# stress_scale_sd: 0.003'; cat $d/$c.csv) > $d/$c-e.csv; done; ${DERMADYN} fit qlv --relaxation $d/relaxation.csv --tension $d/tension.csv --starts 1 --max-evaluations 300 --no-plots --out $d/plain.yaml > /dev/null; ${EXPECT} 0 'with 4 systematic error.s. of records propagated to first order: relaxation-e: gauge length .0.05 %.; relaxation-e: section .0.3 %.; tension-e: gauge length' -- ${DERMADYN} fit qlv --relaxation $d/relaxation-e.csv --tension $d/tension-e.csv --starts 1 --max-evaluations 300 --no-plots --out $d/declared.yaml; grep -q 'systematic error' $d/declared.yaml; ${PY} -c \"import re,sys; se=lambda f: float(re.search(r'name: g_3, value: [^,]+, standard_error: ([^,]+)', open('$d/'+f+'.yaml').read()).group(1)); a,b=se('plain'),se('declared'); print(a,b); sys.exit(not b > 1.5*a)\"")
set_tests_properties(cli.fit_propagates_declared_record_errors PROPERTIES LABELS fast)
# Issue 27's synthetic lab, 50 seeds through reduce and fit: every parameter inside its 95 %
# interval in at least 90 % of them (bench/fit_intervals_coverage.sh; about 6 min on 2 cores).
add_test(NAME bench.fit_intervals_coverage
         COMMAND env DERMADYN=$<TARGET_FILE:dermadyn>
                 bash ${PROJECT_SOURCE_DIR}/bench/fit_intervals_coverage.sh 50)
set_tests_properties(bench.fit_intervals_coverage PROPERTIES LABELS slow TIMEOUT 3600)
cli_test(fit_bad_bootstrap_one_specimen nonzero "--intervals: key 'intervals': expected at least 3 relaxation and 3 tension curves for a bootstrap over specimens .or --intervals linearised., found 1 relaxation and 1 tension curves"
         fit qlv --relaxation ${OUT}/fit_small.csv --tension ${OUT}/fit_small.csv --intervals bootstrap --out ${OUT}/x.yaml)
cli_test(fit_bad_bounds_one_specimen nonzero "--bounds: key 'bounds': expected at least 2 relaxation and 2 tension curves"
         fit qlv --relaxation ${OUT}/fit_small.csv --tension ${OUT}/fit_small.csv --bounds --out ${OUT}/x.yaml)
cli_test(fit_bad_combine nonzero "--combine: key 'combine': expected all or corridor, found 'mean'"
         fit qlv --relaxation ${OUT}/fit_small.csv --tension ${OUT}/fit_small.csv --combine mean --out ${OUT}/x.yaml)
