find_package(benchmark 1.5 REQUIRED CONFIG)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc features2d calib3d video)

add_executable(vsnav_geometry_bench geometry_bench.cpp)
target_link_libraries(vsnav_geometry_bench PRIVATE vsnav::geometry opencv_core opencv_calib3d benchmark::benchmark)
vsnav_warnings(vsnav_geometry_bench)

# The room scene and the allocation counter are the laser tests' own (tests/laser, tests/support).
add_executable(vsnav_laser_bench laser_bench.cpp "${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp")
target_include_directories(vsnav_laser_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(vsnav_laser_bench PRIVATE vsnav::laser opencv_core opencv_imgproc benchmark::benchmark)
vsnav_warnings(vsnav_laser_bench)

# The renderer's baseline is the previous renderer the tests keep as their oracle (tests/sim).
add_executable(vsnav_sim_bench sim_bench.cpp "${PROJECT_SOURCE_DIR}/tests/sim/reference_renderer.cpp")
target_include_directories(vsnav_sim_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(vsnav_sim_bench PRIVATE vsnav::sim opencv_core opencv_imgproc benchmark::benchmark)
vsnav_warnings(vsnav_sim_bench)

# The vision benchmarks reuse the tests' synthetic posters and planted matches (tests/support, tests/vision), and
# measure the ESM tracker against the textbook ESM, the tests' oracle (tests/vision/reference_esm_tracker), also
# on the thesis experiment's frames (a mission flown by vsnav::experiments, scenarios/).
add_executable(vsnav_vision_bench vision_bench.cpp "${PROJECT_SOURCE_DIR}/tests/vision/reference_esm_tracker.cpp")
target_include_directories(vsnav_vision_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(vsnav_vision_bench PRIVATE vsnav::vision vsnav::experiments opencv_video benchmark::benchmark)
target_compile_definitions(vsnav_vision_bench PRIVATE "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\"")
vsnav_warnings(vsnav_vision_bench)

# The stereo benchmarks reuse the tests' planted stereo scenes (tests/vision) and render pairs with the simulator.
add_executable(vsnav_stereo_bench stereo_bench.cpp)
target_include_directories(vsnav_stereo_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(vsnav_stereo_bench PRIVATE vsnav::vision vsnav::sim opencv_calib3d benchmark::benchmark)
vsnav_warnings(vsnav_stereo_bench)
# ViSP, a bench-only optional dependency (scripts/install-deps.sh --bench): its template trackers are
# baselines of our ESM tracker. Without it those baselines are skipped and the bench says so.
find_package(VISP 3.5 QUIET COMPONENTS visp_core visp_tt)
if(VISP_FOUND)
  # ViSP 3.5's headers are not valid C++20: its adapter is compiled apart, as C++17.
  add_library(vsnav_visp_baselines STATIC visp_template_trackers.cpp)
  set_target_properties(vsnav_visp_baselines PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_link_libraries(vsnav_visp_baselines PRIVATE visp_core visp_tt PUBLIC Eigen3::Eigen opencv_core)
  vsnav_warnings(vsnav_visp_baselines)
  target_link_libraries(vsnav_vision_bench PRIVATE vsnav_visp_baselines)
  target_compile_definitions(vsnav_vision_bench PRIVATE VSNAV_HAVE_VISP)
  message(STATUS "vision bench: ViSP ${VISP_VERSION} found; its template trackers are ESM baselines")
else()
  message(STATUS "vision bench: ViSP not found; its ESM baselines are skipped (scripts/install-deps.sh --bench)")
endif()

# Detection success against distance on posters rendered by the simulator (tests/vision/poster_range_scene.hpp).
add_executable(vsnav_detection_range_bench detection_range_bench.cpp)
target_include_directories(vsnav_detection_range_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(vsnav_detection_range_bench PRIVATE vsnav::vision vsnav::sim)
vsnav_warnings(vsnav_detection_range_bench)

# The per-tick cost of a route against a single mission in the same world: whole simulated missions.
add_executable(vsnav_route_cost_bench route_cost_bench.cpp)
target_link_libraries(vsnav_route_cost_bench PRIVATE vsnav::experiments vsnav::sim)
target_compile_definitions(vsnav_route_cost_bench PRIVATE "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\"")
vsnav_warnings(vsnav_route_cost_bench)
