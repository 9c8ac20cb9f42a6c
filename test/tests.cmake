# Tier (a): gtest per core library, no master. Tier (b)/(c): rostest (test/rostest/*.test).
catkin_add_gtest(test_model test/test_model.cpp)
target_link_libraries(test_model hs_model gtest_main)
target_compile_definitions(test_model PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}"
  HS_GENERATOR="$<TARGET_FILE:generate_urdf>")
add_dependencies(test_model generate_urdf)

catkin_add_gtest(test_sim test/test_sim.cpp)
target_link_libraries(test_sim hs_sim gtest_main)
target_compile_definitions(test_sim PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")

catkin_add_gtest(test_features test/test_features.cpp)
target_link_libraries(test_features hs_features gtest_main)
target_compile_definitions(test_features PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")

catkin_add_gtest(test_reward test/test_reward.cpp)
target_link_libraries(test_reward hs_reward gtest_main)
target_compile_definitions(test_reward PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")

# rostest: sim_node in lock-step.
add_rostest_gtest(test_sim_node test/rostest/sim_node.test test/rostest/test_sim_node.cpp)
target_link_libraries(test_sim_node ${catkin_LIBRARIES})
target_include_directories(test_sim_node PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(test_sim_node ${PROJECT_NAME}_generate_messages_cpp sim_node)

# rostest: bag replay into feature_node vs offline features.
add_rostest_gtest(test_feature_replay test/rostest/feature_replay.test test/rostest/test_feature_replay.cpp)
target_link_libraries(test_feature_replay hs_ros ${catkin_LIBRARIES})
target_include_directories(test_feature_replay PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(test_feature_replay ${PROJECT_NAME}_generate_messages_cpp sim_node feature_node random_command_node)

catkin_add_gtest(test_render test/test_render.cpp)
target_link_libraries(test_render hs_render gtest_main)
target_compile_definitions(test_render PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")

catkin_add_gtest(test_state_check test/test_state_check.cpp)
target_link_libraries(test_state_check hs_ros gtest_main)
target_compile_definitions(test_state_check PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")

catkin_add_gtest(test_markers test/test_markers.cpp)
target_link_libraries(test_markers hs_ros_render gtest_main)
target_compile_definitions(test_markers PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")

# scripts/report on the committed test data (Python, run from a gtest).
catkin_add_gtest(test_report test/test_report.cpp)
target_link_libraries(test_report gtest_main)
target_compile_definitions(test_report PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")

catkin_add_gtest(test_common test/test_common.cpp)
target_link_libraries(test_common hs_common gtest_main)
target_compile_definitions(test_common PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")

catkin_add_gtest(test_control test/test_control.cpp)
target_link_libraries(test_control hs_control gtest_main)
target_compile_definitions(test_control PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")

# rostest: the composed loop with pose policies (switch, merge, watchdog).
add_rostest_gtest(test_compose test/rostest/compose.test test/rostest/test_compose.cpp)
target_link_libraries(test_compose ${catkin_LIBRARIES})
target_include_directories(test_compose PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(test_compose ${PROJECT_NAME}_generate_messages_cpp sim_node policy_node composer_node)
# The same test with the pose policies hosted by composer_node (its command vs the policy nodes' actions).
add_rostest(test/rostest/compose_hosted.test DEPENDENCIES test_compose)
# Hostile input on every topic the pipeline reads (a Python test node; nothing to build).
add_rostest(test/rostest/fuzz.test)

# rostest: record.launch on the composed pipeline; rosbag info and rostopic echo -b of the bag.
add_rostest_gtest(test_record test/rostest/record.test test/rostest/test_record.cpp)
target_link_libraries(test_record ${catkin_LIBRARIES} yaml-cpp)
target_include_directories(test_record PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(test_record ${PROJECT_NAME}_generate_messages_cpp sim_node feature_node policy_node composer_node)

# rostest: compose_groups.launch, two independent lock-step env groups.
add_rostest_gtest(test_compose_groups test/rostest/compose_groups.test test/rostest/test_compose_groups.cpp)
target_link_libraries(test_compose_groups ${catkin_LIBRARIES})
target_include_directories(test_compose_groups PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(test_compose_groups ${PROJECT_NAME}_generate_messages_cpp sim_node feature_node policy_node composer_node hs_nodelets)

if(TARGET hs_learning)
  catkin_add_gtest(test_learning test/test_learning.cpp)
  target_link_libraries(test_learning hs_learning gtest_main)
  catkin_add_gtest(test_ppo test/test_ppo.cpp)
  target_link_libraries(test_ppo hs_learning gtest_main)
  catkin_add_gtest(test_rollout test/test_rollout.cpp)
  target_link_libraries(test_rollout hs_learning gtest_main)
  target_compile_definitions(test_rollout PRIVATE HS_PACKAGE_ROOT="${PROJECT_SOURCE_DIR}")
endif()

# rostest: trainer_node smoke (two workers, two iterations, resume).
if(TARGET trainer_node)
  add_rostest_gtest(test_trainer test/rostest/trainer.test test/rostest/test_trainer.cpp)
  target_link_libraries(test_trainer ${catkin_LIBRARIES})
  target_include_directories(test_trainer PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_definitions(test_trainer PRIVATE HS_TRAINER_NODE="$<TARGET_FILE:trainer_node>")
  add_dependencies(test_trainer ${PROJECT_NAME}_generate_messages_cpp sim_node feature_node composer_node policy_node
    trainer_node)
endif()

# rostest: two training runs with the same seeds write the same progress.csv.
if(TARGET trainer_node)
  add_rostest_gtest(test_determinism test/rostest/determinism.test test/rostest/test_determinism.cpp)
  target_link_libraries(test_determinism ${catkin_LIBRARIES})
  target_include_directories(test_determinism PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_determinism ${PROJECT_NAME}_generate_messages_cpp sim_node feature_node composer_node trainer_node hs_nodelets)
endif()

# rostest: pipeline.launch trained:=true, the composed run with the trained policies of models/.
if(TARGET hs_learning)
  add_rostest_gtest(test_compose_trained test/rostest/compose_trained.test test/rostest/test_compose_trained.cpp)
  target_link_libraries(test_compose_trained ${catkin_LIBRARIES})
  target_include_directories(test_compose_trained PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_compose_trained ${PROJECT_NAME}_generate_messages_cpp sim_node feature_node policy_node composer_node)
  # The same run with the composed evaluation, recorded: its stage counts against the bag.
  add_rostest_gtest(test_compose_held test/rostest/compose_held.test test/rostest/test_compose_held.cpp)
  target_link_libraries(test_compose_held ${catkin_LIBRARIES})
  target_include_directories(test_compose_held PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_compose_held ${PROJECT_NAME}_generate_messages_cpp sim_node feature_node policy_node composer_node
    composed_eval_node)
endif()
