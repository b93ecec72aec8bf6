cmake_minimum_required(VERSION 3.20)
project(dynalist VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(DYNALIST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DYNALIST_WERROR "Treat warnings as errors" OFF)
option(DYNALIST_BENCHMARKS "Build the Google Benchmark suite" ON)
option(DYNALIST_TESTS "Build the unit and regression tests (needs GoogleTest)" ON)
option(DYNALIST_PCH "Precompile the Eigen, JSON and standard headers every stage includes" OFF)
option(DYNALIST_FUZZ "Build libFuzzer targets (needs clang)" OFF)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft)
find_package(nlohmann_json 3 REQUIRED)
if(DYNALIST_TESTS)
  find_package(GTest REQUIRED)
endif()
find_library(KLU_LIBRARY klu REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
find_library(COLAMD_LIBRARY colamd REQUIRED)
find_library(BTF_LIBRARY btf REQUIRED)
find_library(SSCONFIG_LIBRARY suitesparseconfig REQUIRED)
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
# Dense LAPACK (dgeev/zgeev) for large eigenproblems, from OpenBLAS through LAPACKE.
find_library(LAPACKE_LIBRARY lapacke REQUIRED)
find_library(OPENBLAS_LIBRARY openblas REQUIRED)
find_path(LAPACKE_INCLUDE_DIR lapacke.h PATH_SUFFIXES openblas REQUIRED)
# ARPACK-NG (implicitly restarted Arnoldi) for the least-damped modes of the sparse path.
find_library(ARPACK_LIBRARY arpack REQUIRED)

# Common compile settings for every target of the project.
add_library(dynalist_options INTERFACE)
target_compile_options(dynalist_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(DYNALIST_WERROR)
  target_compile_options(dynalist_options INTERFACE -Werror)
endif()
if(DYNALIST_SANITIZE)
  target_compile_options(dynalist_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(dynalist_options INTERFACE -fsanitize=address,undefined)
endif()
# GCC's -Wmaybe-uninitialized is unreliable under -fsanitize: it reports false positives inside
# libstdc++'s <regex> automaton, so the files that build regular expressions go without it there.
if(DYNALIST_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/study/parameters.cpp
    ${CMAKE_SOURCE_DIR}/tests/unit/compare/listing_compare_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/unit/deckgen/train_deck_test.cpp
    PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
# Eigen: never let it print or abort on its own; we check .info() ourselves.
target_compile_definitions(dynalist_options INTERFACE EIGEN_NO_DEBUG_PRINT)

# Precompiled headers (DYNALIST_PCH, on in the main job): parsing Eigen's headers is most of the
# compile time of the many translation units that include them (docs/performance.md, "Build
# time"); one header precompiled by the core stage is reused by every stage and the executable
# (they share compile options). Off by default: ccache does not cache PCH builds without extra
# sloppiness settings, and developers' builds are mostly cache hits.
function(dynalist_pch target)
  if(NOT DYNALIST_PCH)
    return()
  endif()
  if(target STREQUAL "dynalist_core")
    target_precompile_headers(dynalist_core PRIVATE <Eigen/Dense> <Eigen/SparseCore> <nlohmann/json.hpp>
      <algorithm> <complex> <functional> <map> <memory> <optional> <string> <string_view> <vector>)
  else()
    target_precompile_headers(${target} REUSE_FROM dynalist_core)
  endif()
endfunction()

# One static library per pipeline stage; a stage links only the stages it may use.
function(dynalist_stage name)
  cmake_parse_arguments(S "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT srcs)  # a stage being started has headers only
    add_library(dynalist_${name} INTERFACE)
    target_include_directories(dynalist_${name} INTERFACE ${CMAKE_SOURCE_DIR}/include)
    target_link_libraries(dynalist_${name} INTERFACE dynalist_options ${S_DEPS})
    return()
  endif()
  add_library(dynalist_${name} STATIC ${srcs})
  target_include_directories(dynalist_${name} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(dynalist_${name} PUBLIC dynalist_options ${S_DEPS})
  if(name STREQUAL "core" OR "dynalist_core" IN_LIST S_DEPS)  # the header needs core's include paths
    dynalist_pch(dynalist_${name})
  endif()
endfunction()

find_package(Threads REQUIRED)
dynalist_stage(core DEPS Eigen3::Eigen Threads::Threads)
# core sets the BLAS thread count (dynalist/core/blas_threads.hpp).
target_link_libraries(dynalist_core PRIVATE ${OPENBLAS_LIBRARY})
dynalist_stage(deck DEPS dynalist_core)
dynalist_stage(model DEPS dynalist_core dynalist_deck)
dynalist_stage(solve DEPS dynalist_core dynalist_model)
target_include_directories(dynalist_solve PRIVATE ${KLU_INCLUDE_DIR} ${LAPACKE_INCLUDE_DIR})
target_link_libraries(dynalist_solve PRIVATE ${KLU_LIBRARY} ${BTF_LIBRARY} ${AMD_LIBRARY} ${COLAMD_LIBRARY} ${SSCONFIG_LIBRARY}
  ${LAPACKE_LIBRARY} ${ARPACK_LIBRARY} ${OPENBLAS_LIBRARY})
dynalist_stage(datafile DEPS dynalist_core dynalist_model dynalist_solve Threads::Threads)
# Deck-to-request translation: namelist values -> solver inputs, errors at the card.
dynalist_stage(request DEPS dynalist_core dynalist_deck dynalist_model dynalist_solve)
# Parameter studies: grids of deck parameters, one speed sweep per point, a folder of results.
dynalist_stage(study DEPS dynalist_core dynalist_deck dynalist_solve dynalist_request dynalist_datafile
  nlohmann_json::nlohmann_json)
dynalist_stage(report DEPS dynalist_core dynalist_deck dynalist_model dynalist_solve nlohmann_json::nlohmann_json)
dynalist_stage(plot DEPS dynalist_core dynalist_solve PkgConfig::CAIRO)
# Deck generators (an N-car train built the way a user would): writes deck text only.
dynalist_stage(deckgen DEPS dynalist_core)
# Listing comparison (`dynalist compare`, the golden tests): text and numbers only.
dynalist_stage(compare)
dynalist_stage(cli DEPS dynalist_core dynalist_deck dynalist_model dynalist_solve dynalist_request dynalist_study dynalist_datafile dynalist_report dynalist_plot
  dynalist_deckgen dynalist_compare)

add_executable(dynalist app/main.cpp)
target_link_libraries(dynalist PRIVATE dynalist_cli)
dynalist_pch(dynalist)

# Installation: the program on the PATH, its manual page and the documentation; CPack makes a
# .deb of the same files (cpack -G DEB in the build folder).
include(GNUInstallDirs)
add_executable(dynalist_man_page app/man_page.cpp)
target_link_libraries(dynalist_man_page PRIVATE dynalist_cli)
dynalist_pch(dynalist_man_page)
# The page is generated from the option text --help prints (dynalist/cli/man_page.hpp).
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/dynalist.1
  COMMAND dynalist_man_page ${CMAKE_INSTALL_DOCDIR} > ${CMAKE_BINARY_DIR}/dynalist.1
  DEPENDS dynalist_man_page VERBATIM)
add_custom_target(man_page ALL DEPENDS ${CMAKE_BINARY_DIR}/dynalist.1)
install(TARGETS dynalist RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_BINARY_DIR}/dynalist.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(DIRECTORY decks/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/decks)

set(CPACK_PACKAGE_NAME dynalist)
set(CPACK_PACKAGE_VENDOR "dynalist")
set(CPACK_PACKAGE_CONTACT "dynalist maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "DYNALIST II (FRA 1976): stability and dynamic response of linear rail vehicle systems")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)  # the package holds no debug information, whatever the build type
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends: from the libraries the binary links
# The plot fonts are read from their files; without them fontconfig finds a substitute.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS fonts-dejavu-core)
include(CPack)

# Shared test helpers (golden listing comparison, running the executable).
file(GLOB support_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/support/*.cpp)
add_library(dynalist_test_support STATIC ${support_srcs})
target_include_directories(dynalist_test_support PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(dynalist_test_support PUBLIC dynalist_options dynalist_compare)
# The tests need GoogleTest; the main job (scripts/main-job.sh) builds without them.
if(DYNALIST_TESTS)
  enable_testing()
  include(GoogleTest)
  # One unit-test executable per stage (tests/unit/<stage>/*_test.cpp).
  function(dynalist_tests stage)
    file(GLOB_RECURSE tsrcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/unit/${stage}/*_test.cpp)
    if(tsrcs)
      add_executable(${stage}_tests ${tsrcs})
      target_include_directories(${stage}_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
      target_link_libraries(${stage}_tests PRIVATE dynalist_${stage} dynalist_test_support GTest::gtest_main ${ARGN})
      target_compile_definitions(${stage}_tests PRIVATE DYNALIST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
      if(stage STREQUAL "cli")
        # Only the cli tests run the executable; naming it elsewhere would make every stage's
        # tests wait for the whole program to build.
        target_compile_definitions(${stage}_tests PRIVATE DYNALIST_BINARY="$<TARGET_FILE:dynalist>")
        add_dependencies(${stage}_tests dynalist)
      endif()
      gtest_discover_tests(${stage}_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
    endif()
  endfunction()
  dynalist_tests(core)
  dynalist_tests(deck)
  dynalist_tests(model)
  dynalist_tests(solve)
  target_include_directories(solve_tests PRIVATE ${LAPACKE_INCLUDE_DIR})  # the reordering test calls trsen
  dynalist_tests(request)
  dynalist_tests(study)
  dynalist_tests(datafile)
  dynalist_tests(report)
  dynalist_tests(plot)
  dynalist_tests(deckgen)
  dynalist_tests(compare)
  dynalist_tests(cli)

  # Whole-deck golden regressions and the bad-deck walk run the real executable.
  file(GLOB_RECURSE regression_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/regression/*.cpp)
  if(regression_srcs)
    add_executable(regression_tests ${regression_srcs})
    target_include_directories(regression_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
    target_link_libraries(regression_tests PRIVATE dynalist_cli dynalist_test_support GTest::gtest_main)
    target_compile_definitions(regression_tests PRIVATE
      DYNALIST_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DYNALIST_BINARY="$<TARGET_FILE:dynalist>")
    add_dependencies(regression_tests dynalist)
    gtest_discover_tests(regression_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
  endif()

  # `cmake --install` into a staging folder (DESTDIR), then the installed program on a sample deck.
  add_test(NAME install.staged_program_runs_sample1
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
      -DSTAGE=${CMAKE_BINARY_DIR}/install-test -DPREFIX=${CMAKE_INSTALL_PREFIX}
      -DBINDIR=${CMAKE_INSTALL_BINDIR} -DMANDIR=${CMAKE_INSTALL_MANDIR} -DDOCDIR=${CMAKE_INSTALL_DOCDIR}
      -DBUILT=$<TARGET_FILE:dynalist> -P ${CMAKE_SOURCE_DIR}/tests/install/install_test.cmake)

  # CPack's .deb of the same install, unpacked and run (needs dpkg-deb and dpkg-shlibdeps, from
  # dpkg-dev; the sanitized build is not packaged).
  find_program(DPKG_DEB dpkg-deb)
  find_program(DPKG_SHLIBDEPS dpkg-shlibdeps)
  if(DPKG_DEB AND DPKG_SHLIBDEPS AND NOT DYNALIST_SANITIZE)
    add_test(NAME install.deb_package_runs_sample1
      COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DOUT=${CMAKE_BINARY_DIR}/deb-test -P ${CMAKE_SOURCE_DIR}/tests/install/deb_test.cmake)
  endif()

  # The sparse path's least-damped modes against numpy's dense eigenvalues read from its TAPE12
  # (needs Debian's python3-numpy; skipped without it, failed under CI=true).
  add_test(NAME least_damped_matches_numpy
    COMMAND bash ${CMAKE_SOURCE_DIR}/tests/numpy/least_damped_numpy_test.sh $<TARGET_FILE:dynalist> ${CMAKE_SOURCE_DIR})
  set_tests_properties(least_damped_matches_numpy PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

  # `dynalist study --slurm` on a real one-node Slurm cluster the test starts and stops (needs root and
  # the slurm-wlm and munge packages; skipped without them, failed under CI=true).
  add_test(NAME study_slurm_matches_local
    COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/study_slurm_test.sh $<TARGET_FILE:dynalist> ${CMAKE_SOURCE_DIR})
  set_tests_properties(study_slurm_matches_local PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 RESOURCE_LOCK slurm_cluster RUN_SERIAL TRUE)
endif()

if(DYNALIST_BENCHMARKS)
  find_package(benchmark QUIET)
  file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  if(benchmark_FOUND AND bench_srcs)
    add_executable(dynalist_bench ${bench_srcs})
    target_include_directories(dynalist_bench PRIVATE ${CMAKE_SOURCE_DIR}/src ${LAPACKE_INCLUDE_DIR})
    target_link_libraries(dynalist_bench PRIVATE dynalist_cli dynalist_test_support benchmark::benchmark ${LAPACKE_LIBRARY} ${OPENBLAS_LIBRARY})
    target_compile_definitions(dynalist_bench PRIVATE DYNALIST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()

# libFuzzer targets (tests/fuzz). Configure a separate folder with clang and
# CMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined so the libraries are instrumented;
# tests/fuzz/fuzz.sh does this in build-fuzz.
if(DYNALIST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DYNALIST_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  foreach(target deck cdf mdf run)
    add_executable(${target}_fuzz ${CMAKE_SOURCE_DIR}/tests/fuzz/${target}_fuzz.cpp)
    target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
  target_link_libraries(deck_fuzz PRIVATE dynalist_deck)
  target_link_libraries(cdf_fuzz PRIVATE dynalist_datafile)
  target_link_libraries(mdf_fuzz PRIVATE dynalist_datafile)
  # A whole run from deck bytes; its tapes come from Sample Problem 1 in the source folder.
  target_link_libraries(run_fuzz PRIVATE dynalist_cli)
  target_compile_definitions(run_fuzz PRIVATE DYNALIST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_executable(fuzz_seed_tapes ${CMAKE_SOURCE_DIR}/tests/fuzz/seed_tapes.cpp)
  target_include_directories(fuzz_seed_tapes PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(fuzz_seed_tapes PRIVATE dynalist_datafile GTest::gtest)
endif()
