# kosei_core_prepare: preparing motions for the analysis: mirroring, link normalisation,
# retargeting, floor alignment.
kosei_core_layer(prepare
  SOURCES
    floor_alignment.cpp link_normalisation.cpp mirror.cpp retarget.cpp
  HEADERS
    floor_alignment.h link_normalisation.h mirror.h retarget.h
  PUBLIC kosei_core_model)
