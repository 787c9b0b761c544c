# libFuzzer targets for the readers of untrusted files, and the tool that makes their seeds from
# real captures. Built by scripts/fuzz.sh (clang, -DKOSEI_BUILD_FUZZ=ON), never by the main build.
foreach(target fuzz_bvh fuzz_gltf)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE kosei_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  kosei_warnings(${target})
endforeach()

add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE kosei_core)
kosei_warnings(fuzz_seeds)
