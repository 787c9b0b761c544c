# kosei_app_ui: the Dear ImGui context and panels: timeline, blend sliders, graphs, files, help,
# notices, and the theme (font, panel layout) read from assets/ui/theme.json.
#
# A copy of assets/ui/theme.json is embedded (cmake/embed_text.cmake) as the fallback when the
# viewer finds no assets folder or a broken theme (theme.h), so that it looks the same either way.
set(KOSEI_THEME_ASSET ${PROJECT_SOURCE_DIR}/assets/ui/theme.json)
set(KOSEI_EMBEDDED_THEME ${CMAKE_CURRENT_BINARY_DIR}/embedded_theme.cpp)
add_custom_command(
  OUTPUT ${KOSEI_EMBEDDED_THEME}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${KOSEI_THEME_ASSET} -DOUTPUT=${KOSEI_EMBEDDED_THEME}
          -DINCLUDE=app/ui/theme.h -DFUNCTION=embedded_ui_theme_json
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${KOSEI_THEME_ASSET} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding assets/ui/theme.json"
  VERBATIM)

kosei_app_layer(ui
  SOURCES
    analysis_options.cpp blend.cpp files.cpp graph_panel.cpp help.cpp notices.cpp panels.cpp
    plot_axes.cpp theme.cpp ui.cpp window_rect.cpp ${KOSEI_EMBEDDED_THEME}
  HEADERS
    analysis_options.h blend.h files.h graph_panel.h help.h notices.h palette.h panels.h
    plot_axes.h theme.h ui.h window_rect.h
  PUBLIC kosei_app_scene kosei_core_figures PkgConfig::IMGUI
  PRIVATE kosei_core_formats glfw nlohmann_json::nlohmann_json)
