# kosei_core_demo: the built-in demo pair: skeleton, choreography, timeline, performers, leg IK,
# noise.
kosei_core_layer(demo
  SOURCES
    choreography.cpp demo.cpp leg_ik.cpp noise.cpp performer.cpp skeleton.cpp synthesis.cpp
    timeline.cpp
  HEADERS
    choreography.h demo.h leg_ik.h noise.h performer.h skeleton.h synthesis.h timeline.h
  PUBLIC kosei_core_model)
