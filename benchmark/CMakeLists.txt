# mobmanip_bench: Google Benchmark suite (names and protocol: docs/performance.md, "Benchmark protocol").
# Off in a plain build: configure with -DMOBMANIP_BUILD_BENCHMARKS=ON.
find_package(benchmark REQUIRED)
find_package(orocos_kdl QUIET)

add_executable(mobmanip_bench bench_arm.cpp bench_chain.cpp bench_line.cpp bench_mobile.cpp)
target_link_libraries(mobmanip_bench PRIVATE mobmanip::mobmanip benchmark::benchmark_main)
mobmanip_set_warnings(mobmanip_bench)

if(orocos_kdl_FOUND)
  target_sources(mobmanip_bench PRIVATE bench_kdl.cpp)
  target_include_directories(mobmanip_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(mobmanip_bench PRIVATE ${orocos_kdl_LIBRARIES})
  message(STATUS "mobmanip_bench: Orocos KDL found, KDL baselines included")
else()
  message(STATUS "mobmanip_bench: Orocos KDL not found, KDL baselines skipped")
endif()

if(TARGET mobmanip_render)
  target_sources(mobmanip_bench PRIVATE bench_render.cpp)
  target_link_libraries(mobmanip_bench PRIVATE mobmanip::render)
endif()
if(TARGET mobmanip_sim)
  target_sources(mobmanip_bench PRIVATE bench_sim.cpp)
  target_link_libraries(mobmanip_bench PRIVATE mobmanip::sim)
endif()
if(TARGET mobmanip_sim AND TARGET mobmanip_render)  # the replay page: a run, then its page; the sim's cameras
  target_sources(mobmanip_bench PRIVATE bench_replay_html.cpp)
  set_source_files_properties(bench_sim.cpp PROPERTIES COMPILE_DEFINITIONS MOBMANIP_BENCH_HAVE_RENDER=1)
endif()

if(MOBMANIP_BUILD_TESTS)
  # smoke test: the suite starts and the fast benchmarks run (timings are read from a real run, not here)
  add_test(NAME benchmark_smoke
    COMMAND mobmanip_bench "--benchmark_filter=BM_ForwardKinematics$|BM_Jacobian$|BM_Wheel" --benchmark_min_time=0.01)
  set_tests_properties(benchmark_smoke PROPERTIES LABELS benchmark)
endif()
