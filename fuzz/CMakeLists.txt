# libFuzzer harnesses (docs/reliability.md, "Fuzzing"): one thin file per input surface, each calling the
# library's real entry point and failing (abort → libFuzzer crash report) on anything but the documented
# InputError / ConfigError or a per-tick status. Built by the `fuzz` preset (clang, ASan + UBSan, the
# library compiled with -fsanitize=fuzzer-no-link for coverage); run with scripts/fuzz.sh NAME SECONDS.

# vsnav_add_fuzzer(NAME LIBS ...): executable NAME_fuzz from NAME_fuzz.cpp, linked with libFuzzer's main.
function(vsnav_add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBS")
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${arg_LIBS})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  vsnav_warnings(${name}_fuzz)
endfunction()

vsnav_add_fuzzer(scenario LIBS vsnav::sim)
vsnav_add_fuzzer(navigator_config LIBS vsnav::navigation)
vsnav_add_fuzzer(scan_csv LIBS vsnav::laser)
vsnav_add_fuzzer(scan_yaml LIBS vsnav::laser)
vsnav_add_fuzzer(image LIBS vsnav::vision)
vsnav_add_fuzzer(navigator LIBS vsnav::navigation)
if(TARGET vsnav_cli_commands)
  vsnav_add_fuzzer(cli LIBS vsnav_cli_commands)
endif()
