# kosei_app_scene: the 3D view: where actors stand, camera gestures, contact markers, drawing a
# frame with render/. No ImGui.
kosei_app_layer(scene
  SOURCES
    camera_control.cpp actor_contacts.cpp frame.cpp layout.cpp view.cpp
  HEADERS
    camera_control.h actor_contacts.h frame.h layout.h view.h
  PUBLIC kosei_app_editor kosei_render)
