navfeat_module(NAME navfeat_infer DEPS navfeat_nn navfeat_train navfeat_sim_run)
add_subdirectory(eval)

# The user's entry point: one executable, each module registers its own subcommands.
add_executable(navfeat navfeat_main.cc)
target_link_libraries(navfeat PRIVATE navfeat_infer navfeat_infer_eval)
