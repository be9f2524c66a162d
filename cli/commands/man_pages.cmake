# The man pages of the subcommands, bikeofc-COMMAND.1 (as git's git-COMMAND.1), made by
# help2man from `bikeofc COMMAND --help`; the list of commands is the binary's own
# (`bikeofc completion commands`), so that a new command gets its page. Run by the build:
#   cmake -DBIKEOFC=... -DHELP2MAN=... -DINCLUDE=subcommand.h2m -DVERSION=... -DOUT=dir -P man_pages.cmake
execute_process(COMMAND ${BIKEOFC} completion commands OUTPUT_VARIABLE listing RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "bikeofc completion commands failed: ${result}")
endif()
file(MAKE_DIRECTORY ${OUT})
# A description's own ';' would split the list: it reads as ',' in the page's NAME line.
string(REPLACE ";" "," listing "${listing}")
string(REPLACE "\n" ";" lines "${listing}")
foreach(line IN LISTS lines)
  if(line STREQUAL "")
    continue()
  endif()
  string(FIND "${line}" "\t" tab)
  string(SUBSTRING "${line}" 0 ${tab} name)
  math(EXPR start "${tab} + 1")
  string(SUBSTRING "${line}" ${start} -1 description)
  execute_process(
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --name "${description}"
            --help-option "${name} --help" --version-string "bikeofc ${name} ${VERSION}"
            --include ${INCLUDE} --output ${OUT}/bikeofc-${name}.1 ${BIKEOFC}
    RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "help2man failed on bikeofc ${name}: ${result}")
  endif()
  # help2man names the page after the program: BIKEOFC; the page is bikeofc-COMMAND's.
  string(TOUPPER "bikeofc-${name}" title)
  file(READ ${OUT}/bikeofc-${name}.1 page)
  string(REGEX REPLACE "\n\\.TH BIKEOFC " "\n.TH ${title} " page "${page}")
  file(WRITE ${OUT}/bikeofc-${name}.1 "${page}")
endforeach()
file(WRITE ${OUT}/stamp "")
