navfeat_module(
    NAME navfeat_sim_world DEPS navfeat_common_map opencv_core opencv_imgproc opencv_imgcodecs)
