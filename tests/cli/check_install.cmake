# Installs the build into a fresh PREFIX and checks that the command line's man page and
# shell completions are where man, bash-completion and zsh look for them.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE result OUTPUT_QUIET)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif()
foreach(installed bin/bikeofc share/man/man1/bikeofc.1 share/bash-completion/completions/bikeofc
                  share/zsh/site-functions/_bikeofc share/doc/bikeofc/LICENSE
                  share/doc/bikeofc/copyright share/doc/bikeofc/CITATION.cff
                  share/doc/bikeofc/CHANGELOG.md share/doc/bikeofc/deploy/README.md)
  if(NOT EXISTS ${PREFIX}/${installed})
    message(FATAL_ERROR "cmake --install did not install ${installed}")
  endif()
endforeach()
# Every document the help texts cite ("docs/X.md") is installed under share/doc/bikeofc.
execute_process(COMMAND ${PREFIX}/bin/bikeofc --help-all OUTPUT_VARIABLE help RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "bikeofc --help-all failed: ${result}")
endif()
string(REGEX MATCHALL "docs/[A-Z][A-Z-]*\\.md" cited "${help}")
list(REMOVE_DUPLICATES cited)
if(NOT cited)
  message(FATAL_ERROR "the help texts cite no docs/*.md: the check would check nothing")
endif()
foreach(document ${cited})
  if(NOT EXISTS ${PREFIX}/share/doc/bikeofc/${document})
    message(FATAL_ERROR "the help cites ${document}, not installed under share/doc/bikeofc")
  endif()
endforeach()
file(READ ${PREFIX}/share/bash-completion/completions/bikeofc bash)
if(NOT bash MATCHES "complete -o filenames -F _bikeofc bikeofc")
  message(FATAL_ERROR "the installed bash completion does not register _bikeofc")
endif()
file(REMOVE_RECURSE ${PREFIX})
