# cmake -DPROJECT_SOURCE_DIR=... -DWORK_DIR=... -P: the core source hash of a copy of core/
# is stable when nothing changes, and changes when one byte of one source or header does
# (in src/, in its folder src/lanes/, in include/), or when a file is added.
set(copy "${WORK_DIR}/core")
file(REMOVE_RECURSE "${WORK_DIR}")
file(COPY "${PROJECT_SOURCE_DIR}/core" DESTINATION "${WORK_DIR}")

function(hash_of result)
  set(output "${WORK_DIR}/hash.cpp")
  file(REMOVE "${output}")
  execute_process(COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${copy} -DOUTPUT=${output}
                          -P "${PROJECT_SOURCE_DIR}/cmake/CoreSourceHash.cmake"
                  RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "CoreSourceHash.cmake failed: ${status}")
  endif()
  file(STRINGS "${output}" line REGEX "return")
  string(REGEX MATCH "[0-9a-f]+\"" hash "${line}")
  set(${result} "${hash}" PARENT_SCOPE)
endfunction()

hash_of(original)
hash_of(again)
if(NOT original STREQUAL again)
  message(FATAL_ERROR "the hash of unchanged sources changed: ${original} then ${again}")
endif()

file(GLOB sources "${copy}/src/*.cpp")
list(GET sources 0 source)
file(APPEND "${source}" " ")
hash_of(after_source_edit)
if(after_source_edit STREQUAL original)
  message(FATAL_ERROR "one more byte in ${source} left the hash at ${original}")
endif()

# A header of a folder in src/: the lane kernel's, src/lanes/.
file(GLOB lane_headers "${copy}/src/lanes/*.hpp")
list(GET lane_headers 0 lane_header)
file(APPEND "${lane_header}" "\n")
hash_of(after_lane_edit)
if(after_lane_edit STREQUAL after_source_edit)
  message(FATAL_ERROR "an edit of ${lane_header} left the hash unchanged")
endif()

file(GLOB_RECURSE headers "${copy}/include/*.hpp")
list(GET headers 0 header)
file(APPEND "${header}" "\n")
hash_of(after_header_edit)
if(after_header_edit STREQUAL after_lane_edit)
  message(FATAL_ERROR "an edit of ${header} left the hash unchanged")
endif()

file(WRITE "${copy}/src/new_file.cpp" "")
hash_of(after_new_file)
if(after_new_file STREQUAL after_header_edit)
  message(FATAL_ERROR "a new file in src/ left the hash unchanged")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
message(STATUS "core source hash follows every edit (${original} -> ${after_new_file})")
