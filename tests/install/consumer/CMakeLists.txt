# A tiny project outside weft that finds the installed weft and links weft::engine.
cmake_minimum_required(VERSION 3.25)
project(weft_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(weft REQUIRED)
add_executable(weft_consumer main.cpp)
target_link_libraries(weft_consumer PRIVATE weft::engine)
