cmake_minimum_required(VERSION 3.16)
project(humanoid_skills CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra)
# catkin's build scripts need Debian's python3 (with catkin_pkg, genmsg, ...), not a python3 that
# may come first on PATH.
if(EXISTS /usr/bin/python3)
  if(NOT PYTHON_EXECUTABLE)
    set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used by catkin")
  endif()
  if(NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used by ament (pluginlib)")
  endif()
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp roslib rosbag std_msgs sensor_msgs geometry_msgs visualization_msgs tf2 tf2_ros tf2_msgs nodelet message_generation)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

# The Python helpers (src/humanoid_skills, setup.py) beside the generated message modules.
catkin_python_setup()

add_message_files(FILES BatchState.msg BatchCommand.msg SimDescription.msg BatchFeatures.msg FeatureDescription.msg
  BatchAction.msg OwnershipSwitch.msg OwnerMap.msg ObservationLayout.msg TrainingStats.msg BatchJointState.msg)
add_service_files(FILES GetStartStates.srv ResetEnvs.srv SetAssist.srv SetStartStates.srv SetStrength.srv SetCalm.srv SwitchOwnership.srv)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES hs_model hs_common hs_sim hs_features hs_reward hs_control
  CATKIN_DEPENDS roscpp std_msgs sensor_msgs geometry_msgs tf2_ros nodelet message_runtime)

## Build ##
# Core libraries are ROS-free (docs/method.md §9, rule 1): they link only what they need.
add_library(hs_model
  src/model/shapes.cpp src/model/robot_spec.cpp src/model/object_spec.cpp
  src/model/urdf_writer.cpp src/model/robot_model.cpp)
target_include_directories(hs_model PUBLIC include)
target_link_libraries(hs_model PUBLIC Eigen3::Eigen yaml-cpp urdfdom::urdfdom_model tinyxml2::tinyxml2)

# common: the thread pool of the env batch and the feature batch, scenario files (base: chains).
add_library(hs_common src/common/thread_pool.cpp src/common/malloc_tuning.cpp src/common/scenario_file.cpp)
target_include_directories(hs_common PUBLIC include)
target_link_libraries(hs_common PUBLIC Threads::Threads yaml-cpp Eigen3::Eigen)

add_library(hs_sim
  src/sim/ode_env.cpp src/sim/env_batch.cpp src/sim/sim_config.cpp
  src/sim/ode_random.cpp src/sim/contact_model.cpp)
target_link_libraries(hs_sim PUBLIC hs_model hs_common PkgConfig::ODE Threads::Threads)

add_library(hs_features
  src/features/polynomial.cpp src/features/cubic_harmonics.cpp src/features/reference_harmonics.cpp
  src/features/sdf.cpp src/features/surface_sampling.cpp src/features/interaction.cpp)
target_link_libraries(hs_features PUBLIC hs_model)
# The per-step kernels (monomials, nearest-segment distances) need loop vectorization (-O3).
target_compile_options(hs_features PRIVATE -O3)

add_library(hs_reward src/reward/milestones.cpp src/reward/reward_graph.cpp src/reward/batch_scorer.cpp
  src/reward/composed_episodes.cpp)
target_link_libraries(hs_reward PUBLIC hs_features hs_common)

add_library(hs_control src/control/observation_layout.cpp src/control/decoupling.cpp
  src/control/ownership.cpp src/control/composer.cpp src/control/pose_policy.cpp src/control/observation_builder.cpp)
target_link_libraries(hs_control PUBLIC hs_model)

# libtorch (CPU) for the policies and PPO; only the learning library and its users see torch headers.
find_package(Torch QUIET)
if(Torch_FOUND)
  add_library(hs_learning src/learning/policy_network.cpp src/learning/checkpoint.cpp
    src/learning/checkpoint_policy.cpp src/learning/atomic_file.cpp src/learning/ppo.cpp
    src/learning/training_state.cpp src/learning/episode_stats.cpp src/learning/rollout.cpp
    src/learning/evaluation.cpp src/learning/trainer_config.cpp)
  target_link_libraries(hs_learning PUBLIC hs_control hs_sim ${TORCH_LIBRARIES} yaml-cpp)
  add_executable(make_random_checkpoint src/tools/make_random_checkpoint.cpp)
  target_link_libraries(make_random_checkpoint hs_learning)
  add_executable(mlp_inference bench/mlp_inference.cpp)
  target_link_libraries(mlp_inference hs_learning)
  set_target_properties(mlp_inference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  add_executable(ppo_update bench/ppo_update.cpp)
  target_link_libraries(ppo_update hs_learning hs_common)
  set_target_properties(ppo_update PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()

# render (OpenCV, ROS-free): env drawings and videos.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
add_library(hs_render src/render/renderer.cpp)
target_include_directories(hs_render PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hs_render PUBLIC hs_model ${OpenCV_LIBS})

add_executable(generate_urdf src/tools/generate_urdf.cpp)
target_link_libraries(generate_urdf hs_model)

# ROS layer: message conversions, params, the node cores shared by nodes and nodelets.
add_library(hs_ros src/ros/param_loading.cpp src/ros/sim_runner.cpp src/ros/feature_runner.cpp
  src/ros/composer_runner.cpp src/ros/observation_msgs.cpp src/ros/state_check.cpp src/ros/sim_robot.cpp)
target_include_directories(hs_ros PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(hs_ros PUBLIC hs_sim hs_reward hs_control ${catkin_LIBRARIES})
add_dependencies(hs_ros ${PROJECT_NAME}_generate_messages_cpp)

add_executable(sim_node src/nodes/sim_node.cpp)
target_link_libraries(sim_node hs_ros)

add_executable(feature_node src/nodes/feature_node.cpp)
target_link_libraries(feature_node hs_ros)

# The policy runner is the only ROS piece that sees torch (checkpoint mode).
add_library(hs_ros_policy src/ros/policy_runner.cpp)
target_link_libraries(hs_ros_policy PUBLIC hs_ros)
if(TARGET hs_learning)
  target_link_libraries(hs_ros_policy PUBLIC hs_learning)
  target_compile_definitions(hs_ros_policy PRIVATE HS_HAVE_TORCH)
endif()

# trainer_node: PPO over topics (torch in its runner only).
if(TARGET hs_learning)
  add_library(hs_ros_trainer src/ros/trainer_runner.cpp src/ros/topic_vec_env.cpp)
  target_link_libraries(hs_ros_trainer PUBLIC hs_ros hs_learning)
  add_executable(trainer_node src/nodes/trainer_node.cpp)
  target_link_libraries(trainer_node hs_ros_trainer)
endif()

add_executable(policy_node src/nodes/policy_node.cpp)
target_link_libraries(policy_node hs_ros_policy)

add_executable(composer_node src/nodes/composer_node.cpp)
target_link_libraries(composer_node hs_ros)

add_executable(composed_eval_node src/nodes/composed_eval_node.cpp src/ros/composed_eval_runner.cpp)
target_link_libraries(composed_eval_node hs_ros)

add_library(hs_ros_render src/ros/render_runner.cpp src/ros/markers.cpp)
target_link_libraries(hs_ros_render PUBLIC hs_ros hs_render)
add_executable(render_node src/nodes/render_node.cpp)
target_link_libraries(render_node hs_ros_render)

add_executable(random_command_node src/nodes/random_command_node.cpp)
target_link_libraries(random_command_node ${catkin_LIBRARIES})
target_include_directories(random_command_node PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(random_command_node ${PROJECT_NAME}_generate_messages_cpp)

# src/nodes/node_main.h is private to the nodes.
include_directories(src)
add_library(hs_nodelets src/nodes/nodelets.cpp)
target_link_libraries(hs_nodelets hs_ros hs_ros_policy hs_ros_render)
if(TARGET hs_ros_trainer)
  target_sources(hs_nodelets PRIVATE src/nodes/trainer_nodelet.cpp)
  target_link_libraries(hs_nodelets hs_ros_trainer)
endif()

## Benchmarks (not tests) ##
# MuJoCo only as a side-by-side baseline (its CMake target lists a missing include path on
# Debian 12, so the plain library is used).
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_LIBRARY)
  add_executable(sim_throughput bench/sim_throughput.cpp)
  target_link_libraries(sim_throughput hs_sim ${MUJOCO_LIBRARY})
  target_compile_definitions(sim_throughput PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")
  set_target_properties(sim_throughput PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  add_executable(contact_fidelity bench/contact_fidelity.cpp)
  target_link_libraries(contact_fidelity hs_sim ${MUJOCO_LIBRARY})
  target_compile_definitions(contact_fidelity PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")
  set_target_properties(contact_fidelity PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()

add_executable(reach_targets bench/reach_targets.cpp)
target_link_libraries(reach_targets hs_sim)
target_compile_definitions(reach_targets PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")
set_target_properties(reach_targets PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

add_executable(features_cost bench/features_cost.cpp)
target_link_libraries(features_cost hs_sim hs_reward)
target_compile_definitions(features_cost PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")
set_target_properties(features_cost PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

## Testing ##
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  include(test/tests.cmake)
endif()

## Install ##
# Everything a run from the install space needs: the libraries (also the torch one, which the
# policy node and the nodelets load), every node and tool, the public headers, launch files,
# config, URDFs, models, results and the scripts (the share directory is the package root then).
set(HS_LIBS hs_model hs_common hs_sim hs_features hs_reward hs_control hs_render hs_ros hs_ros_policy hs_ros_render hs_nodelets)
set(HS_NODES sim_node feature_node policy_node composer_node composed_eval_node render_node random_command_node generate_urdf)
if(TARGET hs_learning)
  list(APPEND HS_LIBS hs_learning hs_ros_trainer)
  list(APPEND HS_NODES trainer_node make_random_checkpoint)
endif()
install(TARGETS ${HS_LIBS}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS ${HS_NODES} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/humanoid_skills/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config urdf models results DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY scripts DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION} USE_SOURCE_PERMISSIONS)
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The install-space smoke rostest (scripts/test_catkin_workspace.sh runs it from there).
install(FILES test/rostest/install_smoke.test DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/test)
