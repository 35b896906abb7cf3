# SPDX-License-Identifier: GPL-3.0-or-later
# The man page fiv(1) (cmake -P, from CMakeLists.txt): help2man on the program's --help-all, with the
# sections of doc/fiv.h2m (EXAMPLES, FILES, ENVIRONMENT, SEE ALSO), then two touches help2man cannot make:
# - the help's last heading, "Exit status:", becomes the section EXIT STATUS (help2man makes every
#   "Heading:" a subsection of OPTIONS; --help-all prints it last so that nothing else falls under it);
# - a long word of comma-separated names (a CSV header) gets a break point \: after each comma and is
#   set without adjustment or hyphenation (.na, then .ad to resume; \%), since a line of it alone has no space to stretch:
#   troff would warn "cannot adjust line".
# In: HELP2MAN, FIV (the program), INCLUDE (doc/fiv.h2m), NAME (the one-line description), VERSION, OUT.
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
          ${HELP2MAN} --no-info --help-option=--help-all "--version-string=fiv ${VERSION}" --include=${INCLUDE}
          --name=${NAME} --output=${OUT}.tmp ${FIV}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed (${rc}) on ${FIV}")
endif()
file(READ ${OUT}.tmp page)
set(heading ".SS \"Exit status:\"\n")
string(FIND "${page}" "${heading}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "fiv --help-all has no 'Exit status:' heading for the man page's EXIT STATUS")
endif()
string(REPLACE "${heading}" ".SH \"EXIT STATUS\"\n" page "${page}")
# words of 40 characters or more with commas: a break point after each comma (the longest first, so that
# a shorter list inside a longer one does not leave the longer one unmatched)
string(REGEX MATCHALL "[A-Za-z0-9_.]+(,[A-Za-z0-9_.]+)+" lists "${page}")
set(long "")
foreach(word ${lists})
  string(LENGTH "${word}" len)
  if(len GREATER_EQUAL 40)
    math(EXPR key "100000 - ${len}")
    list(APPEND long "${key}:${word}")
  endif()
endforeach()
list(REMOVE_DUPLICATES long)
list(SORT long)
foreach(entry ${long})
  string(REGEX REPLACE "^[0-9]+:" "" word "${entry}")
  string(REPLACE "," ",\\:\\%" broken "${word}")
  string(REPLACE "${word}" "\n.na\n\\%${broken}\n.ad\n" page "${page}")
endforeach()
# a word that had a line of its own: no blank line (a paragraph break in troff) around it
string(REPLACE "\n\n.na\n" "\n.na\n" page "${page}")
string(REPLACE "\n.ad\n\n" "\n.ad\n" page "${page}")
file(WRITE ${OUT} "${page}")
file(REMOVE ${OUT}.tmp)
