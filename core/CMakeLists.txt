# kosei_core: formats, math, analysis and synthesis. Links no GL and no ImGui.
file(GLOB KOSEI_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kosei_core STATIC ${KOSEI_CORE_SOURCES})
target_include_directories(kosei_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kosei_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_link_libraries(kosei_core PRIVATE TinyGLTF::TinyGLTF)
kosei_warnings(kosei_core)
