# kosei_core_session: session files, the analysis as JSON, motion summaries.
kosei_core_layer(session
  SOURCES
    analysis_json.cpp motion_summary.cpp session.cpp
  HEADERS
    analysis_json.h motion_summary.h session.h
  PUBLIC kosei_core_synthesis nlohmann_json::nlohmann_json
  PRIVATE kosei_core_formats)
