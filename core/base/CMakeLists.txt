# kosei_core_base: math and its conventions, results and errors, file access, CSV tables, units, Euler angles,
# quantiles, minimum-jerk curves, two-bone IK, huge pages, the deterministic random generator, the
# lines of JSON values. Depends on Eigen (and nlohmann-json privately, in json_lines.cpp).
kosei_core_layer(base
  SOURCES
    csv.cpp euler.cpp file_io.cpp huge_pages.cpp json_lines.cpp length_unit.cpp quantile.cpp
    two_bone_ik.cpp
  HEADERS
    csv.h demo_random.h euler.h file_io.h huge_pages.h json_error.h json_lines.h length_unit.h
    math.h min_jerk.h parallel.h quantile.h result.h two_bone_ik.h unit_rms.h
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json)
