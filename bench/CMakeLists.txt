find_package(benchmark 1.5 REQUIRED CONFIG)
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)

add_executable(vsnav_geometry_bench geometry_bench.cpp)
target_link_libraries(vsnav_geometry_bench PRIVATE vsnav::geometry opencv_core opencv_calib3d benchmark::benchmark)
vsnav_warnings(vsnav_geometry_bench)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
add_executable(vsnav_sim_bench sim_bench.cpp)
target_link_libraries(vsnav_sim_bench PRIVATE vsnav::sim opencv_core opencv_imgproc benchmark::benchmark)
vsnav_warnings(vsnav_sim_bench)
