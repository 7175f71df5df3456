# The command-line tool. Its logic lives in the candela_cli library so that the
# tests can drive the commands in-process; main.cpp only forwards argv.
file(GLOB CANDELA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CANDELA_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
candela_library(candela_cli
  SOURCES ${CANDELA_CLI_SOURCES}
  PUBLIC_DEPS candela::integrators candela::imaging candela::scenes candela::photometry candela::spectral CLI11::CLI11 nlohmann_json::nlohmann_json
)
add_executable(candela main.cpp)
set_target_properties(candela PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(candela PRIVATE candela_cli candela_warnings)
# Where `candela converge --plot` finds scripts/plot-convergence (CANDELA_PLOT_SCRIPT overrides it).
target_compile_definitions(candela_cli PRIVATE CANDELA_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
