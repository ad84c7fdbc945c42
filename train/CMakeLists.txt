navfeat_module(NAME navfeat_train DEPS navfeat_dataset OpenMP::OpenMP_CXX)
