# kosei_core_session: session files, the analysis as JSON, motion summaries, batch manifests and
# corpus designs.
kosei_core_layer(session
  SOURCES
    analysis_json.cpp batch_manifest.cpp corpus_design.cpp motion_summary.cpp session.cpp
  HEADERS
    analysis_json.h batch_manifest.h corpus_design.h motion_summary.h session.h
  PUBLIC kosei_core_synthesis nlohmann_json::nlohmann_json
  PRIVATE kosei_core_formats)
