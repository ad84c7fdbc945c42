# train/: the training loop (datasets to batches, epochs, validation, checkpoints, curves)
# and the `navfeat train` command, over the engine in nn/.
navfeat_module(NAME navfeat_train DEPS navfeat_nn navfeat_dataset OpenMP::OpenMP_CXX)
