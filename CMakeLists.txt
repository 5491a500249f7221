cmake_minimum_required(VERSION 3.16)
project(seadyn LANGUAGES CXX)

# Two ways to build:
#  - as a catkin package (scripts/build: catkin_make in build/ws), the normal way;
#  - SEADYN_CORE_ONLY=ON: plain CMake, the ROS-free core, the CLI and the core tests only
#    (used for the sanitizer build and for quick iteration).
option(SEADYN_CORE_ONLY "Build only the ROS-free core, CLI and core tests (no catkin)" OFF)
option(SEADYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEADYN_BENCHMARKS "Build the Google Benchmark programs under test/bench" ON)
# SEADYN_FUZZ=ON: the libFuzzer targets of test/fuzz (scripts/fuzz). Needs clang and
# SEADYN_CORE_ONLY=ON; everything is then built with ASan + UBSan and libFuzzer's coverage.
option(SEADYN_FUZZ "Build the libFuzzer targets under test/fuzz (clang, core only)" OFF)
if(SEADYN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEADYN_FUZZ needs clang (libFuzzer); the C++ compiler is "
            "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}): configure a new build directory "
            "with -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz does)")
  endif()
  if(NOT SEADYN_CORE_ONLY)
    message(FATAL_ERROR "SEADYN_FUZZ needs SEADYN_CORE_ONLY=ON (the fuzz targets are ROS-free)")
  endif()
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(muparser REQUIRED)  # user-model expressions (DRAG, TFNU, CURU)

if(NOT SEADYN_CORE_ONLY)
  # The node: every ROS dependency below is a Debian package (scripts/setup).
  set(SEADYN_CATKIN_COMPONENTS roscpp tf2 tf2_ros std_msgs std_srvs geometry_msgs sensor_msgs
      nav_msgs visualization_msgs diagnostic_updater nodelet rosgraph_msgs)
  find_package(catkin REQUIRED COMPONENTS ${SEADYN_CATKIN_COMPONENTS} message_generation)
  find_package(urdfdom REQUIRED)
  add_message_files(FILES CableState.msg)
  add_service_files(FILES RunStatic.srv LoadDeck.srv RunMode.srv RunCheck.srv)
  generate_messages(DEPENDENCIES std_msgs geometry_msgs)
  catkin_package(
    INCLUDE_DIRS include
    LIBRARIES seadyn_core seadyn_ros
    CATKIN_DEPENDS ${SEADYN_CATKIN_COMPONENTS} message_runtime
    DEPENDS EIGEN3)
endif()

set(SEADYN_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
if(SEADYN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SEADYN_FUZZ)
  # The core too: fuzzer-no-link gives libFuzzer its coverage of the code under test.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------------------------
# seadyn_core: deck -> model -> physics and solvers -> results. Eigen and the standard library.
set(SEADYN_CORE_SOURCES
  src/common/codes.cc
  src/common/demand.cc
  src/common/format.cc
  src/common/large_memory.cc
  src/common/text.cc
  src/common/user_expression.cc
  src/deck/diagnostics.cc
  src/deck/keywords.cc
  src/deck/record_reader.cc
  src/deck/tokenizer.cc
  src/deck/problem_records.cc
  src/deck/sao_records.cc
  src/deck/sao_option_records.cc
  src/deck/sao_check_records.cc
  src/deck/ship_loads.cc
  src/deck/tape_file.cc
  src/deck/reader.cc
  src/deck/memory.cc
  src/deck/word_names.cc
  src/physics/material_law.cc
  src/physics/catenary.cc
  src/physics/line_element.cc
  src/physics/drag.cc
  src/physics/time_function.cc
  src/physics/user_models.cc
  src/physics/rotation.cc
  src/physics/ship_loads_builtin.cc
  src/physics/ship_load_table.cc
  src/deck/user_records.cc
  src/model/model.cc
  src/model/environment.cc
  src/model/user_model_builder.cc
  src/model/builder.cc
  src/model/builder_nodes.cc
  src/model/builder_bodies.cc
  src/model/builder_elements.cc
  src/model/subanalysis.cc
  src/model/subanalysis_builder.cc
  src/model/subanalysis_builder_payout.cc
  src/solve/force_model.cc
  src/solve/force_model_assembly.cc
  src/solve/force_model_drag.cc
  src/solve/force_model_limits.cc
  src/solve/force_model_setup.cc
  src/solve/force_model_rigid.cc
  src/solve/rigid_bodies.cc
  src/solve/surface_loads.cc
  src/solve/heading_load_tangent.cc
  src/solve/sparse_solver.cc
  src/solve/static_solver.cc
  src/solve/viscous_relaxation.cc
  src/solve/tsss.cc
  src/solve/stepper.cc
  src/solve/integrator.cc
  src/solve/integrator_context.cc
  src/solve/integrator_dim.cc
  src/solve/integrator_newmark.cc
  src/solve/integrator_newmark_rfb.cc
  src/solve/integrator_newmark_iterated.cc
  src/solve/dynamics.cc
  src/solve/mass.cc
  src/solve/payout.cc
  src/analysis/inventory.cc
  src/analysis/check.cc
  src/analysis/mode.cc
  src/analysis/analysis.cc
  src/analysis/static_analysis.cc
  src/analysis/tsss_analysis.cc
  src/analysis/dyn_analysis.cc
  src/analysis/mode_analysis.cc
  src/analysis/chek_analysis.cc
  src/run/check.cc
  src/run/echo.cc
  src/run/restart_file.cc
  src/run/session.cc
  src/run/results.cc
  src/run/report.cc
  src/run/plot.cc
  src/run/plot_svg.cc
  src/run/progress.cc
)
add_library(seadyn_core ${SEADYN_CORE_SOURCES})
target_include_directories(seadyn_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(seadyn_core PUBLIC Eigen3::Eigen)
target_link_libraries(seadyn_core PRIVATE muparser::muparser)
target_compile_options(seadyn_core PRIVATE ${SEADYN_WARNINGS})

# The command-line program.
add_executable(seadyn src/cli/main.cc)
target_link_libraries(seadyn PRIVATE seadyn_core)
target_compile_options(seadyn PRIVATE ${SEADYN_WARNINGS})
if(NOT SEADYN_CORE_ONLY)
  set_target_properties(seadyn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# ---------------------------------------------------------------------------------------------
# Tests of the core (gtest). The same list under catkin and under plain CMake.
set(SEADYN_CORE_TEST_SOURCES
  test/common/common_test.cc
  test/deck/tokenizer_test.cc
  test/deck/record_reader_test.cc
  test/deck/problem_records_test.cc
  test/deck/sao_records_test.cc
  test/deck/ship_loads_test.cc
  test/deck/tape_file_test.cc
  test/deck/reader_test.cc
  test/physics/material_law_test.cc
  test/physics/catenary_test.cc
  test/physics/line_element_test.cc
  test/physics/drag_test.cc
  test/physics/time_function_test.cc
  test/physics/user_models_test.cc
  test/physics/rotation_test.cc
  test/physics/ship_load_table_test.cc
  test/deck/user_records_test.cc
  test/model/builder_test.cc
  test/model/environment_test.cc
  test/model/subanalysis_builder_test.cc
  test/solve/force_model_test.cc
  test/solve/rigid_bodies_test.cc
  test/solve/surface_loads_test.cc
  test/solve/sparse_solver_test.cc
  test/solve/static_solver_test.cc
  test/solve/static_options_test.cc
  test/solve/viscous_relaxation_test.cc
  test/solve/tsss_test.cc
  test/solve/mass_test.cc
  test/solve/payout_test.cc
  test/analysis/check_test.cc
  test/analysis/mode_test.cc
  test/analysis/analysis_test.cc
  test/solve/catenary_validation_test.cc
  test/solve/towed_body_validation_test.cc
  test/solve/numbering_test.cc
  test/solve/bad_states_test.cc
  test/solve/orcaflex_static_test.cc
  test/solve/dynamics_pendulum_test.cc
  test/solve/dynamics_string_test.cc
  test/solve/dynamics_damping_test.cc
  test/solve/seabed_test.cc
  test/solve/dynamics_run_test.cc
  test/solve/dynamics_alloc_test.cc
  test/solve/dynamics_orcaflex_test.cc
  test/solve/dynamics_steady_test.cc
  test/solve/dynamics_live_test.cc
  test/solve/examples_dynamic_test.cc
  test/decks/decks_test.cc
  test/run/restart_file_test.cc
  test/run/session_test.cc
  test/run/results_test.cc
  test/run/cli_test.cc
  test/run/plot_test.cc
  test/run/progress_test.cc
  test/run/session_dynamic_test.cc
  test/run/golden_test.cc
  test/layering_test.cc
)
# The repository itself: in the catkin workspace the package directory is a directory of links
# to the repository's entries (scripts/build), which std::filesystem resolves.
get_filename_component(SEADYN_REAL_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/package.xml" REALPATH)
get_filename_component(SEADYN_REAL_SOURCE_DIR "${SEADYN_REAL_SOURCE_DIR}" DIRECTORY)
set(SEADYN_TEST_DEFINES
  SEADYN_SOURCE_DIR="${SEADYN_REAL_SOURCE_DIR}"
  SEADYN_CLI="$<TARGET_FILE:seadyn>")

if(SEADYN_CORE_ONLY)
  enable_testing()
  find_package(GTest REQUIRED)
  add_executable(seadyn_core_tests ${SEADYN_CORE_TEST_SOURCES})
  target_link_libraries(seadyn_core_tests PRIVATE seadyn_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(seadyn_core_tests PRIVATE ${SEADYN_TEST_DEFINES})
  target_compile_options(seadyn_core_tests PRIVATE ${SEADYN_WARNINGS})
  add_dependencies(seadyn_core_tests seadyn)
  add_test(NAME seadyn_core_tests COMMAND seadyn_core_tests)
elseif(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(seadyn_core_tests ${SEADYN_CORE_TEST_SOURCES})
  # catkin links gtest but not its main.
  target_link_libraries(seadyn_core_tests seadyn_core GTest::gtest_main)
  target_compile_definitions(seadyn_core_tests PRIVATE ${SEADYN_TEST_DEFINES})
  target_compile_options(seadyn_core_tests PRIVATE ${SEADYN_WARNINGS})
  add_dependencies(seadyn_core_tests seadyn)
endif()

# ---------------------------------------------------------------------------------------------
# libFuzzer targets (test/fuzz), run by scripts/fuzz. The input gate is the node's
# (src/ros/input_gate.cc, Eigen only), compiled in here since the core build has no node.
if(SEADYN_FUZZ)
  foreach(target deck restart_file input_gate)
    add_executable(${target}_fuzz test/fuzz/${target}_fuzz.cc)
    target_link_libraries(${target}_fuzz PRIVATE seadyn_core)
    target_compile_options(${target}_fuzz PRIVATE ${SEADYN_WARNINGS})
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  endforeach()
  target_sources(input_gate_fuzz PRIVATE src/ros/input_gate.cc)
endif()

# ---------------------------------------------------------------------------------------------
# Benchmarks (Google Benchmark), run by scripts/bench.
if(SEADYN_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(seadyn_bench_read_build test/bench/read_build_bench.cc)
  target_link_libraries(seadyn_bench_read_build PRIVATE seadyn_core benchmark::benchmark benchmark::benchmark_main)
  target_compile_options(seadyn_bench_read_build PRIVATE ${SEADYN_WARNINGS})
  add_executable(seadyn_bench_static test/bench/static_bench.cc)
  target_link_libraries(seadyn_bench_static PRIVATE seadyn_core benchmark::benchmark)
  target_compile_options(seadyn_bench_static PRIVATE ${SEADYN_WARNINGS})
  add_executable(seadyn_bench_dynamics test/bench/dynamics_bench.cc)
  target_link_libraries(seadyn_bench_dynamics PRIVATE seadyn_core benchmark::benchmark)
  target_compile_options(seadyn_bench_dynamics PRIVATE ${SEADYN_WARNINGS})
  add_executable(seadyn_bench_mode test/bench/mode_bench.cc)
  target_link_libraries(seadyn_bench_mode PRIVATE seadyn_core benchmark::benchmark)
  target_compile_options(seadyn_bench_mode PRIVATE ${SEADYN_WARNINGS})
  add_executable(seadyn_bench_surface test/bench/surface_bench.cc)
  target_link_libraries(seadyn_bench_surface PRIVATE seadyn_core benchmark::benchmark)
  target_compile_options(seadyn_bench_surface PRIVATE ${SEADYN_WARNINGS})
  target_compile_definitions(seadyn_bench_surface PRIVATE
    SEADYN_SOURCE_DIR="${SEADYN_REAL_SOURCE_DIR}")
endif()

# ---------------------------------------------------------------------------------------------
# The node: seadyn_ros (conversion, validation and output-building functions, the
# ROS-free LiveModel driver, the node class), the seadyn_node executable and the nodelet.
if(NOT SEADYN_CORE_ONLY)
  set(SEADYN_ROS_SOURCES
    src/ros/frames.cc
    src/ros/input_gate.cc
    src/ros/attachment.cc
    src/ros/inputs.cc
    src/ros/msg_conversion.cc
    src/ros/outputs.cc
    src/ros/live_model.cc
    src/ros/params.cc
    src/ros/sim_clock.cc
    src/ros/live_inputs.cc
    src/ros/diagnostics.cc
    src/ros/state_publisher.cc
    src/ros/services.cc
    src/ros/live_session.cc
    src/ros/service_handlers.cc
    src/ros/node.cc
  )
  add_library(seadyn_ros ${SEADYN_ROS_SOURCES})
  target_include_directories(seadyn_ros PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_include_directories(seadyn_ros SYSTEM PUBLIC
    ${CATKIN_DEVEL_PREFIX}/include ${catkin_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(seadyn_ros PUBLIC seadyn_core ${catkin_LIBRARIES} ${urdfdom_LIBRARIES})
  target_compile_options(seadyn_ros PRIVATE ${SEADYN_WARNINGS})
  target_compile_definitions(seadyn_ros PRIVATE
    SEADYN_DEFAULT_DECK="${CMAKE_CURRENT_SOURCE_DIR}/config/decks/towed_body_dynamic.sdn")
  add_dependencies(seadyn_ros ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

  add_executable(seadyn_node src/ros/seadyn_node_main.cc)
  target_link_libraries(seadyn_node PRIVATE seadyn_ros)
  target_compile_options(seadyn_node PRIVATE ${SEADYN_WARNINGS})
  add_library(seadyn_nodelet src/ros/nodelet.cc)
  target_link_libraries(seadyn_nodelet PRIVATE seadyn_ros)
  target_compile_options(seadyn_nodelet PRIVATE ${SEADYN_WARNINGS})

  if(CATKIN_ENABLE_TESTING)
    # Unit tests of the ROS layer: no master needed.
    catkin_add_gtest(seadyn_ros_tests
      test/ros/frames_test.cc
      test/ros/input_gate_test.cc
      test/ros/attachment_test.cc
      test/ros/inputs_test.cc
      test/ros/outputs_test.cc
      test/ros/live_model_test.cc
      test/ros/msg_conversion_test.cc
      test/ros/sim_clock_test.cc
      test/ros/services_test.cc)
    target_link_libraries(seadyn_ros_tests seadyn_ros GTest::gtest_main)
    target_compile_definitions(seadyn_ros_tests PRIVATE ${SEADYN_TEST_DEFINES})
    target_compile_options(seadyn_ros_tests PRIVATE ${SEADYN_WARNINGS})
    # rostests: each launches the node (test/ros/*.test; every test has a time-limit).
    find_package(rostest REQUIRED)
    add_rostest(test/ros/node.test DEPENDENCIES seadyn_node seadyn)
    add_rostest(test/ros/rates.test DEPENDENCIES seadyn_node)
    add_rostest(test/ros/services.test DEPENDENCIES seadyn_node seadyn)
    add_rostest(test/ros/dynamics.test DEPENDENCIES seadyn_node)
    add_rostest(test/ros/latency.test DEPENDENCIES seadyn_node)
    add_rostest(test/ros/sim_time.test DEPENDENCIES seadyn_node)
    add_rostest(test/ros/failure.test DEPENDENCIES seadyn_node)
    add_rostest(test/ros/bare_rosrun.test DEPENDENCIES seadyn_node)
    add_rostest(test/ros/tow_frame.test DEPENDENCIES seadyn_node)
  endif()

  install(TARGETS seadyn_ros seadyn_node seadyn_nodelet
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endif()

if(NOT SEADYN_CORE_ONLY)
  install(TARGETS seadyn_core seadyn
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(DIRECTORY include/seadyn/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION}/seadyn)
  install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endif()
