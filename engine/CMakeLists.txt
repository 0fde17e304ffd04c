# The batch engine (docs/architecture.md): pipeline/ (the stages of a run, the scheduler, the
# cluster interface, signals, progress) and output/ (what a run writes); mpi/ implements
# pipeline/cluster.hpp across ranks. cli/ (the robotour command line) is a front end on the library
# API and has a library of its own, robotour_cli, so that the engine cannot call it.
# tests/scripts/script_layering.sh checks that pipeline/, output/ and mpi/ include nothing of cli/.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/output/*.cpp)
# With MPI, engine/mpi/ implements engine/pipeline/cluster.hpp; without, cluster_single.cpp (one rank).
if(ROBOTOUR_MPI)
  file(GLOB ENGINE_MPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cpp)
  list(REMOVE_ITEM ENGINE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/cluster_single.cpp)
  list(APPEND ENGINE_SOURCES ${ENGINE_MPI_SOURCES})
endif()
add_library(robotour_engine STATIC ${ENGINE_SOURCES})
target_include_directories(robotour_engine PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(robotour_engine PUBLIC robotour_io robotour_solvers spdlog::spdlog CLI11::CLI11 TBB::tbb)
target_compile_definitions(robotour_engine PUBLIC ROBOTOUR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# outputs.cpp finds report.py in an installed tree through these (CMakeLists.txt, install layout).
set_source_files_properties(output/outputs.cpp PROPERTIES COMPILE_DEFINITIONS
  "ROBOTOUR_SCRIPTS_FROM_BIN=\"${ROBOTOUR_SCRIPTS_FROM_BIN}\";ROBOTOUR_SCRIPTS_FROM_LIB=\"${ROBOTOUR_SCRIPTS_FROM_LIB}\"")
target_link_libraries(robotour_engine PRIVATE ${CMAKE_DL_LIBS})
if(ROBOTOUR_MPI)
  target_link_libraries(robotour_engine PUBLIC MPI::MPI_C)
  # The C API only: without these, mpi.h drags in the deprecated C++ bindings (and their library).
  target_compile_definitions(robotour_engine PUBLIC ROBOTOUR_WITH_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()

# The command line: its job commands call the library API's job pipeline (api/pipeline.hpp,
# api/CMakeLists.txt), whose objects every program that links robotour_cli links too.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(robotour_cli STATIC ${CLI_SOURCES})
target_link_libraries(robotour_cli PUBLIC robotour_engine)
add_executable(robotour cli/main.cpp)
target_link_libraries(robotour PRIVATE robotour_cli robotour_api_objects robotour_engine)
set_target_properties(robotour PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
