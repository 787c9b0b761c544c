# kosei_core_session: session files, the analysis and a blend's contact report as JSON, motion
# summaries, batch manifests and corpus designs.
kosei_core_layer(session
  SOURCES
    analysis_json.cpp batch_manifest.cpp blend_json.cpp corpus_design.cpp motion_summary.cpp
    session.cpp
  HEADERS
    analysis_json.h batch_manifest.h blend_json.h corpus_design.h motion_summary.h session.h
  PUBLIC kosei_core_contacts nlohmann_json::nlohmann_json
  PRIVATE kosei_core_formats)
