navfeat_module(NAME navfeat_dataset DEPS navfeat_sim nlohmann_json::nlohmann_json)
