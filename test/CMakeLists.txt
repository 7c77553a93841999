# Few translation units, each covering much: CGAL headers are slow to compile.
function(add_denoising_test_program name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Mesh_denoising::Mesh_denoising)
  target_compile_definitions(${name} PRIVATE
    MESH_DENOISING_DATA_DIR="${MESH_DENOISING_DATA_DIR}"
    MESH_DENOISING_SHARED_DATA_DIR="${MESH_DENOISING_SHARED_DATA_DIR}")
endfunction()

# One CTest entry per case, so that a case that needs ../shared is reported as skipped alone.
function(add_denoising_cases program)
  foreach(case ${ARGN})
    add_test(NAME ${program}.${case} COMMAND ${program} ${case})
    set_tests_properties(${program}.${case} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endfunction()

add_denoising_test_program(test_denoising)
add_denoising_cases(test_denoising
  shipped_fandisk_improves public_pairs_improve open_boundary_and_constrained_vertices_stay
  lambda_one_returns_input_normals zero_iterations_change_nothing cancel_leaves_mesh_unchanged
  bad_parameters_are_rejected noise_is_seeded metrics_on_hand_computed_cases)
