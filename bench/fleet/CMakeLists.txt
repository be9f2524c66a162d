# The fleet bench (issue 31): simulated worker slots load one real coordinator
# (fleet_bench.cpp says how). A program, not a Google Benchmark: it starts processes.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(fleet_bench fleet_bench.cpp simulated_worker.cpp process_usage.cpp)
target_link_libraries(fleet_bench PRIVATE bikeofc_worker bikeofc_protocol bikeofc_storage CLI11::CLI11
                      nlohmann_json::nlohmann_json)
add_dependencies(fleet_bench bikeofc-coordinator)
target_compile_definitions(fleet_bench PRIVATE
  BIKEOFC_BENCH_COORDINATOR="$<TARGET_FILE:bikeofc-coordinator>")
# Beside the other benchmarks: build/bench/fleet_bench.
set_target_properties(fleet_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
