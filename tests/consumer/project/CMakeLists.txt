# An outside OSG application that uses camctl through its installed CMake package.
cmake_minimum_required(VERSION 3.22)
project(camctl_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(camctl REQUIRED)
add_executable(camctl-consumer main.cpp)
target_link_libraries(camctl-consumer PRIVATE camctl::osgCamCtl camctl::camctl_levels)
