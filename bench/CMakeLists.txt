file(GLOB BIKEOFC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${BIKEOFC_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE bikeofc::core bikeofc_storage benchmark::benchmark)
endforeach()
add_subdirectory(fleet)
# `bikeofc trial`'s own path (cli/report/point_trials.hpp) against the worker's.
target_link_libraries(trial_command_bench PRIVATE bikeofc_cli_results)
