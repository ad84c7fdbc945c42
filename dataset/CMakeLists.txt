navfeat_module(NAME navfeat_dataset DEPS navfeat_sim navfeat_slam nlohmann_json::nlohmann_json)
