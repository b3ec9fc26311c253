# The libFuzzer target (-DINTGRL_FUZZ=ON, clang): see tests/fuzz/README.md.
add_executable(intgrl_fuzz fuzz_listing.cpp)
target_link_libraries(intgrl_fuzz PRIVATE intgrl_core)
intgrl_link_modules(intgrl_fuzz)
target_link_options(intgrl_fuzz PRIVATE -fsanitize=fuzzer)
