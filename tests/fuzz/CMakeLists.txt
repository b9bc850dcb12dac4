# libFuzzer targets (`make fuzz`, scripts/fuzz.sh), built by clang with GONDOLA_FUZZ=ON: the
# libraries compiled with -fsanitize=fuzzer-no-link,address,undefined, each target linked with the
# fuzzer's main. Only decoders that do not include the IDL types can be built so (README.md).
add_executable(iso8601_fuzz iso8601_fuzz.cpp)
gondola_target_defaults(iso8601_fuzz)
target_link_options(iso8601_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(iso8601_fuzz PRIVATE gondola_sky)
