# Installs the build into a fresh PREFIX and checks that the command line's man page and
# shell completions are where man, bash-completion and zsh look for them.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE result OUTPUT_QUIET)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif()
foreach(installed bin/bikeofc share/man/man1/bikeofc.1 share/bash-completion/completions/bikeofc
                  share/zsh/site-functions/_bikeofc)
  if(NOT EXISTS ${PREFIX}/${installed})
    message(FATAL_ERROR "cmake --install did not install ${installed}")
  endif()
endforeach()
file(READ ${PREFIX}/share/bash-completion/completions/bikeofc bash)
if(NOT bash MATCHES "complete -o filenames -F _bikeofc bikeofc")
  message(FATAL_ERROR "the installed bash completion does not register _bikeofc")
endif()
file(REMOVE_RECURSE ${PREFIX})
