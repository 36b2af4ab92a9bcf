# The demo map ./run.sh opens is not shipped: cropcloud-cli generates it at build time from a fixed seed, so it is
# identical on every machine and costs nothing in the repository (a 112-plot synthetic wheat trial, seed 000).
set(CROPCLOUD_DEMO_DIR ${CMAKE_BINARY_DIR}/demo)
set(CROPCLOUD_DEMO_MAP ${CROPCLOUD_DEMO_DIR}/demo-wheat-plots.las)
set(CROPCLOUD_DEMO_TRUTH ${CROPCLOUD_DEMO_DIR}/demo-wheat-plots-truth.csv)
add_custom_command(
  OUTPUT ${CROPCLOUD_DEMO_MAP} ${CROPCLOUD_DEMO_TRUTH}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CROPCLOUD_DEMO_DIR}
  COMMAND cropcloud-cli synth wheat-plots --seed 7 --out ${CROPCLOUD_DEMO_MAP} --truth ${CROPCLOUD_DEMO_TRUTH}
  DEPENDS cropcloud-cli
  COMMENT "Generating the demo map (synthetic wheat trial, seed 7)"
  VERBATIM)
add_custom_target(demo_map ALL DEPENDS ${CROPCLOUD_DEMO_MAP} ${CROPCLOUD_DEMO_TRUTH})
