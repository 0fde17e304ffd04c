# `cmake --install BUILD --prefix PREFIX`: the robotour executable, librobotour with its header,
# the CMake package (find_package(robotour) → robotour::robotour), the report scripts under
# share/robotour/scripts (found by the installed binaries, engine/output/outputs.cpp) and, when built,
# the Python module under lib/robotour/python (docs/python.md).
include(CMakePackageConfigHelpers)
set(ROBOTOUR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/robotour)

install(TARGETS robotour RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS robotour_api EXPORT robotourTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/robotour/robotour.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/robotour)
install(EXPORT robotourTargets NAMESPACE robotour:: DESTINATION ${ROBOTOUR_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/robotourConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/robotourConfig.cmake INSTALL_DESTINATION ${ROBOTOUR_CMAKE_DIR}
                              PATH_VARS ROBOTOUR_INSTALL_SCRIPTS_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/robotourConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/robotourConfig.cmake ${PROJECT_BINARY_DIR}/robotourConfigVersion.cmake
        DESTINATION ${ROBOTOUR_CMAKE_DIR})

# report.py and what it loads beside itself: the viewer (report_html.py, its page and script)
# and the vendored three.js.
install(FILES ${PROJECT_SOURCE_DIR}/scripts/report.py ${PROJECT_SOURCE_DIR}/scripts/report_html.py
              ${PROJECT_SOURCE_DIR}/scripts/report_viewer.html ${PROJECT_SOURCE_DIR}/scripts/report_viewer.js
        DESTINATION ${ROBOTOUR_INSTALL_SCRIPTS_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/vendor DESTINATION ${ROBOTOUR_INSTALL_SCRIPTS_DIR})

if(ROBOTOUR_PYTHON)
  install(TARGETS robotour_python LIBRARY DESTINATION ${ROBOTOUR_PYTHON_INSTALL_DIR})
endif()
