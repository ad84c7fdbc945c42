# nn/: the neural-network engine: tensors, the autograd tape and its ops, the convolution
# kernels, the network, its loss and optimizer, weights files and the inference engine.
# It uses common/ only; the trainer (train/) and the runtime (infer/) use it.
navfeat_module(NAME navfeat_nn DEPS navfeat_common OpenMP::OpenMP_CXX)
