# slam/: the graph SLAM (the 'GMap') and, in slam/log, the CARMEN logs it reads.
add_subdirectory(log)
navfeat_module(NAME navfeat_slam DEPS navfeat_slam_log navfeat_common_map navfeat_cholmod nlohmann_json::nlohmann_json)
