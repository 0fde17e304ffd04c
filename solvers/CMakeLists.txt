# Numerical core: robot model, dynamics, IK, Hermite path, TOPP-RA, transfer NLP, GA and tour tools.
# No file or network I/O lives here (engine and io depend on solvers, never the reverse; the layers
# of docs/architecture.md, checked by tests/scripts/script_layering.sh).
file(GLOB_RECURSE SOLVERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(robotour_solvers STATIC ${SOLVERS_SOURCES})
target_include_directories(robotour_solvers PUBLIC ${PROJECT_SOURCE_DIR})
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
target_link_libraries(robotour_solvers PUBLIC Eigen3::Eigen TBB::tbb PkgConfig::IPOPT PkgConfig::NLOPT)
# FCL: whole-arm collision and distance queries (solvers/collision/). Only its .cpp files see it.
target_link_libraries(robotour_solvers PRIVATE fcl)
