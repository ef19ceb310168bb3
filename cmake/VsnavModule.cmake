# vsnav_warnings(TARGET): the project's warning set, on our own targets only (never PUBLIC: users keep theirs).
# Presets that set CMAKE_COMPILE_WARNING_AS_ERROR turn these into errors (dev, asan, ci).
function(vsnav_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual -Wcast-align
    -Wimplicit-fallthrough)
  # A unity build (CMAKE_UNITY_BUILD, the ci and fuzz presets) includes each .cpp into a generated one, so gcc takes
  # the .cpp for a header and warns (-Wsubobject-linkage) about its classes that use its own anonymous namespace.
  if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
  endif()
endfunction()

include("${CMAKE_CURRENT_LIST_DIR}/VsnavLayers.cmake")

# vsnav_add_module(NAME SOURCES ... [DEPENDS module ...] [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# One static library per module: target vsnav_NAME, alias and exported name vsnav::NAME. DEPENDS lists the
# lower vsnav modules it links, each checked against VsnavLayers.cmake, which is how DESIGN.md's "only
# downwards" rule is encoded in the build. Every module is added to the umbrella target vsnav::vsnav.
function(vsnav_add_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPENDS;PUBLIC_LIBS;PRIVATE_LIBS")
  if(NOT name IN_LIST vsnav_layers)
    message(FATAL_ERROR "vsnav_add_module: '${name}' is not a module of DESIGN.md (${vsnav_layers})")
  endif()
  foreach(dependency IN LISTS arg_DEPENDS)
    if(NOT dependency IN_LIST vsnav_layer_${name})
      message(FATAL_ERROR "vsnav_add_module: module ${name} may not depend on ${dependency}; "
                          "it may use: ${vsnav_layer_${name}} (DESIGN.md, cmake/VsnavLayers.cmake)")
    endif()
  endforeach()
  set(target vsnav_${name})
  add_library(${target} ${arg_SOURCES})
  add_library(vsnav::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target} PUBLIC
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
    "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  list(TRANSFORM arg_DEPENDS PREPEND "vsnav::" OUTPUT_VARIABLE module_deps)
  target_link_libraries(${target} PUBLIC ${module_deps} ${arg_PUBLIC_LIBS} PRIVATE ${arg_PRIVATE_LIBS})
  vsnav_warnings(${target})
  if(VSNAV_SANITIZE)
    # A sanitized static library needs the sanitizer runtime wherever it is linked, also in a user's
    # project that finds it installed.
    target_link_options(${target} INTERFACE -fsanitize=address,undefined)
  endif()
  install(TARGETS ${target} EXPORT vsnavTargets
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  target_link_libraries(vsnav INTERFACE ${target})
endfunction()
