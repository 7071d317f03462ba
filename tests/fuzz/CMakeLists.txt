# libFuzzer harnesses (README "Fuzzing"). With XS_FUZZ=ON (the `fuzz` preset: clang-14, ASan + UBSan) each
# harness is a fuzzer, xs_fuzz_<name>; otherwise each is linked with replay_main.cpp into
# xs_fuzz_replay_<name>, and the default test suite replays its corpus folder tests/fuzz/<name>/ (seeds and
# every crasher found) once — no libFuzzer needed.
set(XS_FUZZ_HARNESSES gltf envmap codec texture_blocks golden_manifest lightmap_json)
set(XS_FUZZ_LINK_gltf xs::scenes)
set(XS_FUZZ_LINK_envmap xs::scenes)
set(XS_FUZZ_LINK_codec xs::core xs::formats)
set(XS_FUZZ_LINK_texture_blocks xs::formats)
set(XS_FUZZ_LINK_golden_manifest xs::golden)
set(XS_FUZZ_LINK_lightmap_json xs::frame)

# The fuzz build's one exception to "every library instrumented": the four files that dispatch over Highway
# targets (shaders_cpp's 16-lane material, normal mapping, HDR split, the bench shader). clang-14 with
# ASan + UBSan + coverage at -O2 -g had not compiled material_lanes.cpp alone after 40 min (five targets),
# nor after 20 min with two; at -O1 -g0 without instrumentation it takes about 4 min (2026-12-20, nice -n 19
# on a shared machine). No harness reaches them: they are per-pixel shading kernels of the frame, linked in
# only because scenes/ and frame/ link xs::shaders, while the harnesses exercise readers and decoders. So
# they are compiled as plain -O1 here (-fno-sanitize=all drops ASan, UBSan and the coverage counters;
# DIRECTORY: the property must reach xs_shaders' own directory).
if(XS_FUZZ)
  set(XS_FUZZ_UNINSTRUMENTED math/material_lanes.cpp pixel/normal_mapping_lanes.cpp pixel/hdr_split_lanes.cpp
                             pixel/bench_heavy_shader.cpp)
  list(TRANSFORM XS_FUZZ_UNINSTRUMENTED PREPEND ${PROJECT_SOURCE_DIR}/shaders_cpp/)
  set_source_files_properties(${XS_FUZZ_UNINSTRUMENTED} DIRECTORY ${PROJECT_SOURCE_DIR}/shaders_cpp
                              PROPERTIES COMPILE_OPTIONS "-O1;-g0;-fno-sanitize=all")
endif()

foreach(harness ${XS_FUZZ_HARNESSES})
  if(XS_FUZZ)
    set(target xs_fuzz_${harness})
    add_executable(${target} ${harness}_fuzz.cpp ${XS_FUZZ_EXTRA_${harness}})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    set(target xs_fuzz_replay_${harness})
    add_executable(${target} ${harness}_fuzz.cpp replay_main.cpp ${XS_FUZZ_EXTRA_${harness}})
    add_test(NAME fuzz_replay_${harness} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/${harness})
    set_tests_properties(fuzz_replay_${harness} PROPERTIES LABELS fuzz)
  endif()
  target_link_libraries(${target} PRIVATE ${XS_FUZZ_LINK_${harness}} xs::build xs::sanitize)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()
