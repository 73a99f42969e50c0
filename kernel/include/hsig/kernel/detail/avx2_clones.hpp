// HSIG_AVX2_CLONES (internal to the kernel): marks a hot loop for an AVX2 clone beside the default build, picked at
// load time by the CPU it runs on (GCC's target_clones; clang 14 cannot clone templates, and the fuzzing build with
// clang needs no speed, so there it marks nothing).
#pragma once

#if defined(__GNUC__) && !defined(__clang__)
#define HSIG_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define HSIG_AVX2_CLONES
#endif
