navfeat_module(NAME navfeat_slam_log DEPS navfeat_common)
