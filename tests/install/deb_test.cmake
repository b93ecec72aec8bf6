# Builds the Debian package of the build folder with CPack and checks what a user gets: the
# control fields (the libraries as Depends, the fonts as Recommends), the files (the program, its
# manual page, the docs and decks), a stripped program, and that the program unpacked from the
# package runs Sample Problem 1.
# Variables: BUILD_DIR, OUT (a scratch folder, removed again).
cmake_minimum_required(VERSION 3.20)

function(fail what)
  message(FATAL_ERROR "deb test: ${what}")
endfunction()

file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND cpack -G DEB --config "${BUILD_DIR}/CPackConfig.cmake" -B "${OUT}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  fail("cpack -G DEB failed (${rc}):\n${log}")
endif()
file(GLOB debs "${OUT}/dynalist_*.deb")
list(LENGTH debs count)
if(NOT count EQUAL 1)
  fail("expected one dynalist_*.deb in ${OUT}, found ${count}")
endif()

foreach(field Package Depends Recommends Section)
  execute_process(COMMAND dpkg-deb -f "${debs}" ${field} OUTPUT_VARIABLE value OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(${field} "${value}")
endforeach()
if(NOT Package STREQUAL "dynalist")
  fail("Package is '${Package}'")
endif()
foreach(lib libcairo2 libopenblas libarpack2 libklu)
  string(FIND "${Depends}" "${lib}" at)
  if(at EQUAL -1)
    fail("Depends does not name ${lib}: '${Depends}'")
  endif()
endforeach()
if(NOT Recommends STREQUAL "fonts-dejavu-core")
  fail("Recommends is '${Recommends}'")
endif()

set(root "${OUT}/root")
execute_process(COMMAND dpkg-deb -x "${debs}" "${root}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  fail("dpkg-deb -x failed (${rc})")
endif()
set(program "${root}/usr/bin/dynalist")
foreach(f "${program}" "${root}/usr/share/man/man1/dynalist.1" "${root}/usr/share/doc/dynalist/README.md"
          "${root}/usr/share/doc/dynalist/docs/errors.md" "${root}/usr/share/doc/dynalist/decks/sample1.dat")
  if(NOT EXISTS "${f}")
    fail("${f} is not in the package")
  endif()
endforeach()
# Stripped: no debug sections, whatever the build type.
execute_process(COMMAND readelf -S "${program}" OUTPUT_VARIABLE sections)
string(FIND "${sections}" ".debug_info" at)
if(NOT at EQUAL -1)
  fail("the packaged program still holds debug information")
endif()

file(MAKE_DIRECTORY "${OUT}/run/tapes")
execute_process(COMMAND "${program}" --no-plots --tapes tapes -o sample1.lst
                        "${root}/usr/share/doc/dynalist/decks/sample1.dat"
  WORKING_DIRECTORY "${OUT}/run" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("the packaged dynalist on decks/sample1.dat: exit ${rc}\n${err}")
endif()
file(READ "${OUT}/run/sample1.lst" listing)
string(FIND "${listing}" "THE FOLLOWING INFORMATION IS FOR THE FINAL SYSTEM" at)
if(at EQUAL -1)
  fail("the packaged program's listing of decks/sample1.dat has no system (Segment 3)")
endif()
file(REMOVE_RECURSE "${OUT}")
message(STATUS "deb test: ${debs} holds the program, its page and the docs; it ran decks/sample1.dat")
