# cmake -DPROGRAMS=PATH|PACKAGE|OPTION,... -DINSTALL_DEPS=<scripts/install-deps.sh> -P cmake/CheckTestPrograms.cmake
# Fails when a program the tests start is missing, when scripts/install-deps.sh (with OPTION, e.g. --ros) does not
# install the package that provides it, or when dpkg says another package provides it. Run by ctest as
# TestPrograms.InstalledByInstallDeps (the table is vsnav_test_program in tests/CMakeLists.txt): a package that
# someone installed by hand makes a test pass on one machine and fail on every new one.
cmake_minimum_required(VERSION 3.25)

find_program(dpkg_query dpkg-query)
set(problems "")
string(REPLACE "," ";" entries "${PROGRAMS}")
foreach(entry IN LISTS entries)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 path)
  list(GET fields 1 package)
  list(LENGTH fields field_count)
  set(option "")
  if(field_count GREATER 2)
    list(GET fields 2 option)
  endif()
  set(install_command "scripts/install-deps.sh ${option}")
  string(STRIP "${install_command}" install_command)

  if(NOT EXISTS "${path}")
    string(APPEND problems "  ${path} is missing: it comes with the Debian package ${package} (${install_command})\n")
    continue()
  endif()

  execute_process(COMMAND "${CMAKE_COMMAND}" -E env VSNAV_WITH_ROS=0 "${INSTALL_DEPS}" --list ${option}
    OUTPUT_VARIABLE listed RESULT_VARIABLE listed_status)
  if(NOT listed_status EQUAL 0)
    message(FATAL_ERROR "${INSTALL_DEPS} --list ${option} failed (${listed_status})")
  endif()
  string(REPLACE "\n" ";" listed "${listed}")
  set(essential "")
  if(dpkg_query)
    execute_process(COMMAND "${dpkg_query}" -W "-f=\${Essential}" "${package}" OUTPUT_VARIABLE essential ERROR_QUIET)
  endif()
  if(NOT package IN_LIST listed AND NOT essential STREQUAL "yes")
    string(APPEND problems "  ${path} comes with ${package}, which ${install_command} does not install: "
                           "add it there (a machine where it was installed by hand hides the gap)\n")
  endif()

  if(dpkg_query)
    # "PACKAGE: PATH", after "diversion by ..." lines where a package diverts another's file.
    execute_process(COMMAND "${dpkg_query}" -S "${path}" OUTPUT_VARIABLE owners ERROR_QUIET RESULT_VARIABLE owned)
    string(REGEX MATCH "(^|\n)[^ :\n]+: ${path}(\n|$)" owner "${owners}")
    string(REGEX REPLACE "^\n?([^:]+):.*" "\\1" owner "${owner}")
    if(NOT owned EQUAL 0)
      string(APPEND problems "  ${path} belongs to no Debian package: install it with ${package} "
                             "(${install_command}), not by hand\n")
    elseif(NOT owner STREQUAL package)
      string(APPEND problems "  ${path} belongs to the package ${owner}, not ${package} (tests/CMakeLists.txt, "
                             "vsnav_test_program)\n")
    endif()
  endif()
endforeach()

if(problems)
  message(FATAL_ERROR "Programs the tests start:\n${problems}")
endif()
message(STATUS "every program the tests start is there, from a package scripts/install-deps.sh installs")
