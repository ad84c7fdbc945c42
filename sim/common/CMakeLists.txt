navfeat_module(NAME navfeat_sim_common DEPS Eigen3::Eigen CLI11::CLI11 OpenMP::OpenMP_CXX)
