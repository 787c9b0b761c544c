# kosei_app_platform: the window (GLFW), the headless loop (EGL), captures, the frame loop, the
# assets folder (assets.h) and the window icon. main.cpp is the kosei executable
# (app/CMakeLists.txt).
pkg_check_modules(KOSEI_STB REQUIRED IMPORTED_TARGET stb)
kosei_app_layer(platform
  SOURCES
    assets.cpp captures.cpp egl_context.cpp headless.cpp viewer_app.cpp viewer_frame.cpp
    window_icon.cpp
  HEADERS
    assets.h captures.h egl_context.h headless.h viewer_app.h viewer_frame.h window_icon.h
  PUBLIC kosei_app_scene kosei_app_ui
  PRIVATE kosei_core_formats glfw OpenGL::EGL PkgConfig::KOSEI_STB)
# The source tree's assets/, the lookup's last resort (assets.h).
target_compile_definitions(kosei_app_platform PRIVATE
  KOSEI_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
