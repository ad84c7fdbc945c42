# sim/: the building generator, the world and its LiDAR, the robot, the planner and simulated
# runs. One library per folder; the map and labels model is common/map, SLAM and logs slam/.
add_subdirectory(gen)
add_subdirectory(world)
add_subdirectory(robot)
add_subdirectory(plan)
add_subdirectory(run)

add_library(navfeat_sim INTERFACE)
target_link_libraries(navfeat_sim INTERFACE
  navfeat_common navfeat_common_map navfeat_sim_gen navfeat_sim_world navfeat_sim_robot
  navfeat_sim_plan navfeat_sim_run)
