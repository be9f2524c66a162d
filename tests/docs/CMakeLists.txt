# docs/MODEL.md is what the code's "MODEL.md section N [item M]" comments cite: every such
# citation in the tree must name a section or item that exists there.
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_model_citations.cmake)
add_test(NAME ModelCitations.ResolveInDocsModel
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DMODEL=${PROJECT_SOURCE_DIR}/docs/MODEL.md
                 -DEXCLUDE=${PROJECT_BINARY_DIR} -P ${check})

# The check itself: a tree with two dangling citations and valid ones must fail naming
# exactly the two. (The citations are spelled through ${doc} so that this file cites nothing.)
set(doc "MODEL.md")
set(fixture ${CMAKE_CURRENT_BINARY_DIR}/citation_fixture)
file(WRITE ${fixture}/cited.cpp
     "// ${doc} section 6 item 9: no such item\n"
     "// ${doc} sections 3-9: no sections 8 and 9\n"
     "// ${doc} section 6 item 2, ${doc} sections 1, 2 and 6; `${doc}` section 4\n"
     "// ${doc} sections 4 and 6 item 5; ${doc} section 6, item 1\n")
add_test(NAME ModelCitations.DanglingCitationsAreReported
         COMMAND ${CMAKE_COMMAND} -DROOT=${fixture} -DMODEL=${PROJECT_SOURCE_DIR}/docs/MODEL.md -P ${check})
set_tests_properties(
  ModelCitations.DanglingCitationsAreReported PROPERTIES
  PASS_REGULAR_EXPRESSION "cited.cpp:1: \"${doc} section 6 item 9\" \\(no 6.9 in.*cited.cpp:2: \"${doc} sections 3-9\" \\(no 8 in.*cited.cpp:2: \"${doc} sections 3-9\" \\(no 9 in"
  FAIL_REGULAR_EXPRESSION "cited.cpp:[34]:")
set_tests_properties(ModelCitations.ResolveInDocsModel ModelCitations.DanglingCitationsAreReported
                     PROPERTIES LABELS docs)

# docs/ARCHITECTURE.md's facts that the code decides (registry size, schema versions, kinds,
# models, targets and their links, tables, subcommands, defaults, ...), the names of the code
# and the tests it gives, and every path that README.md and docs/*.md name.
add_executable(architecture_facts_tests architecture_facts_test.cpp build_targets_test.cpp
                                        doc_names_test.cpp doc_paths_test.cpp doc_text.cpp)
target_link_libraries(architecture_facts_tests PRIVATE bikeofc::core bikeofc_spec bikeofc_storage
                                                       GTest::gtest_main)
target_compile_definitions(architecture_facts_tests PRIVATE
                           BIKEOFC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           BIKEOFC_BUILD_TARGETS_FILE="${CMAKE_CURRENT_BINARY_DIR}/build_targets.txt")
gtest_discover_tests(architecture_facts_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS docs TIMEOUT 60)

# The build's own list of targets, which ArchitectureFacts compares with ARCHITECTURE.md's
# target list: each configured directory's BUILDSYSTEM_TARGETS, so that targets named in a loop
# (bench's *_bench) or by a function (protocol's bikeofc_idl, python's pybind11 module) count,
# and each target's link libraries with aliases resolved (bikeofc::core is bikeofc_core). It is
# read when the top-level directory has been processed, since bench/ comes after tests/. Lines
# of name|type|source directory|link libraries|interface link libraries, lists ';'-separated,
# and @directory for each directory configured.
# Targets of what this configuration leaves out (fuzz/ outside -DBIKEOFC_FUZZ=ON, python/ in a
# sanitizer build) are the test's to read from their CMakeLists.txt.
function(bikeofc_resolved_links target property out)
  get_target_property(items ${target} ${property})
  set(resolved "")
  if(items)
    foreach(item IN LISTS items)
      # A static library's PRIVATE links reach its users as $<LINK_ONLY:...>: not PUBLIC.
      if(item MATCHES "^\\$<LINK_ONLY:")
        continue()
      endif()
      if(TARGET ${item})
        get_target_property(aliased ${item} ALIASED_TARGET)
        if(aliased)
          set(item ${aliased})
        endif()
      endif()
      list(APPEND resolved ${item})
    endforeach()
  endif()
  set(${out} "${resolved}" PARENT_SCOPE)
endfunction()
function(bikeofc_write_build_targets file)
  set(text "")
  set(directories ${PROJECT_SOURCE_DIR})
  while(directories)
    list(POP_FRONT directories directory)
    get_property(subdirectories DIRECTORY ${directory} PROPERTY SUBDIRECTORIES)
    list(APPEND directories ${subdirectories})
    get_property(targets DIRECTORY ${directory} PROPERTY BUILDSYSTEM_TARGETS)
    file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${directory})
    string(APPEND text "@${relative}\n")
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      set(links "")
      if(NOT type STREQUAL "UTILITY" AND NOT type STREQUAL "INTERFACE_LIBRARY")
        bikeofc_resolved_links(${target} LINK_LIBRARIES links)
      endif()
      set(interface_links "")
      if(NOT type STREQUAL "UTILITY")
        bikeofc_resolved_links(${target} INTERFACE_LINK_LIBRARIES interface_links)
      endif()
      string(APPEND text "${target}|${type}|${relative}|${links}|${interface_links}\n")
    endforeach()
  endwhile()
  file(WRITE ${file} "${text}")
endfunction()
# (A deferred call's arguments are evaluated when it runs, in the top-level directory: EVAL
# binds the file name now.)
cmake_language(EVAL CODE "cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]] CALL
                          bikeofc_write_build_targets [[${CMAKE_CURRENT_BINARY_DIR}/build_targets.txt]])")
