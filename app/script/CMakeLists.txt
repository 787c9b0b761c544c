# kosei_app_script: the script language of the headless viewer: parsing commands from a file.
kosei_app_layer(script
  SOURCES
    script.cpp
  HEADERS
    script.h
  PUBLIC kosei_core_synthesis)
