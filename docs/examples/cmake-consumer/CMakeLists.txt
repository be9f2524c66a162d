# A project of your own that links the bikeofc core (docs/INSTALL.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<bikeofc's install prefix>   (not needed for /usr)
#   cmake --build build && build/one-trial
cmake_minimum_required(VERSION 3.22)
project(bikeofc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(bikeofc 0.2 REQUIRED)
add_executable(one-trial one_trial.cpp)
target_link_libraries(one-trial PRIVATE bikeofc::core)
