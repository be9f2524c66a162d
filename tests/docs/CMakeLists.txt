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

# docs/ARCHITECTURE.md's facts that the code decides (registry size, schema versions, kinds).
add_executable(architecture_facts_tests architecture_facts_test.cpp)
target_link_libraries(architecture_facts_tests PRIVATE bikeofc::core bikeofc_spec bikeofc_storage
                                                       GTest::gtest_main)
target_compile_definitions(architecture_facts_tests PRIVATE
                           BIKEOFC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(architecture_facts_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS docs TIMEOUT 60)
