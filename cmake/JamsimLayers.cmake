# The layers are folders, and the build enforces their order: a library's include root holds
# links to its own folder's headers and nothing else, so a file can include only what its
# target links (directly or through PUBLIC dependencies). An upward include fails to compile;
# tests/layering proves it.
#
# jamsim_expose(TARGET FOLDER [HEADERS h...]): FOLDER's headers (all *.hpp directly in it, or the
# listed ones) become TARGET's include root, as FOLDER/<name>.hpp; installed under include/jamsim.
function(jamsim_expose target folder)
  cmake_parse_arguments(ARG "" "" "HEADERS" ${ARGN})
  if(ARG_HEADERS)
    set(headers ${ARG_HEADERS})
  else()
    file(GLOB headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}/${folder}
         ${CMAKE_SOURCE_DIR}/${folder}/*.hpp)
  endif()
  set(root ${CMAKE_BINARY_DIR}/include/${target})
  file(REMOVE_RECURSE ${root})
  foreach(h ${headers})
    file(MAKE_DIRECTORY ${root}/${folder})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${folder}/${h} ${root}/${folder}/${h} SYMBOLIC)
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    set(scope PUBLIC)
  endif()
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${root}>
                             $<INSTALL_INTERFACE:include/jamsim>)
endfunction()

# jamsim_library(NAME FOLDER SOURCES... ): a static library (or INTERFACE without sources) of
# one folder, with warnings as the project sets them.
function(jamsim_library name folder)
  if(ARGN)
    add_library(${name} STATIC ${ARGN})
    target_link_libraries(${name} PRIVATE jamsim_warnings)
  else()
    add_library(${name} INTERFACE)
  endif()
  string(REGEX REPLACE "^jamsim_" "" short ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${short})
  add_library(jamsim::${short} ALIAS ${name})
  jamsim_expose(${name} ${folder})
endfunction()
