# The fuzz target needs clang's libFuzzer (Debian: clang and libclang-rt-14-dev).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MESH_DENOISING_BUILD_FUZZER needs clang++ (CMAKE_CXX_COMPILER=clang++)")
endif()
add_executable(fuzz_read_and_denoise fuzz_read_and_denoise.cpp)
target_link_libraries(fuzz_read_and_denoise PRIVATE Mesh_denoising::Mesh_denoising)
target_compile_options(fuzz_read_and_denoise PRIVATE
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)
target_link_options(fuzz_read_and_denoise PRIVATE -fsanitize=fuzzer,address,undefined)
