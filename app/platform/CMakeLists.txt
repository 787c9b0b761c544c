# kosei_app_platform: the window (GLFW), the headless loop (EGL), captures and the frame loop.
# main.cpp is the kosei executable (app/CMakeLists.txt).
kosei_app_layer(platform
  SOURCES
    captures.cpp egl_context.cpp headless.cpp viewer_app.cpp viewer_frame.cpp
  HEADERS
    captures.h egl_context.h headless.h viewer_app.h viewer_frame.h
  PUBLIC kosei_app_scene
  PRIVATE kosei_app_ui kosei_core_formats glfw OpenGL::EGL)
