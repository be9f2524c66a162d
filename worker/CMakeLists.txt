# bikeofc-worker: runs the trial jobs the coordinator assigns to it (worker_service.hpp).
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
add_library(bikeofc_worker STATIC src/worker_service.cpp src/prepared_point_cache.cpp)
target_include_directories(bikeofc_worker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bikeofc_worker PUBLIC bikeofc_protocol bikeofc_spec bikeofc::core Threads::Threads)

add_executable(bikeofc-worker src/worker_main.cpp)
target_link_libraries(bikeofc-worker PRIVATE bikeofc_worker CLI11::CLI11)
install(TARGETS bikeofc-worker RUNTIME DESTINATION bin)
