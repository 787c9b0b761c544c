# kosei_app_ui: the Dear ImGui context and panels: timeline, blend sliders, graphs, files, help,
# notices.
kosei_app_layer(ui
  SOURCES
    analysis_options.cpp blend.cpp files.cpp graph_panel.cpp help.cpp notices.cpp panels.cpp
    plot_axes.cpp ui.cpp window_rect.cpp
  HEADERS
    analysis_options.h blend.h files.h graph_panel.h help.h notices.h palette.h panels.h
    plot_axes.h ui.h window_rect.h
  PUBLIC kosei_app_scene kosei_core_figures PkgConfig::IMGUI
  PRIVATE kosei_core_formats glfw)
