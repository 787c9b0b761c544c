# kosei_core_study: studies of the segmentation's stability: boundary agreement, variants of a take.
kosei_core_layer(study
  SOURCES
    boundary_agreement.cpp segmentation_study.cpp
  HEADERS
    boundary_agreement.h segmentation_study.h
  PUBLIC kosei_core_analysis
  PRIVATE kosei_core_demo)
