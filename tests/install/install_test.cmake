# Installs the build folder into a staging folder (DESTDIR=STAGE, prefix PREFIX) and checks what a
# user gets: the program runs Sample Problem 1 from the installed path and writes the same listing
# as the program in the build folder; the manual page describes every option of --help; the
# documentation is there.
# Variables: BUILD_DIR SOURCE_DIR STAGE PREFIX BINDIR MANDIR DOCDIR BUILT (the built dynalist).
cmake_minimum_required(VERSION 3.20)

function(fail what)
  message(FATAL_ERROR "install test: ${what}")
endfunction()

file(REMOVE_RECURSE "${STAGE}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env DESTDIR=${STAGE} ${CMAKE_COMMAND} --install "${BUILD_DIR}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE install_log ERROR_VARIABLE install_log)
if(NOT rc EQUAL 0)
  fail("cmake --install failed (${rc}):\n${install_log}")
endif()

set(root "${STAGE}${PREFIX}")
set(program "${root}/${BINDIR}/dynalist")
set(page "${root}/${MANDIR}/man1/dynalist.1")
foreach(f "${program}" "${page}" "${root}/${DOCDIR}/README.md" "${root}/${DOCDIR}/LICENSE"
          "${root}/${DOCDIR}/docs/errors.md" "${root}/${DOCDIR}/decks/sample1.dat")
  if(NOT EXISTS "${f}")
    fail("${f} was not installed")
  endif()
endforeach()

# The installed program, run from outside the build folder, on a sample deck.
set(work "${STAGE}/run")
foreach(which installed built)
  file(MAKE_DIRECTORY "${work}/${which}/tapes")
  if(which STREQUAL "installed")
    set(exe "${program}")
  else()
    set(exe "${BUILT}")
  endif()
  execute_process(COMMAND "${exe}" --no-plots --tapes tapes -o sample1.lst "${SOURCE_DIR}/decks/sample1.dat"
    WORKING_DIRECTORY "${work}/${which}" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    fail("${which} dynalist on decks/sample1.dat: exit ${rc}\n${err}")
  endif()
endforeach()
file(READ "${work}/installed/sample1.lst" installed_listing)
file(READ "${work}/built/sample1.lst" built_listing)
if(NOT installed_listing STREQUAL built_listing)
  fail("the installed program's listing of decks/sample1.dat differs from the build folder's")
endif()
string(LENGTH "${installed_listing}" n)
if(n LESS 10000)
  fail("the listing of decks/sample1.dat is only ${n} characters")
endif()

# Every option --help lists is on the manual page (roff writes '-' as '\-').
execute_process(COMMAND "${program}" --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  fail("installed dynalist --help: exit ${rc}")
endif()
file(READ "${page}" man)
string(REGEX MATCHALL "\n  (-[-a-z]+)" options "${help}")
list(LENGTH options count)
if(count LESS 10)
  fail("found only ${count} options in --help")
endif()
foreach(o ${options})
  string(STRIP "${o}" o)
  string(REPLACE "-" "\\-" roff "${o}")
  string(FIND "${man}" ".B ${roff}" at)
  if(at EQUAL -1)
    fail("option ${o} of --help is not on the manual page")
  endif()
endforeach()
message(STATUS "install test: ${count} options on the page; the installed program ran decks/sample1.dat")
