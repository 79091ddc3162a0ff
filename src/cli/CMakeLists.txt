add_executable(plga-bench main.cpp args.cpp render_command.cpp demos_command.cpp catalog_command.cpp)
target_link_libraries(plga-bench PRIVATE plga::perception plga::envs plga_options)
