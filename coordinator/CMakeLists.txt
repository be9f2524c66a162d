# bikeofc-coordinator: the service that owns the result database and hands out jobs
# (coordinator_service.hpp). The logic is a library so that it can also run in-process.
find_package(CLI11 REQUIRED)
add_library(bikeofc_coordinator STATIC src/coordinator_service.cpp src/experiment_intake.cpp src/job_plan.cpp
            src/job_scheduler.cpp src/result_buffer.cpp src/result_checks.cpp
            src/adaptive_rounds.cpp
            src/worker_roster.cpp src/round_planner.cpp src/worker_registry.cpp
            src/request_handler.cpp src/running_experiments.cpp)
target_include_directories(bikeofc_coordinator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bikeofc_coordinator PUBLIC bikeofc_protocol bikeofc_spec bikeofc_storage bikeofc::core)
# Each kind's job source or rounds (kinds/<kind>/coordinator/, docs/KINDS.md).
bikeofc_kind_layer(bikeofc_coordinator coordinator PRIVATE)

add_executable(bikeofc-coordinator src/coordinator_main.cpp)
target_link_libraries(bikeofc-coordinator PRIVATE bikeofc_coordinator CLI11::CLI11)
install(TARGETS bikeofc-coordinator RUNTIME DESTINATION bin)
