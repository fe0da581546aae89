# An outside project that uses an installed impnav.
cmake_minimum_required(VERSION 3.25)
project(impnav_consumer LANGUAGES CXX)
find_package(impnav REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE impnav::impnav)
