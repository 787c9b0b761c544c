# kosei_core_prepare: preparing motions for the analysis: mirroring, link normalisation,
# retargeting, floor alignment.
kosei_core_layer(prepare
  SOURCES
    floor_alignment.cpp joint_correspondence.cpp link_normalisation.cpp mirror.cpp retarget.cpp
  HEADERS
    chain_segments.h floor_alignment.h link_normalisation.h mirror.h retarget.h
  PUBLIC kosei_core_model)
