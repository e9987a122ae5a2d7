# `cmake --install`: the libraries, the public headers, the model files, the executable and
# bboeConfig.cmake with exported targets, so that a consumer writes
#   find_package(bboe CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE bboe::bboe)          # a program that embeds BBoE
#   target_link_libraries(plugin PRIVATE bboe::plugin_api) # a library for `bboe --plugin`
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(BBOE_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/bboe)
target_include_directories(bboe_library INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                                  $<INSTALL_INTERFACE:${BBOE_INSTALL_INCLUDEDIR}>)

# A plug-in's headers and header-only or shared dependencies, and no BBoE library: it takes
# BBoE's symbols from the program that loads it (strategies/plugins.h says why).
add_library(bboe_plugin_api INTERFACE)
target_include_directories(bboe_plugin_api INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                     $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/api>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                                     $<INSTALL_INTERFACE:${BBOE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bboe_plugin_api INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
set_target_properties(bboe_plugin_api PROPERTIES EXPORT_NAME plugin_api)
add_library(bboe::plugin_api ALIAS bboe_plugin_api)

# The public headers: the facade and the plug-in surface (README, "Using BBoE from C++"), with
# every project header they include, found by following their #include lines.
set(bboe_public_roots
  api/bboe/bboe.h
  strategies/registries.h
  strategies/plugins.h
  strategies/extender.h
  strategies/bundle_extender.h
  strategies/monte_carlo_extender.h
  strategies/selection/edge_selection.h
  strategies/selection/edge_candidates.h
  strategies/search/tree_search.h)
set(bboe_public_headers "")
set(pending ${bboe_public_roots})
while(pending)
  list(POP_FRONT pending header)
  if(header IN_LIST bboe_public_headers)
    continue()
  endif()
  list(APPEND bboe_public_headers ${header})
  file(STRINGS ${PROJECT_SOURCE_DIR}/${header} includes REGEX "^#include \"")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" included "${line}")
    if(included MATCHES "^bboe/")
      set(included api/${included})
    endif()
    if(EXISTS ${PROJECT_SOURCE_DIR}/${included})
      list(APPEND pending ${included})
    endif()
  endforeach()
endwhile()
foreach(header IN LISTS bboe_public_headers)
  get_filename_component(folder ${header} DIRECTORY)
  if(header MATCHES "^api/")
    string(REGEX REPLACE "^api/?" "" folder "${folder}")
    install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${folder})
  else()
    install(FILES ${header} DESTINATION ${BBOE_INSTALL_INCLUDEDIR}/${folder})
  endif()
endforeach()

set(bboe_installed_libraries bboe_library bboe_plugin_api bboe_api bboe_framework bboe_strategies bboe_systems
    bboe_world bboe_scenario bboe_solution bboe_validation bboe_drawing bboe_bundle bboe_planning bboe_steering bboe_smoothing)
if(BBOE_HAVE_OMPL)
  list(APPEND bboe_installed_libraries bboe_ompl_planners)
endif()
install(TARGETS ${bboe_installed_libraries} EXPORT bboeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS bboe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/systems/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/bboe/models)
install(EXPORT bboeTargets NAMESPACE bboe:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bboe)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/bboeConfig.cmake.in ${PROJECT_BINARY_DIR}/bboeConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bboe
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bboeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/bboeConfig.cmake ${PROJECT_BINARY_DIR}/bboeConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bboe)
