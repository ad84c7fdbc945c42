navfeat_module(NAME navfeat_train DEPS navfeat_dataset)
