# kosei_core_synthesis: blending (section 4.4): blend ratios and their editing, the synthesiser.
kosei_core_layer(synthesis
  SOURCES
    blend_formulas.cpp blend_ratios.cpp ratio_edit.cpp ratio_settings.cpp synthesis.cpp
    synthesis_setup.cpp
  HEADERS
    blend_ratios.h ratio_edit.h ratio_settings.h synthesis.h
  PUBLIC kosei_core_analysis)
