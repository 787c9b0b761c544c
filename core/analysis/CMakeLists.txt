# kosei_core_analysis: the paper's section 4.2: effector velocities, DTW, the Gaussian mixture,
# curve peaks, segmentation and its confidence, decomposition and its style magnitude, time warps,
# analyse().
kosei_core_layer(analysis
  SOURCES
    analysis.cpp boundary_confidence.cpp curve_peaks.cpp decomposition.cpp dtw.cpp
    dtw_cost_matrix.cpp effector_velocity.cpp gaussian_mixture.cpp gaussian_mixture_em.cpp
    gaussian_mixture_init.cpp segmentation.cpp style_magnitude.cpp time_warp.cpp
  HEADERS
    analysis.h boundary_confidence.h curve_peaks.h decomposition.h dtw.h dtw_cost_matrix.h
    effector_velocity.h gaussian_mixture.h gaussian_mixture_em.h segmentation.h style_magnitude.h
    time_warp.h
  PUBLIC kosei_core_model
  PRIVATE kosei_core_prepare)
