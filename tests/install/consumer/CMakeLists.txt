# A project outside particula that uses an installed particula through its CMake package.
cmake_minimum_required(VERSION 3.25)
project(particula_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(particula 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE particula::exact particula::kernels particula::run)
