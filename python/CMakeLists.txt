# The Python module `robotour` (docs/python.md): a thin pybind11 layer over librobotour.
pybind11_add_module(robotour_python robotour_module.cpp)
set_target_properties(robotour_python PROPERTIES
  OUTPUT_NAME robotour
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  # Installed beside nothing else: librobotour is two folders up (lib/robotour/python → lib).
  INSTALL_RPATH "$ORIGIN/../..")
target_link_libraries(robotour_python PRIVATE robotour_api)
set(ROBOTOUR_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/robotour/python PARENT_SCOPE)
