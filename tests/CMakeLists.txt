find_package(GTest CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)  # exr_header_check_test writes every kind of file OpenEXR can
include(GoogleTest)

file(GLOB SPECSHADE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(specshade_tests ${SPECSHADE_TEST_SOURCES})
target_link_libraries(specshade_tests PRIVATE specshade_cli nlohmann_json::nlohmann_json
                      OpenEXR::OpenEXR GTest::gtest_main specshade_warnings)
target_compile_definitions(specshade_tests PRIVATE
  SPECSHADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPECSHADE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# GoogleTest, Eigen and the standard headers most tests include, parsed once instead of in
# each unity batch (or each file with -DCMAKE_UNITY_BUILD=OFF; measured file by file: ~3 s
# less per file, 12 s for the header itself).
target_precompile_headers(specshade_tests PRIVATE
  <gtest/gtest.h> <Eigen/Core> <algorithm> <cmath> <filesystem> <fstream> <sstream> <string> <vector>)
gtest_discover_tests(specshade_tests DISCOVERY_TIMEOUT 60)

# find_package(specshade) works for a consumer project after cmake --install.
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                 -P ${PROJECT_SOURCE_DIR}/cmake/test_install_consumer.cmake)

# The layer rule of the tree (cmake/check_layers.cmake) holds and catches an upward include.
add_test(NAME layer_rule
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layer_rule
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layer_rule_test.cmake)

# The program itself: exit status and output of the README's main job.
add_test(NAME cli_colour_default COMMAND specshade colour)
set_tests_properties(cli_colour_default PROPERTIES PASS_REGULAR_EXPRESSION "\nsample,illuminant,X,Y,Z,x,y,L,a,b,R,G,B,out_of_gamut\ndark_skin,D65,")
add_test(NAME cli_version COMMAND specshade --version)
# Standard input and output ("-"): spectra piped in, colours, differences and light metrics out.
add_test(NAME cli_colour_stdin
         COMMAND sh -c "$<TARGET_FILE:specshade> colour -o - - < ${PROJECT_SOURCE_DIR}/data/reflectances/colorchecker_ohta.csv")
set_tests_properties(cli_colour_stdin PROPERTIES PASS_REGULAR_EXPRESSION "\nsample,illuminant,X,Y,Z,[^\n]*\ndark_skin,D65,")
add_test(NAME cli_delta_e_stdin
         COMMAND sh -c "$<TARGET_FILE:specshade> delta-e colorchecker-ohta - < ${PROJECT_SOURCE_DIR}/data/reflectances/colorchecker_ohta.csv")
set_tests_properties(cli_delta_e_stdin PROPERTIES PASS_REGULAR_EXPRESSION "\ndark_skin,0,0,0,0\n")
add_test(NAME cli_light_stdin
         COMMAND sh -c "$<TARGET_FILE:specshade> light --format json - < ${PROJECT_SOURCE_DIR}/data/illuminants/cie_d65.csv")
set_tests_properties(cli_light_stdin PROPERTIES PASS_REGULAR_EXPRESSION "\"CRI_Ra\": 99\\.9")
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION "^specshade ${PROJECT_VERSION}\n$")
add_test(NAME cli_bad_option COMMAND specshade colour --observer cie2100)
set_tests_properties(cli_bad_option PROPERTIES WILL_FAIL TRUE)
# The paper's figures, written as PNG and EXR into the build tree.
add_test(NAME cli_figures COMMAND specshade figures --out ${CMAKE_CURRENT_BINARY_DIR}/figures --tile 48)
set_tests_properties(cli_figures PROPERTIES PASS_REGULAR_EXPRESSION "fig13.png")

# The HTML report renders in headless Chromium: the gtest writes a sample report into the
# build tree, then tests/report_browser_test.sh opens it (fails when chromium is missing;
# .ci/install-test-dependencies installs it, listed in .ci/debian-test-packages).
add_test(NAME report_sample_html
         COMMAND specshade_tests --gtest_filter=ReportHtml.WritesSampleReportForTheBrowserTest)
set_tests_properties(report_sample_html PROPERTIES
                     ENVIRONMENT "SPECSHADE_SAMPLE_REPORT=${CMAKE_CURRENT_BINARY_DIR}/sample_report.html"
                     PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test"
                     FAIL_REGULAR_EXPRESSION "FAILED"
                     FIXTURES_SETUP specshade_sample_report)
add_test(NAME report_renders_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh ${CMAKE_CURRENT_BINARY_DIR}/sample_report.html)
set_tests_properties(report_renders_in_chromium PROPERTIES FIXTURES_REQUIRED specshade_sample_report TIMEOUT 300)

# The comparison report and the validation atlas, from the command line, with their metrics.
add_test(NAME cli_compare_paper_scene
         COMMAND specshade compare ${PROJECT_SOURCE_DIR}/data/scenes/paper_metals_under_D65_and_A.json
                 --report ${CMAKE_CURRENT_BINARY_DIR}/compare_report --json ${CMAKE_CURRENT_BINARY_DIR}/compare_metrics.json)
set_tests_properties(cli_compare_paper_scene PROPERTIES FIXTURES_SETUP compare_report)
add_test(NAME cli_compare_report_renders_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh ${CMAKE_CURRENT_BINARY_DIR}/compare_report/index.html)
set_tests_properties(cli_compare_report_renders_in_chromium PROPERTIES FIXTURES_REQUIRED compare_report)
add_test(NAME cli_atlas COMMAND specshade atlas --out ${CMAKE_CURRENT_BINARY_DIR}/atlas --json ${CMAKE_CURRENT_BINARY_DIR}/atlas_metrics.json)
set_tests_properties(cli_atlas PROPERTIES FIXTURES_SETUP atlas_report)
# The atlas's white-light table carries each light's colour rendering indices (F11: Ra 82.8,
# CIE 015 83; Rf 80.2, colour_fidelity_index_test.cpp).
add_test(NAME cli_atlas_colour_rendering
         COMMAND python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['white_light']['F11']; assert abs(r['CRI_Ra']-82.83)<0.01 and abs(r['CFI_Rf']-80.15)<0.01, r"
                 ${CMAKE_CURRENT_BINARY_DIR}/atlas_metrics.json)
set_tests_properties(cli_atlas_colour_rendering PROPERTIES FIXTURES_REQUIRED atlas_report)
# The atlas's upsampling cost: every set x method x light; under D65 (the light the sRGB was
# taken under) Jakob & Hanika round-trips all but the clipped samples (p95 below 0.01), and
# every method drifts under A.
add_test(NAME cli_atlas_upsampling_cost
         COMMAND python3 -c "import json,sys; rows=json.load(open(sys.argv[1]))['upsampling_cost']; r={(x['set'],x['method'],x['illuminant']):x for x in rows}; assert len(rows)==4*3*15, len(rows); assert r[('colorchecker','jakob2019','D65')]['dE00_p95']<0.01; assert all(r[('colorchecker',m,'A')]['dE00_mean']>r[('colorchecker',m,'D65')]['dE00_mean'] for m in ('jakob2019','mallett2019','smits1999'))"
                 ${CMAKE_CURRENT_BINARY_DIR}/atlas_metrics.json)
set_tests_properties(cli_atlas_upsampling_cost PROPERTIES FIXTURES_REQUIRED atlas_report)
add_test(NAME cli_atlas_renders_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh ${CMAKE_CURRENT_BINARY_DIR}/atlas/index.html)
set_tests_properties(cli_atlas_renders_in_chromium PROPERTIES FIXTURES_REQUIRED atlas_report)

# `specshade bench` on the paper scenes at a small size, and its HTML report in a browser.
add_test(NAME cli_bench
         COMMAND specshade bench --sections colorchecker,scenes,figures --width 64 --height 40 --figure-tile 24 --repeats 1
                 --scene ${PROJECT_SOURCE_DIR}/data/scenes/paper_metals_under_D65_and_A.json
                 --report ${CMAKE_CURRENT_BINARY_DIR}/bench_report --json ${CMAKE_CURRENT_BINARY_DIR}/bench.json)
set_tests_properties(cli_bench PROPERTIES FIXTURES_SETUP bench_report PASS_REGULAR_EXPRESSION "fastest meeting max")
add_test(NAME cli_bench_report_renders_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh ${CMAKE_CURRENT_BINARY_DIR}/bench_report/index.html)
set_tests_properties(cli_bench_report_renders_in_chromium PROPERTIES FIXTURES_REQUIRED bench_report)

# `colour --report` and `light --report`: the pages with their plots, in a browser.
add_test(NAME cli_colour_report
         COMMAND specshade colour --illuminant D65,A --report ${CMAKE_CURRENT_BINARY_DIR}/colour_report
                 -o ${CMAKE_CURRENT_BINARY_DIR}/colour_report.csv colorchecker)
set_tests_properties(cli_colour_report PROPERTIES FIXTURES_SETUP colour_report)
add_test(NAME cli_colour_report_renders_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh ${CMAKE_CURRENT_BINARY_DIR}/colour_report/index.html)
set_tests_properties(cli_colour_report_renders_in_chromium PROPERTIES FIXTURES_REQUIRED colour_report TIMEOUT 300)
add_test(NAME cli_light_report
         COMMAND specshade light F2 F11 LED-B3 LED-RGB1 A --report ${CMAKE_CURRENT_BINARY_DIR}/light_report
                 -o ${CMAKE_CURRENT_BINARY_DIR}/light_report.csv)
set_tests_properties(cli_light_report PROPERTIES FIXTURES_SETUP light_report)
add_test(NAME cli_light_report_renders_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh ${CMAKE_CURRENT_BINARY_DIR}/light_report/index.html)
set_tests_properties(cli_light_report_renders_in_chromium PROPERTIES FIXTURES_REQUIRED light_report TIMEOUT 300)

# `specshade plot`: spectra and both chromaticity diagrams of the ColorChecker as an HTML page,
# and the page in a browser. cli_plot_test.cpp parses the SVG with pugixml.
find_package(pugixml CONFIG REQUIRED)
target_link_libraries(specshade_tests PRIVATE pugixml::pugixml)
add_test(NAME cli_plot_colorchecker
         COMMAND specshade plot colorchecker --chromaticity=both -o ${CMAKE_CURRENT_BINARY_DIR}/plot_report.html)
set_tests_properties(cli_plot_colorchecker PROPERTIES FIXTURES_SETUP plot_report)
add_test(NAME cli_plot_renders_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh ${CMAKE_CURRENT_BINARY_DIR}/plot_report.html)
set_tests_properties(cli_plot_renders_in_chromium PROPERTIES FIXTURES_REQUIRED plot_report TIMEOUT 300)
