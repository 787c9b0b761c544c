# kosei_core_session: session files, the analysis and a blend's contact report as JSON, motion
# summaries.
kosei_core_layer(session
  SOURCES
    analysis_json.cpp blend_json.cpp motion_summary.cpp session.cpp
  HEADERS
    analysis_json.h blend_json.h motion_summary.h session.h
  PUBLIC kosei_core_contacts nlohmann_json::nlohmann_json
  PRIVATE kosei_core_formats)
