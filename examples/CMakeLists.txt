# Each example is a short program to copy. CGAL_MESH_DENOISING_DATA points them at the shipped meshes.
foreach(example denoise_surface_mesh global_scheme_with_solver polyhedron_without_ids
                filter_normals_only add_noise)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE Mesh_denoising::Mesh_denoising)
  target_compile_definitions(${example} PRIVATE CGAL_MESH_DENOISING_DATA="${MESH_DENOISING_DATA_DIR}")
endforeach()

add_executable(bilateral_denoise cli/bilateral_denoise.cpp)
target_link_libraries(bilateral_denoise PRIVATE Mesh_denoising::Mesh_denoising)
