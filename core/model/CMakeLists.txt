# kosei_core_model: the motion model: skeleton, joint names, body map, motion, time base, height,
# body mesh, the built-in SMPL skeleton and motions from SMPL parameters.
kosei_core_layer(model
  SOURCES
    body_map.cpp body_mesh.cpp body_part_search.cpp joint_names.cpp mirror_partners.cpp
    motion.cpp motion_height.cpp skeleton.cpp smpl_motion.cpp smpl_skeleton.cpp timebase.cpp
  HEADERS
    body_map.h body_map_search.h body_mesh.h joint_names.h motion.h motion_height.h skeleton.h
    smpl_motion.h smpl_skeleton.h timebase.h
  PUBLIC kosei_core_base
  PRIVATE nlohmann_json::nlohmann_json)
