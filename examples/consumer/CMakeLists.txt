# A downstream project: uses the installed mobmanip through find_package only.
cmake_minimum_required(VERSION 3.16)
project(mobmanip_consumer LANGUAGES CXX)
find_package(mobmanip 0.1 REQUIRED)
add_executable(mobmanip_consumer main.cpp)
target_link_libraries(mobmanip_consumer PRIVATE mobmanip::mobmanip)
