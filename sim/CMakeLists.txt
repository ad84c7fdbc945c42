# sim/: maps, labels, the building generator, the simulator and SLAM. One library per folder.
add_subdirectory(common)
add_subdirectory(map)
add_subdirectory(gen)
add_subdirectory(world)
add_subdirectory(robot)
add_subdirectory(plan)
add_subdirectory(log)
add_subdirectory(slam)
add_subdirectory(run)

add_library(navfeat_sim INTERFACE)
target_link_libraries(navfeat_sim INTERFACE
  navfeat_sim_common navfeat_sim_map navfeat_sim_gen navfeat_sim_world navfeat_sim_robot
  navfeat_sim_plan navfeat_sim_log navfeat_sim_slam navfeat_sim_run)
