navfeat_module(NAME navfeat_sim_robot DEPS navfeat_sim_world box2d::box2d)
