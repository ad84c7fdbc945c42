navfeat_module(NAME navfeat_sim_gen DEPS navfeat_sim_map)
