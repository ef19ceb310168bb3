# libFuzzer harnesses (docs/reliability.md, "Fuzzing"): one thin file per input surface, each calling the
# library's real entry point and failing (abort → libFuzzer crash report) on anything but the documented
# InputError / ConfigError or a per-tick status. Built by the `fuzz` preset (clang, ASan + UBSan, the
# library compiled with -fsanitize=fuzzer-no-link for coverage); run with scripts/fuzz.sh NAME SECONDS.
# In the other builds with tests (VSNAV_BUILD_FUZZERS off, any compiler) each harness is linked with
# replay_main.cpp instead, and the ctest FuzzCorpus.NAME runs it once on every file of fuzz/corpus/NAME.

# vsnav_add_fuzzer(NAME LIBS ...): NAME_fuzz from NAME_fuzz.cpp, linked with libFuzzer's main, or the replay.
function(vsnav_add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBS")
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${arg_LIBS})
  vsnav_warnings(${name}_fuzz)
  if(VSNAV_BUILD_FUZZERS)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${name}_fuzz PRIVATE replay_main.cpp)
    target_include_directories(${name}_fuzz PRIVATE "${fuzzed_data_provider_dir}")
    add_test(NAME FuzzCorpus.${name} COMMAND ${name}_fuzz "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  endif()
endfunction()

# The navigator harness reads its input with LLVM's FuzzedDataProvider.h, a header of clang's (clang-14 is
# among scripts/install-deps.sh's packages). Outside a clang build it is reached through a folder that holds
# only a link to it: clang's own include folder would hide the compiler's headers.
set(fuzzed_data_provider_dir "${CMAKE_CURRENT_BINARY_DIR}/fuzzed_data_provider")
if(NOT VSNAV_BUILD_FUZZERS)
  file(GLOB fuzzed_data_provider_candidates /usr/lib/llvm-*/lib/clang/*/include/fuzzer/FuzzedDataProvider.h)
  list(SORT fuzzed_data_provider_candidates)
  list(POP_BACK fuzzed_data_provider_candidates fuzzed_data_provider_header)
  if(fuzzed_data_provider_header)
    file(MAKE_DIRECTORY "${fuzzed_data_provider_dir}/fuzzer")
    file(CREATE_LINK "${fuzzed_data_provider_header}" "${fuzzed_data_provider_dir}/fuzzer/FuzzedDataProvider.h"
      SYMBOLIC)
  else()
    message(STATUS "FuzzedDataProvider.h not found (clang-14): no FuzzCorpus.navigator and FuzzCorpus.ros_messages tests")
  endif()
endif()

vsnav_add_fuzzer(scenario LIBS vsnav::sim)
vsnav_add_fuzzer(navigator_config LIBS vsnav::navigation)
vsnav_add_fuzzer(scan_csv LIBS vsnav::laser)
vsnav_add_fuzzer(scan_yaml LIBS vsnav::laser)
vsnav_add_fuzzer(image LIBS vsnav::vision)
if(VSNAV_BUILD_FUZZERS OR fuzzed_data_provider_header)
  vsnav_add_fuzzer(navigator LIBS vsnav::navigation)
endif()
if(TARGET vsnav_cli_commands)
  vsnav_add_fuzzer(cli LIBS vsnav_cli_commands)
endif()
# The ROS node's messages, where the ROS adapter is built (C++17, as every file with ROS 1 headers); it reads its
# input with FuzzedDataProvider.h too.
if(TARGET vsnav_ros_adapter AND (VSNAV_BUILD_FUZZERS OR fuzzed_data_provider_header))
  vsnav_add_fuzzer(ros_messages LIBS vsnav::ros)
  set_target_properties(ros_messages_fuzz PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
endif()
