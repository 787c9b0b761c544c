# kosei_core_demo: the built-in demo pair: skeleton, choreography, timeline, performers, leg IK,
# noise.
#
# The choreography's key poses are assets/demo/choreography.json, embedded as a string literal
# into a generated source (cmake/embed_text.cmake), so that every user of the library has them
# without looking for a file (choreography.h says why).
set(KOSEI_CHOREOGRAPHY_ASSET ${PROJECT_SOURCE_DIR}/assets/demo/choreography.json)
set(KOSEI_EMBEDDED_CHOREOGRAPHY ${CMAKE_CURRENT_BINARY_DIR}/embedded_choreography.cpp)
add_custom_command(
  OUTPUT ${KOSEI_EMBEDDED_CHOREOGRAPHY}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${KOSEI_CHOREOGRAPHY_ASSET} -DOUTPUT=${KOSEI_EMBEDDED_CHOREOGRAPHY}
          -DINCLUDE=core/demo/choreography.h -DFUNCTION=demo_choreography_json
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${KOSEI_CHOREOGRAPHY_ASSET} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding assets/demo/choreography.json"
  VERBATIM)

kosei_core_layer(demo
  SOURCES
    choreography.cpp choreography_file.cpp demo.cpp leg_ik.cpp noise.cpp performer.cpp
    skeleton.cpp synthesis.cpp timeline.cpp ${KOSEI_EMBEDDED_CHOREOGRAPHY}
  HEADERS
    choreography.h choreography_file.h demo.h leg_ik.h noise.h performer.h skeleton.h
    synthesis.h timeline.h
  PUBLIC kosei_core_model
  PRIVATE nlohmann_json::nlohmann_json)
