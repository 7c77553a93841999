# A project that uses the installed package as a user would.
cmake_minimum_required(VERSION 3.16)
project(downstream CXX)
find_package(Mesh_denoising REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE Mesh_denoising::Mesh_denoising)
