add_executable(denoise_pair denoise_pair.cpp)
target_link_libraries(denoise_pair PRIVATE Mesh_denoising::Mesh_denoising ${MESH_DENOISING_TBB_TARGET})

add_executable(accuracy accuracy.cpp)
target_link_libraries(accuracy PRIVATE Mesh_denoising::Mesh_denoising ${MESH_DENOISING_TBB_TARGET})

add_executable(scaling scaling.cpp)
target_link_libraries(scaling PRIVATE Mesh_denoising::Mesh_denoising ${MESH_DENOISING_TBB_TARGET})

# What the fold-over repair does beyond E_v: the face-sampled distance and the vertices' offsets.
add_executable(repair_effect repair_effect.cpp)
target_link_libraries(repair_effect PRIVATE Mesh_denoising::Mesh_denoising ${MESH_DENOISING_TBB_TARGET})

# The machine's limits (bandwidth, load latency, a plain gather): no CGAL.
add_executable(machine machine.cpp)

# What benchmark/run runs, as one target, so that they compile side by side.
add_custom_target(benchmark_suite)
add_dependencies(benchmark_suite accuracy scaling machine)
