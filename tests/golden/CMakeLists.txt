# Golden cases: bake (and later render) outputs compared with tests/golden/<case>/ref/.
add_golden_test(NAME star_field CONFIG scene.yaml)
add_golden_test(NAME bake_small CONFIG scene.yaml)
add_golden_test(NAME render_times CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_terrain CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_grass CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_water CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_motion_blur CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_depth_of_field CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_post CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_post_styles CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
# The physical sky (issue 13): noon, 6 degrees, sunset, -6 and -12 degrees, a hazy afternoon, and
# the HDRI for other engines at sun 10 degrees (with the atmosphere's tables it bakes).
add_golden_test(NAME render_physical_noon CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_physical_twilight CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_physical_hazy CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME sky_hdri CONFIG scene.yaml)
