# kosei_core_formats: BVH and glTF/GLB reading and writing, load_motion()/save_motion(). TinyGLTF is
# private to this layer.
kosei_core_layer(formats
  SOURCES
    bvh_motion.cpp bvh_reader.cpp bvh_writer.cpp gltf_export.cpp gltf_import.cpp
    gltf_joint_set.cpp gltf_reader.cpp gltf_sampling.cpp motion_io.cpp
  HEADERS
    bvh.h gltf_export.h gltf_import.h gltf_reader.h motion_io.h
  PUBLIC kosei_core_model
  PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
