# kosei-cli: headless command-line tool; links only the core.
file(GLOB KOSEI_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(kosei-cli ${KOSEI_CLI_SOURCES})
target_link_libraries(kosei-cli PRIVATE kosei_core)
kosei_warnings(kosei-cli)
