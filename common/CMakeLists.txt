# common/: errors, atomic files, random numbers, CRC-32 and CLI helpers; common/map: the map
# and labels model with its I/O. Every layer uses them; they use nothing of navfeat.
navfeat_module(NAME navfeat_common DEPS Eigen3::Eigen CLI11::CLI11 OpenMP::OpenMP_CXX)
add_subdirectory(map)
