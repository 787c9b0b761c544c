# kosei_core_figures: SVG charts: the SVG document, plot geometry, the paper's figures.
kosei_core_layer(figures
  SOURCES
    figure_svg.cpp plot_geometry.cpp svg_document.cpp
  HEADERS
    figure_svg.h plot_geometry.h svg_document.h
  PUBLIC kosei_core_analysis)
