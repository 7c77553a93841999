# Few translation units, each covering much: CGAL headers are slow to compile.
function(add_denoising_test_program name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Mesh_denoising::Mesh_denoising ${MESH_DENOISING_TBB_TARGET})
  target_compile_definitions(${name} PRIVATE
    MESH_DENOISING_DATA_DIR="${MESH_DENOISING_DATA_DIR}"
    MESH_DENOISING_SHARED_DATA_DIR="${MESH_DENOISING_SHARED_DATA_DIR}"
    MESH_DENOISING_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endfunction()

# One CTest entry per case, so that a case that needs ../shared is reported as skipped alone.
# The cases are read from the program's source (its TEST_CASE lines), so that none is left out.
function(add_denoising_cases program)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${program}.cpp lines REGEX "^TEST_CASE\\(")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${program}.cpp)
  foreach(line ${lines})
    string(REGEX REPLACE "^TEST_CASE\\(([A-Za-z0-9_]+)\\).*" "\\1" case "${line}")
    add_test(NAME ${program}.${case} COMMAND ${program} ${case})
    set_tests_properties(${program}.${case} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endfunction()

add_denoising_test_program(test_denoising)
add_denoising_cases(test_denoising)

add_denoising_test_program(test_inputs)
add_denoising_cases(test_inputs)

add_denoising_test_program(test_mesh_types)
if(MESH_DENOISING_WITH_OPENMESH)
  find_package(OpenMesh CONFIG QUIET)
endif()
if(OpenMesh_FOUND)
  message(STATUS "OpenMesh found: the mesh-type test covers OpenMesh::TriMesh_ArrayKernelT")
  target_link_libraries(test_mesh_types PRIVATE OpenMeshCore)
  target_compile_definitions(test_mesh_types PRIVATE MESH_DENOISING_HAS_OPENMESH _USE_MATH_DEFINES)
else()
  message(STATUS "OpenMesh not found: the mesh-type test covers CGAL meshes only")
endif()
add_denoising_cases(test_mesh_types)

# The programs the test suite runs, as one target: `cmake --build B --target test_programs -j2`
# compiles them side by side (several targets named on one command line build one after the
# other, since the generated top-level Makefile is not parallel).
add_custom_target(test_programs)
add_dependencies(test_programs test_denoising test_inputs test_mesh_types)

# The command-line tool: exit codes, messages and files.
if(TARGET bilateral_denoise)
  add_dependencies(test_programs bilateral_denoise) # the tests below run it
  set(cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
  file(MAKE_DIRECTORY ${cli_dir})
  set(noisy ${MESH_DENOISING_DATA_DIR}/fandisk_noisy.off)
  function(add_cli_test name code)
    cmake_parse_arguments(T "TTY" "OUTPUT;EXPECT_OUTPUT;STDOUT;REJECT_STDOUT;STDERR;PREPARE;UNCHANGED" "ARGS" ${ARGN})
    string(REPLACE ";" "|" args "${T_ARGS}") # a CMake list would split the command line
    set(defs -DCLI=$<TARGET_FILE:bilateral_denoise> "-DARGS=${args}" -DEXPECT_CODE=${code})
    if(T_OUTPUT)
      list(APPEND defs -DOUTPUT=${T_OUTPUT} -DEXPECT_OUTPUT=${T_EXPECT_OUTPUT})
    endif()
    if(T_STDOUT)
      list(APPEND defs "-DEXPECT_STDOUT=${T_STDOUT}")
    endif()
    if(T_STDERR)
      list(APPEND defs "-DEXPECT_STDERR=${T_STDERR}")
    endif()
    if(T_REJECT_STDOUT)
      list(APPEND defs "-DREJECT_STDOUT=${T_REJECT_STDOUT}")
    endif()
    if(T_TTY)
      list(APPEND defs -DTTY=ON -DWORK=${cli_dir})
    endif()
    if(T_PREPARE)
      list(APPEND defs "-DPREPARE=${T_PREPARE}")
    endif()
    if(T_UNCHANGED)
      list(APPEND defs "-DCHECK_UNCHANGED=${T_UNCHANGED}" "-DPREPARE_SRC=${noisy}")
    endif()
    add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  endfunction()

  add_cli_test(help 0 ARGS --help STDOUT "--sigma-s S.*automatic.*--adaptive-sigma-c.*--guidance none.patch.automatic.*--lambda L.*automatic.*--strength S.*--radius R.*--interleave.*--fixed-weights.*--keep-fold-overs.*folded")
  add_cli_test(local 0 ARGS ${noisy} ${cli_dir}/local.off OUTPUT ${cli_dir}/local.off EXPECT_OUTPUT ON
               STDOUT "12946 faces.*local \\(Scheme I\\).*guidance=none \\(automatic\\) sigma_s=0.3 \\(automatic: mostly planar\\) sigma_c=[0-9.e-]+ \\(automatic\\) neighborhood=vertex normal_iterations=[0-9]+ \\(automatic: mostly planar\\) recompute_weights=yes.*interleave=no.*repair_fold_overs=yes.*folded +105 faces in the input, [0-9]+ in the output.*denoise [0-9.]+ s")
  # sparse creases: the shipped cylinder with noise (made by the add_noise example first)
  if(TARGET add_noise)
    add_dependencies(test_programs add_noise)
    add_test(NAME cli.noisy_cylinder
             COMMAND add_noise ${MESH_DENOISING_DATA_DIR}/cylinder.off ${cli_dir}/cylinder_noisy.off 0.2 19)
    set_tests_properties(cli.noisy_cylinder PROPERTIES FIXTURES_SETUP noisy_cylinder)
    add_cli_test(sparse_creases 0 ARGS ${cli_dir}/cylinder_noisy.off ${cli_dir}/cylinder_out.off
                 OUTPUT ${cli_dir}/cylinder_out.off EXPECT_OUTPUT ON
                 STDOUT "planar share [0-9.e-]+, crease share [0-9.e-]+ \\(measured\\).*normal_iterations=[0-9]+ \\(automatic: (mostly planar, )?sparse creases\\)")
    set_tests_properties(cli.sparse_creases PROPERTIES FIXTURES_REQUIRED noisy_cylinder)
  endif()
  add_cli_test(adaptive_sigma_c 0 ARGS ${noisy} ${cli_dir}/adaptive.off --adaptive-sigma-c OUTPUT ${cli_dir}/adaptive.off
               EXPECT_OUTPUT ON STDOUT "sigma_c=[0-9.e-]+ \\(automatic\\) scaled by the local spacing neighborhood=vertex")
  add_cli_test(keep_fold_overs 0 ARGS ${noisy} ${cli_dir}/kept.off --keep-fold-overs OUTPUT ${cli_dir}/kept.off
               EXPECT_OUTPUT ON STDOUT "repair_fold_overs=no.*folded +105 faces in the input")
  add_cli_test(max_displacement 0 ARGS ${noisy} ${cli_dir}/bounded.off --max-displacement 0.5mel
               OUTPUT ${cli_dir}/bounded.off EXPECT_OUTPUT ON STDOUT "max_displacement=0.0109852 \\(0.5 mean edge lengths\\)")
  add_cli_test(creases 0 ARGS ${noisy} ${cli_dir}/creases.off --creases 45 OUTPUT ${cli_dir}/creases.off
               EXPECT_OUTPUT ON STDOUT "creases +[0-9]+ edges over 45 degrees .*crease_motion=fit.*folded +105 faces in the input")
  add_cli_test(bad_creases 2 ARGS ${noisy} ${cli_dir}/x.off --creases 0 STDERR "--creases takes an angle in degrees")
  add_cli_test(bad_max_displacement 2 ARGS ${noisy} ${cli_dir}/x.off --max-displacement 0mel
               STDERR "--max-displacement must be positive and finite")
  add_cli_test(fixed_weights 0 ARGS ${noisy} ${cli_dir}/fixed.off --fixed-weights --sigma-s 0.3
               OUTPUT ${cli_dir}/fixed.off EXPECT_OUTPUT ON STDOUT "sigma_s=0.3 sigma_c.*recompute_weights=no")
  add_cli_test(global_obj 0 ARGS ${noisy} ${cli_dir}/global.obj --scheme global --lambda 0.01 --sigma-s 0.35
               OUTPUT ${cli_dir}/global.obj EXPECT_OUTPUT ON STDOUT "global \\(Scheme II\\).*lambda=0.01")
  add_cli_test(edge_recompute_ply 0 ARGS ${noisy} ${cli_dir}/edge.ply --neighborhood edge --recompute-weights
               --normal-iterations 8 --vertex-iterations 5 --sigma-c 0.02
               OUTPUT ${cli_dir}/edge.ply EXPECT_OUTPUT ON STDOUT "sigma_c=0.02 .*neighborhood=edge.*recompute_weights=yes")
  add_cli_test(guided 0 ARGS ${noisy} ${cli_dir}/guided.off --guidance patch OUTPUT ${cli_dir}/guided.off EXPECT_OUTPUT ON
               STDOUT "guided by patches.*guidance=patch sigma_s=0.28 \\(guided default\\).*neighborhood=radius radius=[0-9.e-]+ \\(automatic\\) normal_iterations=[0-9]+ \\(automatic\\) .*interleave=yes vertex_iterations=5")
  add_cli_test(planar 0 ARGS ${MESH_DENOISING_DATA_DIR}/lblock_noisy.off ${cli_dir}/planar.off
               OUTPUT ${cli_dir}/planar.off EXPECT_OUTPUT ON
               STDOUT "planar share [0-9.]+, curved share [0-9.e-]+, crease share [0-9.e-]+ \\(measured\\).*guidance=patch \\(automatic: piecewise planar\\) sigma_s=0.12 \\(planar default\\).*normal_iterations=60 \\(automatic\\) .*vertex_iterations=20 \\(planar default\\)")
  add_cli_test(guided_global 0 ARGS ${noisy} ${cli_dir}/guided_global.off --guidance patch --scheme global --radius 0.01
               OUTPUT ${cli_dir}/guided_global.off EXPECT_OUTPUT ON STDOUT "neighborhood=radius radius=0.01 lambda=0.01 .automatic. interleave=no vertex_iterations=10")
  add_cli_test(interleaved_plain 0 ARGS ${noisy} ${cli_dir}/interleaved.off --interleave --neighborhood edge --normal-iterations 3
               OUTPUT ${cli_dir}/interleaved.off EXPECT_OUTPUT ON STDOUT "guidance=none.*neighborhood=edge normal_iterations=3.*interleave=yes")
  add_cli_test(bad_guidance 2 ARGS ${noisy} ${cli_dir}/x.off --guidance cad STDERR "--guidance expects none, patch or automatic")
  add_cli_test(bad_radius 2 ARGS ${noisy} ${cli_dir}/x.off --neighborhood radius --radius -1 STDERR "--radius must be positive")
  add_cli_test(radius_without_radius_neighborhood 2 ARGS ${noisy} ${cli_dir}/x.off --radius 0.1
               STDERR "--radius needs --neighborhood radius")
  add_cli_test(threads 0 ARGS ${noisy} ${cli_dir}/threads.off --threads 1 OUTPUT ${cli_dir}/threads.off EXPECT_OUTPUT ON)
  add_cli_test(bad_threads 2 ARGS ${noisy} ${cli_dir}/x.off --threads 0 STDERR "--threads expects a number from 1")
  add_cli_test(stl 0 ARGS ${noisy} ${cli_dir}/out.stl OUTPUT ${cli_dir}/out.stl EXPECT_OUTPUT ON)
  add_cli_test(no_arguments 2 STDERR "expected INPUT and OUTPUT")
  add_cli_test(unknown_option 2 ARGS ${noisy} ${cli_dir}/x.off --frobnicate STDERR "unknown option --frobnicate")
  add_cli_test(bad_number 2 ARGS ${noisy} ${cli_dir}/x.off --sigma-s abc STDERR "expects a number")
  add_cli_test(bad_sigma 2 ARGS ${noisy} ${cli_dir}/bad_sigma.off --sigma-s -1
               OUTPUT ${cli_dir}/bad_sigma.off EXPECT_OUTPUT OFF STDERR "sigma_s must be positive")
  add_cli_test(bad_lambda 2 ARGS ${noisy} ${cli_dir}/x.off --scheme global --lambda 0 STDERR "lambda must be in")
  add_cli_test(bad_iterations 2 ARGS ${noisy} ${cli_dir}/x.off --normal-iterations -4 STDERR "number_of_iterations")
  add_cli_test(missing_input 1 ARGS ${cli_dir}/does_not_exist.off ${cli_dir}/missing.off
               OUTPUT ${cli_dir}/missing.off EXPECT_OUTPUT OFF STDERR "no such file")
  add_cli_test(garbage_input 1 ARGS ${cli_dir}/garbage_in.off ${cli_dir}/garbage.off
               PREPARE "${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake|${cli_dir}/garbage_in.off"
               OUTPUT ${cli_dir}/garbage.off EXPECT_OUTPUT OFF STDERR "cannot read")
  add_cli_test(truncated_input 1 ARGS ${CMAKE_CURRENT_SOURCE_DIR}/data/truncated.off ${cli_dir}/truncated.off
               OUTPUT ${cli_dir}/truncated.off EXPECT_OUTPUT OFF STDERR "not a valid OFF file")
  add_cli_test(repaired_input 0 ARGS ${CMAKE_CURRENT_SOURCE_DIR}/data/awkward.off ${cli_dir}/awkward.off
               OUTPUT ${cli_dir}/awkward.off EXPECT_OUTPUT ON
               STDOUT "repaired   1 vertices at the position.*repaired   1 faces with fewer than 3.*repaired   2 triangles on the vertices of another.*repaired   [0-9]+ vertex copies.*repaired   2 triangles were reversed.*repaired   1 vertices belong to no face.*repaired   7 polygons.*triangulated")
  add_cli_test(unsupported_format 1 ARGS ${noisy} ${cli_dir}/out.xyz STDERR "unsupported output format")
  add_cli_test(unwritable_output 1 ARGS ${noisy} ${cli_dir}/no/such/dir/out.off STDERR "cannot write")
  add_cli_test(unwritable_folder 1 ARGS ${noisy} ${cli_dir}/no_such_folder/out.off
               STDOUT "^$" STDERR "^bilateral_denoise: cannot write [^:]*no_such_folder/out.off: no folder ")
  add_cli_test(mark_folded 0 ARGS ${noisy} ${cli_dir}/marked.ply --mark-folded OUTPUT ${cli_dir}/marked.ply
               EXPECT_OUTPUT ON STDOUT "folded +105 faces in the input, [0-9]+ in the output \\(red in the output\\)")
  add_cli_test(bad_mark_folded 2 ARGS ${noisy} ${cli_dir}/x.obj --mark-folded STDERR "--mark-folded needs an .off or .ply output")
  file(MAKE_DIRECTORY ${cli_dir}/a_folder.off)
  add_cli_test(output_is_a_folder 1 ARGS ${noisy} ${cli_dir}/a_folder.off
               STDOUT "^$" STDERR "^bilateral_denoise: cannot write [^:]*a_folder.off: it is a directory")
  add_cli_test(quiet 0 ARGS ${noisy} ${cli_dir}/quiet.off --quiet OUTPUT ${cli_dir}/quiet.off EXPECT_OUTPUT ON
               STDOUT "^$" STDERR "^$")
  add_cli_test(verbose 0 ARGS ${CMAKE_CURRENT_SOURCE_DIR}/data/awkward.off ${cli_dir}/verbose.off -v
               OUTPUT ${cli_dir}/verbose.off EXPECT_OUTPUT ON
               STDOUT "repaired   1 vertices at the position.*repair     vertex [0-9]+ merged with vertex [0-9]+, at the same position.*repair     face [0-9]+ dropped: fewer than 3 distinct vertices.*repair     face [0-9]+, a polygon of [0-9]+ vertices, triangulated.*repair     face [0-9]+ dropped: a triangle on the vertices of face [0-9]+.*repair     vertex [0-9]+ belongs to no face.*repair     face [0-9]+ reversed")
  # stderr is not a terminal here: no progress, whatever the delay
  add_cli_test(no_progress_without_terminal 0 ARGS ${noisy} ${cli_dir}/no_progress.off OUTPUT ${cli_dir}/no_progress.off
               EXPECT_OUTPUT ON STDERR "^$")
  set_tests_properties(cli.no_progress_without_terminal PROPERTIES ENVIRONMENT BILATERAL_DENOISE_PROGRESS_DELAY=0)
  find_program(MESH_DENOISING_SCRIPT script)
  if(MESH_DENOISING_SCRIPT) # a terminal: the stages and the percentage on stderr, none on stdout
    add_cli_test(progress_on_terminal 0 TTY ARGS ${noisy} ${cli_dir}/tty.off OUTPUT ${cli_dir}/tty.off
                 EXPECT_OUTPUT ON STDOUT "folded +105 faces in the input" REJECT_STDOUT "%"
                 STDERR "reading.*denoising [0-9]+%.*denoising 100%.*writing")
    set_tests_properties(cli.progress_on_terminal PROPERTIES ENVIRONMENT BILATERAL_DENOISE_PROGRESS_DELAY=0)
  endif()
  add_cli_test(same_path 1 ARGS ${cli_dir}/same.off ${cli_dir}/same.off
               PREPARE "${noisy}|${cli_dir}/same.off" UNCHANGED ${cli_dir}/same.off STDERR "same file")
endif()

# Install into a scratch prefix, then build and run a downstream project against it.
set(install_prefix ${CMAKE_CURRENT_BINARY_DIR}/install_prefix)
add_test(NAME install.package
         COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${install_prefix})
set_tests_properties(install.package PROPERTIES FIXTURES_SETUP installed)
add_test(NAME install.downstream_project
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
                 ${CMAKE_CURRENT_SOURCE_DIR}/downstream ${CMAKE_CURRENT_BINARY_DIR}/downstream
                 --build-generator ${CMAKE_GENERATOR}
                 --build-options -DCMAKE_PREFIX_PATH=${install_prefix} -DCMAKE_BUILD_TYPE=Release
                                 -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 --test-command downstream)
set_tests_properties(install.downstream_project PROPERTIES FIXTURES_REQUIRED installed
                     PASS_REGULAR_EXPRESSION "downstream: 20 faces denoised")
