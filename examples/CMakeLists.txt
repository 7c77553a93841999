# Each example is a short program to copy. CGAL_MESH_DENOISING_DATA points them at the shipped meshes.
foreach(example denoise_surface_mesh global_scheme_with_solver polyhedron_without_ids
                filter_normals_only add_noise guided_and_joint_filtering denoise_with_creases)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE Mesh_denoising::Mesh_denoising ${MESH_DENOISING_TBB_TARGET})
  target_compile_definitions(${example} PRIVATE CGAL_MESH_DENOISING_DATA="${MESH_DENOISING_DATA_DIR}")
endforeach()

add_executable(bilateral_denoise cli/bilateral_denoise.cpp)
target_link_libraries(bilateral_denoise PRIVATE Mesh_denoising::Mesh_denoising ${MESH_DENOISING_TBB_TARGET})

# Each example runs as a test on the shipped meshes.
if(BUILD_TESTING)
  set(example_dir ${CMAKE_CURRENT_BINARY_DIR}/runs)
  file(MAKE_DIRECTORY ${example_dir})
  foreach(example denoise_surface_mesh global_scheme_with_solver polyhedron_without_ids filter_normals_only
                  guided_and_joint_filtering denoise_with_creases)
    add_test(NAME example.${example} COMMAND ${example} WORKING_DIRECTORY ${example_dir})
  endforeach()
  add_test(NAME example.add_noise
           COMMAND add_noise ${MESH_DENOISING_DATA_DIR}/fandisk.off ${example_dir}/noisy.off 0.3 2011)
endif()
