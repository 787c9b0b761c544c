# kosei_app_editor: the window-free model: state, blend editor, analysis runner, playback,
# performers, commands, autosave, recent files, the file window's state, options, the script runner.
# No ImGui, no GL (render/camera.h only, glm math).
kosei_app_layer(editor
  SOURCES
    analysis_runner.cpp app_commands.cpp autosave.cpp blend_editor.cpp actors.cpp file_browser.cpp
    file_window.cpp incremental_cleanup.cpp options.cpp performers.cpp playback.cpp
    recent_files.cpp script_runner.cpp time_stats.cpp
  HEADERS
    analysis_runner.h app_commands.h app_state.h autosave.h blend_editor.h display_units.h
    actors.h file_browser.h file_window.h incremental_cleanup.h options.h performers.h playback.h
    recent_files.h script_runner.h time_stats.h
  PUBLIC kosei_app_script kosei_core_contacts kosei_core_session kosei_render glm::glm
  PRIVATE kosei_core_demo kosei_core_figures kosei_core_formats kosei_core_prepare)
