# A project of someone else's that builds on the installed suite: find_package(plga-bench), link a module.
cmake_minimum_required(VERSION 3.25)
project(plga_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(plga-bench 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE plga::envs)
